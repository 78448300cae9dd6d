// autoland render
#include "cli.hpp"

#include <autoland/datasets/render_job.hpp>

#include <iostream>
#include <memory>

namespace autoland::cli {

namespace {

struct RenderOptions {
  datasets::RenderJob job;
  std::string scene_dir, out, shard = "1/1";
  std::vector<double> intrinsics;
  std::string pose_estimates = "on";
};

int runRender(RenderOptions& o) {
  if (!o.intrinsics.empty()) {
    PinholeCamera& c = o.job.camera;
    c.width = static_cast<int>(o.intrinsics[0]);
    c.height = static_cast<int>(o.intrinsics[1]);
    c.fx = o.intrinsics[2];
    c.fy = o.intrinsics[3];
    c.cx = o.intrinsics[4];
    c.cy = o.intrinsics[5];
    if (c.width != o.intrinsics[0] || c.height != o.intrinsics[1] || c.width > 8192 || c.height > 8192) {
      throw std::invalid_argument("--intrinsics: width and height must be whole numbers up to 8192");
    }
    c.validate();
  }
  o.job.scene_dir = o.scene_dir;
  o.job.out = o.out;
  o.job.shard = datasets::ShardSpec::parse(o.shard);
  o.job.pose_estimates = o.pose_estimates == "on";
  o.job.warn = [](const std::string& line) {
    endProgress();
    std::cerr << "autoland render: warning: " << line << "\n";
  };
  auto progress = [](std::size_t done, std::size_t total, double seconds) {
    if (total == 0) return;
    const double rate = seconds > 0 ? done / seconds : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done) / total);
    const double eta = rate > 0 ? (total - done) / rate : 0.0;
    showProgress("[render] [%s%s] %zu/%zu views, %.1f views/s, ETA %02d:%02d", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total, rate, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
  };
  const auto s = datasets::runRenderJob(o.job, progress);
  endProgress();
  std::cout << "render " << s.scene_id << " (" << o.job.backend << ", shard " << o.shard << "): " << s.rendered << " views rendered, "
            << s.skipped << " already complete, " << s.planned << " in this shard, " << s.views_dropped << " dropped for clearance, "
            << s.positions_moved << " positions moved, stereo " << s.stereo << ", "
            << (s.seconds > 0 ? s.rendered / s.seconds : 0.0) << " views/s -> " << o.out << "\n";
  return 0;
}

}  // namespace

void addRender(CLI::App& app, Commands& out) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Render a scene's views of a sweep as an AutoLand-style dataset");
  render->add_option("--scene", o->scene_dir, "Scene directory (scene.ply, scene.json)")->required();
  render->add_option("--out", o->out, "Dataset directory (created; re-running resumes)")->required();
  render->add_option("--sweep", o->job.sweep, "paper (480 views a position) or quick (8)")
      ->check(CLI::IsMember({"paper", "quick"}))
      ->capture_default_str();
  render->add_option("--positions", o->job.positions, "Camera positions")->check(CLI::Range(1, 100000))->capture_default_str();
  render->add_option("--seed", o->job.seed, "Seed of the camera positions")->capture_default_str();
  render->add_option("--shard", o->shard, "K/N: render the K-th of N disjoint slices")->capture_default_str();
  render->add_option("--backend", o->job.backend, "embree (ray tracing) or egl (OpenGL rasterisation)")
      ->check(CLI::IsMember({"embree", "egl"}))
      ->capture_default_str();
  render->add_option("--scene-id", o->job.scene_id, "Scene id in the dataset (default: the scene directory's name)");
  render->add_option("--intrinsics", o->intrinsics, "W,H,FX,FY,CX,CY (default 640,480,320,320,320,240)")->delimiter(',')->expected(6);
  render->add_option("--isa", o->job.isa, "Embree ISA: auto, avx2, sse4.2, avx512 (pinned and recorded)")->capture_default_str();
  render->add_option("--stereo", o->job.stereo,
                     "Stereo depth: sgbm (OpenCV's matcher on the rendered pair), model (its analytic model), none, or auto "
                     "(sgbm on embree, none on egl)")
      ->check(CLI::IsMember({"sgbm", "model", "none", "auto"}))
      ->capture_default_str();
  render->add_option("--baseline-m", o->job.rig.baseline_m, "Stereo baseline: the right camera at T_W_C * translation(b, 0, 0)")
      ->capture_default_str();
  render->add_option("--clearance", o->job.clearance_m, "Nearest range a camera keeps to geometry (m); sets the SGBM disparity range")
      ->capture_default_str();
  render->add_flag("--wls", o->job.sgbm_wls, "SGBM with ximgproc's WLS filter (confident pixels only; docs/stereo.md)");
  render->add_flag("--force", o->job.force, "Go on with a rig under 1 px of disparity at the sweep's largest height (warned)");
  render->add_option("--pose-estimates", o->pose_estimates, "T_W_C_est per frame: VIO drift fused with GPS fixes (on or off)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  render->add_option("--gps-sigma", o->job.drift.gps_sigma_m, "Horizontal noise of the GPS fixes (m)")->capture_default_str();
  render->add_option("--vio-drift", o->job.drift.position_rw_m_per_sqrt_m, "VIO position random walk (m per sqrt(m) flown)")
      ->capture_default_str();
  render->add_option("--vio-yaw-drift", o->job.drift.yaw_rw_deg_per_sqrt_m, "VIO yaw random walk (deg per sqrt(m) flown)")
      ->capture_default_str();
  out.push_back({render, "render", [o] { return runRender(*o); }});
}

}  // namespace autoland::cli
