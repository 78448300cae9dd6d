// autoland tune
#include "cli.hpp"

#include <autoland/detectors/all.hpp>
#include <autoland/jobs/tune.hpp>

#include <iostream>
#include <memory>

namespace autoland::cli {

void addTune(CLI::App& app, Commands& out) {
  struct Options {
    std::string method = "park", dataset, out, model;
  };
  auto o = std::make_shared<Options>();
  CLI::App* tune = app.add_subcommand("tune", "Grid-search a detector's main parameters for the best safe-site rate (eval's judgement)");
  tune->add_option("--method", o->method, "Detector")->check(CLI::IsMember(detectors::registry().names()))->capture_default_str();
  tune->add_option("--dataset", o->dataset, "Dataset (an analytic one, or rendered with its scene.ply)")->required();
  tune->add_option("--out", o->out, "PARAMS.json to write")->required();
  tune->add_option("--model", o->model, "Model file of a learned detector (hinzmann)");
  out.push_back({tune, "tune", [o] {
                   DetectorConfig base;
                   if (!o->model.empty()) setModelFile(o->method, o->model, base.files);
                   const auto r = jobs::tuneDetector(o->method, base, o->dataset, o->out);
                   std::cout << "tuned " << o->method << " on " << r.frames << " frames: best safe-site rate " << r.best_rate << " with";
                   for (const auto& [k, v] : r.best) std::cout << " " << k << "=" << v;
                   std::cout << " -> " << o->out << "\n";
                   return 0;
                 }});
}

}  // namespace autoland::cli
