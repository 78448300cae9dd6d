// autoland dataset analytic | verify | merge | stereo-error
#include "cli.hpp"

#include <autoland/io/dataset.hpp>
#include <autoland/base/files.hpp>
#include <autoland/jobs/analytic.hpp>
#include <autoland/jobs/stereo.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace autoland::cli {

namespace {

int runVerify(const std::string& dir, bool merge) {
  if (merge) std::cout << "merged " << io::mergeShards(dir) << " frames from shards\n";
  const auto problems = io::verifyDataset(dir);
  for (const auto& p : problems) std::cout << "problem: " << p << "\n";
  if (!problems.empty()) {
    return fail(merge ? "dataset merge" : "dataset verify", std::to_string(problems.size()) + " problem(s) in " + dir + " (listed on stdout)");
  }
  std::cout << "dataset " << dir << " is whole\n";
  return 0;
}

}  // namespace

void addDataset(CLI::App& app, Commands& out) {
  CLI::App* dataset = app.add_subcommand("dataset", "Make or check datasets");
  dataset->require_subcommand(1);

  auto a = std::make_shared<jobs::AnalyticDatasetJob>();
  auto out_dir = std::make_shared<std::string>();
  std::string world_names;
  for (const auto& n : sim::AnalyticWorld::names()) world_names += (world_names.empty() ? "" : ", ") + n;
  CLI::App* analytic =
      dataset->add_subcommand("analytic", "Write a small depth sequence of an analytic world (exact geometry) as a dataset");
  analytic->add_option("--world", a->world, "World: " + world_names)->check(CLI::IsMember(sim::AnalyticWorld::names()))->capture_default_str();
  analytic->add_option("--seed", a->seed, "Seed of the world's random parts")->capture_default_str();
  analytic->add_option("--noise-k", a->noise_k_per_m, "Gaussian depth noise sigma_z = K z^2 (1/m; 0 = exact)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  analytic->add_option("--out", *out_dir, "Output dataset directory")->required();
  out.push_back({analytic, "dataset analytic", [a, out_dir] {
                   a->out = *out_dir;
                   const int n = jobs::writeAnalyticDataset(*a);
                   std::cout << "wrote " << n << " frames of analytic world '" << a->world << "' to " << *out_dir << "\n";
                   return 0;
                 }});

  auto verify_dir = std::make_shared<std::string>(), merge_dir = std::make_shared<std::string>();
  CLI::App* verify = dataset->add_subcommand("verify", "Check every file of a dataset: presence, size, hash, decoding");
  verify->add_option("dataset", *verify_dir, "Dataset directory")->required();
  out.push_back({verify, "dataset verify", [verify_dir] { return runVerify(*verify_dir, false); }});
  CLI::App* merge = dataset->add_subcommand("merge", "Join the shard manifests of a sharded render, then verify");
  merge->add_option("dataset", *merge_dir, "Dataset directory")->required();
  out.push_back({merge, "dataset merge", [merge_dir] { return runVerify(*merge_dir, true); }});

  auto se = std::make_shared<jobs::StereoErrorJob>();
  auto se_dir = std::make_shared<std::string>(), se_json = std::make_shared<std::string>();
  CLI::App* stereo = dataset->add_subcommand(
      "stereo-error", "Measure a dataset's stereo depth against its exact depth: per range, class and texture level");
  stereo->add_option("dataset", *se_dir, "Dataset directory (rendered with --stereo sgbm or model)")->required();
  stereo->add_option("--max-frames", se->max_frames, "Only the first N frames of each scene (0 = all)")->check(CLI::Range(0, 100000000));
  stereo->add_option("--json", *se_json, "Also write the measurement as JSON (autoland-stereo-error)");
  auto se_prefilter = std::make_shared<std::string>("none");
  stereo->add_option("--prefilter", *se_prefilter, "Measure the stereo depth after this pre-filter (a detector's): none, median3, median5 or bilateral")
      ->check(CLI::IsMember({"none", "median3", "median5", "bilateral"}));
  out.push_back({stereo, "dataset stereo-error", [se, se_dir, se_json, se_prefilter] {
                   se->dataset = *se_dir;
                   se->prefilter = depthPrefilterFromName(*se_prefilter);
                   const auto r = jobs::measureStereoError(*se, [](int i, int n) { showProgress("[stereo-error] frame %d/%d", i + 1, n); });
                   endProgress();
                   std::cout << "stereo depth (" << r.method << ", baseline " << r.rig.baseline_m << " m, f b " << r.rig.fb(r.camera)
                             << " px m) against exact depth, " << r.stats.frames << " frames:\n"
                             << r.stats.table() << "sigma_d (robust, away from depth edges): " << r.stats.dd_all.robustSigma() << " px\n";
                   for (const auto& [name, score] : {std::pair{"the rig's one sigma_d", &r.calibration.rig},
                                                     std::pair{"sigma_d by texture", &r.calibration.texture}}) {
                     if (score->judged == 0) continue;
                     std::printf("sigma_z with %s: %.1f / %.1f / %.1f %% within 1 / 2 / 3 sigma (a Gaussian's 68.3 / 95.4 / 99.7), "
                                 "median |dz| / sigma %.2f (0.67)\n",
                                 name, 100 * score->share(1), 100 * score->share(2), 100 * score->share(3), score->ratio.quantile(0.5));
                   }
                   if (!se_json->empty()) writeFileAtomic(*se_json, jobs::stereoErrorToJson(r));
                   return 0;
                 }});
}

}  // namespace autoland::cli
