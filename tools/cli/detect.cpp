// autoland detect
#include "cli.hpp"

#include <autoland/detectors/all.hpp>
#include <autoland/io/params_file.hpp>
#include <autoland/jobs/detect.hpp>

#include <iostream>
#include <memory>

namespace autoland::cli {

namespace {

struct DetectOptions {
  jobs::DetectJob job;
  std::string dataset, out, model, params_json;
  std::vector<double> weights, remote_station;
  double threshold = 0.0, uav_radius_m = 0.26, grid_m = 10.0;
  std::vector<std::string> params;  // NAME=VALUE
  std::string depth = "truth", pose = "truth";
  double sigma_d_px = 0.0;
  bool map = false;
};

int runDetect(DetectOptions& o, const CLI::App& cmd) {
  jobs::DetectJob& job = o.job;
  if (o.map) {  // the method's costs on the terrain map fused over each scene's frames in order
    const std::string mapped = job.method + "+map";
    if (!detectors::registry().contains(mapped)) {
      throw std::invalid_argument("--map: " + job.method + " has no terrain-map form (mittal has: mittal+map)");
    }
    job.method = mapped;
  }
  job.dataset = o.dataset;
  job.out = o.out;
  job.source = io::FrameSource::parse(o.depth, o.pose);
  job.source.sigma_d_px = o.sigma_d_px;
  if (!o.model.empty()) setModelFile(job.method, o.model, job.config.files);
  if (!o.params_json.empty()) job.config.overrides = io::readParamsFile(o.params_json);
  for (const std::string& kv : o.params) {
    const auto [name, text] = splitPair(kv, "--param", "NAME=VALUE");
    const double value = parseParamValue(text, "--param", name);
    job.config.overrides[name] = value;
  }
  // The paper's method's own flags (they name its parameters c1..c4, threshold).
  if (!o.weights.empty()) {
    for (int i = 0; i < 4; ++i) job.config.overrides["c" + std::to_string(i + 1)] = o.weights[i];
  }
  if (cmd.count("--threshold")) job.config.overrides["threshold"] = o.threshold;
  if (cmd.count("--uav-radius")) job.config.overrides["uav_radius_m"] = o.uav_radius_m;
  if (cmd.count("--grid-m")) job.config.overrides["grid_size_m"] = o.grid_m;
  if (job.situation == "lost-link" && o.remote_station.empty()) {
    throw std::invalid_argument("--situation lost-link needs --remote-station X,Y,Z");
  }
  if (!o.remote_station.empty()) job.remote_station_W = vec3(o.remote_station);
  auto progress = [](const std::string& scene, int i, int n) { showProgress("[detect] %s: frame %d/%d", scene.c_str(), i + 1, n); };
  const auto summaries = jobs::runDetectJob(job, progress);
  endProgress();
  for (const auto& s : summaries) {
    std::cout << "scene " << s.scene_id << ": " << s.frames << " frames, " << s.candidates << " candidates, " << s.sites
              << " sites, " << s.clusters << " clusters\n"
              << "  sites:    " << s.sites_json.string() << "\n";
    if (!s.pictures_dir.empty()) std::cout << "  pictures: " << s.pictures_dir.string() << "\n";
  }
  return 0;
}

}  // namespace

void addDetect(CLI::App& app, Commands& out) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* detect = app.add_subcommand("detect", "Detect landing sites over the frames of a dataset");
  detect->add_option("--method", o->job.method, "Detector")->check(CLI::IsMember(detectors::registry().names()))->capture_default_str();
  detect->add_option("--dataset", o->dataset, "Dataset directory (with dataset.json)")->required();
  detect->add_option("--preset", o->job.config.preset, "A preset of the method (mittal: sim (default), real, emergency)");
  detect->add_option("--weights", o->weights, "mittal's c1,c2,c3,c4: depth accuracy, flatness, steepness, energy")
      ->delimiter(',')
      ->expected(4);
  detect->add_option("--threshold", o->threshold, "mittal's decision-map threshold in [0, 1]");
  detect->add_option("--uav-radius", o->uav_radius_m, "UAV footprint radius in metres (default 0.26)");
  detect->add_option("--grid-m", o->grid_m, "px4slp's grid side in metres (its grid_size_m; default 10)");
  detect->add_option("--param", o->params, "Any parameter of the method as NAME=VALUE (repeatable; listed below)");
  detect->add_option("--out", o->out, "Output directory (one sub-directory per scene)")->required();
  detect->add_flag("--save-costmaps", o->job.save_costmaps, "Write every costmap and the candidates as PNG");
  detect->add_flag("--map", o->map,
                   "Detect on a terrain map fused over each scene's frames in order (METHOD+map): sites resolved-safe or unresolved");
  detect->add_option("--situation", o->job.situation,
                     "planned (ranked list), low-battery (the method's emergency preset, best site), lost-link")
      ->check(CLI::IsMember({"planned", "low-battery", "lost-link"}))
      ->capture_default_str();
  detect->add_option("--remote-station", o->remote_station, "X,Y,Z of the remote station (world, metres)")
      ->delimiter(',')
      ->expected(3);
  detect->add_option("--scene", o->job.scenes, "Only these scenes (repeatable)");
  detect->add_option("--depth", o->depth, "Depth the detector sees: truth (exact) or stereo (the dataset's depth_stereo)")
      ->check(CLI::IsMember({"truth", "stereo"}))
      ->capture_default_str();
  detect->add_option("--pose", o->pose, "Pose the detector sees: truth (T_W_C) or estimated (T_W_C_est)")
      ->check(CLI::IsMember({"truth", "estimated"}))
      ->capture_default_str();
  detect->add_option("--sigma-d", o->sigma_d_px, "Stereo depth's disparity noise (px), where dataset.json has no stereo.model.sigma_d_px")
      ->check(CLI::Range(0.001, 50.0));
  detect->add_option("--max-frames", o->job.max_frames, "Only the first N frames of each scene (0 = all)")
      ->check(CLI::Range(0, 100000000));
  detect->add_option("--model", o->model, "Model file of a learned detector (hinzmann: from autoland train hinzmann)");
  detect->add_option("--params", o->params_json, "PARAMS.json from autoland tune (its \"params\"; flags win)");
  detect->footer(detectorHelp());
  out.push_back({detect, "detect", [o, detect] { return runDetect(*o, *detect); }});
}

}  // namespace autoland::cli
