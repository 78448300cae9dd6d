// autoland train hinzmann
#include "cli.hpp"

#include <autoland/jobs/train.hpp>

#include <iostream>
#include <memory>

namespace autoland::cli {

void addTrain(CLI::App& app, Commands& out) {
  struct Options {
    std::string dataset, out;
    int max_frames = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* train = app.add_subcommand("train", "Train a learned detector");
  train->require_subcommand(1);
  CLI::App* h = train->add_subcommand("hinzmann", "The texture forest of hinzmann, from rendered RGB and classes");
  h->add_option("--dataset", o->dataset, "Dataset with rgb and semantic images")->required();
  h->add_option("--out", o->out, "Model file to write")->required();
  h->add_option("--max-frames", o->max_frames, "Only the first N frames of each scene")->check(CLI::Range(0, 100000000));
  out.push_back({h, "train hinzmann", [o] {
                   const auto r = jobs::trainHinzmann(o->dataset, o->out, o->max_frames);
                   std::cout << "trained hinzmann on " << r.patches - r.held_out << " patches of " << r.frames << " frames ("
                             << r.positives << " landable in all); held-out accuracy " << r.held_out_accuracy << " on "
                             << r.held_out << " patches -> " << o->out << "\n";
                   return 0;
                 }});
}

}  // namespace autoland::cli
