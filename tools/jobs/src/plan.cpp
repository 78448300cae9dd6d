#include <autoland/base/files.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/json_codecs.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/jobs/plan.hpp>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

namespace autoland::jobs {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

Eigen::Vector3d siteFromSites(const fs::path& path, const std::string& mode) {
  const io::SitesFile f = io::readSitesFile(path);
  if (mode == "planned") {
    if (f.clusters.empty()) throw IoError(path.string() + ": no clusters to choose from");
    return f.clusters.front().p_W;
  }
  if (mode == "low-battery") {
    if (!f.low_battery) throw IoError(path.string() + ": no low-battery site");
    return f.low_battery->p_W;
  }
  if (mode == "lost-link") {
    if (!f.lost_link) throw IoError(path.string() + ": no lost-link site (run autoland detect with --remote-station)");
    return f.lost_link->p_W;
  }
  throw std::invalid_argument("unknown mode '" + mode + "' (planned, low-battery or lost-link)");
}

// Top (x-y) and side (x-z) views: occupied voxels, the RRT* path, the waypoints, the trajectory by speed.
cv::Mat picture(const plan::OccupancyMap& map, const PlanSummary& s) {
  const int W = 700, H = 700, pad = 30;
  std::vector<Eigen::Vector3d> occ = map.occupiedCentres();
  Eigen::AlignedBox3d box;
  box.extend(s.start);
  box.extend(s.site);
  for (const auto& w : s.result.rrt_path) box.extend(w);
  box.min() -= Eigen::Vector3d::Constant(4.0);
  box.max() += Eigen::Vector3d::Constant(4.0);
  const auto states = plan::sample(s.result.trajectory, 0.05);
  double vmax = 1e-6;
  for (const auto& st : states) vmax = std::max(vmax, st.v.norm());
  cv::Mat out;
  std::vector<cv::Mat> views;
  for (int view = 0; view < 2; ++view) {
    const int ax = 0, ay = view == 0 ? 1 : 2;
    const double sx = (W - 2 * pad) / std::max(1e-6, box.sizes()[ax]), sy = (H - 2 * pad) / std::max(1e-6, box.sizes()[ay]);
    const double sc = std::min(sx, sy);
    auto px = [&](const Eigen::Vector3d& p) {
      return cv::Point(static_cast<int>(pad + (p[ax] - box.min()[ax]) * sc), static_cast<int>(H - pad - (p[ay] - box.min()[ay]) * sc));
    };
    cv::Mat img(H, W, CV_8UC3, cv::Scalar(30, 30, 30));
    const int cell = std::max(1, static_cast<int>(map.resolution() * sc / 2));
    for (const auto& o : occ) {
      if (!box.contains(o)) continue;
      // The top view shows voxels above the site's floor only, so the ground does not cover the view.
      if (view == 0 && o.z() < s.site.z() - 0.5 * map.resolution()) continue;
      cv::circle(img, px(o), cell, cv::Scalar(120, 120, 120), -1);
    }
    for (std::size_t i = 1; i < s.result.rrt_path.size(); ++i) {
      cv::line(img, px(s.result.rrt_path[i - 1]), px(s.result.rrt_path[i]), cv::Scalar(220, 220, 220), 1, cv::LINE_AA);
    }
    for (std::size_t i = 1; i < states.size(); ++i) {
      cv::Mat v(1, 1, CV_8UC1, cv::Scalar(static_cast<int>(255.0 * states[i].v.norm() / vmax)));
      cv::Mat c;
      cv::applyColorMap(v, c, cv::COLORMAP_JET);
      const cv::Vec3b col = c.at<cv::Vec3b>(0, 0);
      cv::line(img, px(states[i - 1].p), px(states[i].p), cv::Scalar(col[0], col[1], col[2]), 2, cv::LINE_AA);
    }
    for (const auto& w : s.result.waypoints) cv::circle(img, px(w), 5, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
    cv::drawMarker(img, px(s.site), cv::Scalar(255, 255, 0), cv::MARKER_CROSS, 16, 2);
    cv::putText(img, view == 0 ? "top (x right, y up)" : "side (x right, z up)", cv::Point(10, 20), cv::FONT_HERSHEY_SIMPLEX,
                0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    views.push_back(img);
  }
  cv::hconcat(views, out);
  return out;
}

// trajectory.json: the plan's start, site and settings, the RRT* path and the waypoints, the minimum-snap segments and
// their states at 100 Hz, the look point of a confirmation, and the statistics.
ojson trajectoryToJson(const PlanJob& job, const PlanSummary& s, const plan::PlannerParams& params,
                     const std::vector<plan::TrajectoryState>& states, const Eigen::Vector3d& hover, double confirm_at_s,
                     const DepthNoise& noise, double tilt_deg) {
  ojson j;
  j["format"] = "autoland-trajectory";
  j["version"] = 1;
  j["start_W"] = io::vec3ToJson(s.start);
  j["site_W"] = io::vec3ToJson(s.site);
  j["params"] = {{"uav_radius_m", job.params.uav_radius_m}, {"margin_m", job.params.margin_m},
                 {"approach_height_m", params.approach_height_m}, {"v_max_mps", job.params.v_max_mps},
                 {"a_max_mps2", job.params.a_max_mps2}, {"k_T", job.params.k_T}, {"resolution_m", job.resolution_m},
                 {"seed", job.params.seed}};
  ojson rrt = ojson::array(), wps = ojson::array();
  for (const auto& w : s.result.rrt_path) rrt.push_back(io::vec3ToJson(w));
  for (const auto& w : s.result.waypoints) wps.push_back(io::vec3ToJson(w));
  j["rrt_path"] = rrt;
  j["waypoints"] = wps;
  ojson segs = ojson::array();
  for (const auto& seg : s.result.trajectory.segments) {
    ojson c;
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) c[names[a]] = std::vector<double>(seg.c[a].data(), seg.c[a].data() + plan::kCoeffs);
    segs.push_back({{"T_s", seg.T}, {"coefficients", c}});
  }
  j["segments"] = segs;
  j["yaw"] = "held at 0 rad";
  ojson st = ojson::array();
  for (const auto& x : states) {
    st.push_back({{"t", x.t}, {"p", io::vec3ToJson(x.p)}, {"v", io::vec3ToJson(x.v)}, {"a", io::vec3ToJson(x.a)}, {"j", io::vec3ToJson(x.j)}, {"yaw", 0.0}});
  }
  j["states_100hz"] = st;
  if (job.confirm) {
    const double depth = s.confirm_height_m / std::cos(degToRad(tilt_deg));  // along the optical axis
    j["confirm"] = {{"hover_W", io::vec3ToJson(hover)}, {"height_m", s.confirm_height_m}, {"at_s", confirm_at_s},
                    {"depth_m", depth}, {"sigma_z_m", noise.sigmaAt(depth)}, {"noise_k_per_m", noise.k_per_m},
                    {"what", "the UAV stops here, the site on its camera's optical axis, and detects again; it descends only "
                             "onto a resolved site within 0.5 m, or onto the site itself when its footprint is flat within "
                             "the depth's noise (docs/mission.md)"}};
  } else {
    j["confirm"] = nullptr;
  }
  j["stats"] = {{"duration_s", s.result.trajectory.duration()}, {"length_m", s.length_m},
                {"snap_cost", s.result.trajectory.snap_cost}, {"peak_v_mps", s.result.trajectory.peak(1)},
                {"peak_a_mps2", s.result.trajectory.peak(2)}, {"planning_s", s.result.planning_s}, {"rrt_s", s.result.rrt_s},
                {"repairs", s.result.repairs}, {"stop_and_go", s.result.stop_and_go}, {"frames_in_map", s.frames}};
  return j;
}

}  // namespace

PlanSummary runPlanJob(const PlanJob& job) {
  if (!(job.resolution_m >= 0.05 && job.resolution_m <= 5.0)) throw std::invalid_argument("--resolution must be 0.05 to 5 m");
  if (!(job.max_range_m > 0 && job.max_range_m <= 500)) throw std::invalid_argument("--max-range must be in (0, 500] m");
  if (!(job.clear_radius_m >= 0 && job.clear_radius_m <= 20)) throw std::invalid_argument("--clear-radius must be 0 to 20 m");
  job.params.validate();
  const io::DatasetReader reader(job.dataset);
  const std::string scene = job.scene.empty() ? reader.info().scenes.front() : job.scene;
  const auto frames = reader.frames(scene);
  Eigen::Vector3d site;
  if (job.site_W) {
    site = *job.site_W;
  } else if (!job.from_sites.empty()) {
    site = siteFromSites(job.from_sites, job.mode);
  } else {
    throw std::invalid_argument("give --site X,Y,Z or --from-sites sites.json");
  }
  plan::OccupancyMap map(job.resolution_m);
  for (const auto& f : frames) map.integrate(reader.loadDepth(scene, f), reader.info().camera, f.T_W_C, job.max_range_m);
  // The UAV was at every frame's camera position: that volume is free (its downward camera never saw it).
  for (const auto& f : frames) map.clearSphere(f.T_W_C.translation(), job.clear_radius_m);
  PlanSummary s;
  s.frames = frames.size();
  s.site = site;
  s.start = job.start_W ? *job.start_W : frames.back().T_W_C.translation();
  plan::PlannerParams params = job.params;
  DepthNoise noise;
  Eigen::Vector3d hover = site;
  double confirm_at_s = 0.0;
  if (job.confirm) {
    // The sensor the dataset was flown with: its stereo rig, else the noise of its depth (exact: none).
    noise = reader.info().sensor.baseline_m() > 0.0 ? reader.depthNoise(io::FrameSource{io::FrameSource::Depth::kStereo})
                                           : reader.depthNoise(io::FrameSource{});
    // The look point: confirm_height_m above the site, stood back along x (the trajectory's yaw is 0) so that the
    // tilted camera sees the site on its optical axis; the height halves while no plan reaches it.
    const double tilt = degToRad(frames.back().tilt_deg);
    if (!map.representable(site)) {
      char b[200];
      std::snprintf(b, sizeof b, "the site (%g, %g, %g) is outside the range of the occupancy map", site.x(), site.y(), site.z());
      throw plan::PlanningError(plan::PlanningError::Kind::kInvalidRequest, b);
    }
    double h = std::max(params.approach_height_m, confirmationHeight(noise, tilt));
    for (;;) {
      hover = site + Eigen::Vector3d(-h * std::tan(tilt), 0, h);
      try {
        s.result = plan::planFlight(map, s.start, hover, params);
        const plan::PlanResult down = plan::planLanding(map, hover, site, params);
        confirm_at_s = s.result.trajectory.duration();
        plan::appendPlan(s.result, down);
        break;
      } catch (const plan::PlanningError& e) {
        if (h <= params.approach_height_m + 1e-9) {
          char b[120];
          std::snprintf(b, sizeof b, "no plan reaches the look point above the site (%g, %g, %g) and lands from it: ", site.x(),
                        site.y(), site.z());
          throw plan::PlanningError(e.kind(), b + std::string(e.what()));
        }
        h = std::max(params.approach_height_m, 0.5 * h);
      }
    }
    s.confirm_height_m = h;
  } else {
    s.result = plan::planLanding(map, s.start, site, params);
  }
  ensureWritableDirectory(job.out);
  // trajectory.json is written last and stands for the whole plan: an earlier run's goes first, so that a run
  // killed between the files never leaves an old trajectory beside this run's waypoints and picture.
  std::error_code gone;
  fs::remove(job.out / "trajectory.json", gone);
  const auto states = plan::sample(s.result.trajectory, 0.01);
  for (std::size_t i = 1; i < states.size(); ++i) s.length_m += (states[i].p - states[i - 1].p).norm();
  const ojson j = trajectoryToJson(job, s, params, states, hover, confirm_at_s, noise, frames.back().tilt_deg);
  std::string csv = "index,t_s,x_m,y_m,z_m,yaw_rad\n";
  double t = 0;
  for (std::size_t i = 0; i < s.result.waypoints.size(); ++i) {
    const auto& w = s.result.waypoints[i];
    char line[160];
    std::snprintf(line, sizeof(line), "%zu,%.4f,%.4f,%.4f,%.4f,0\n", i, t, w.x(), w.y(), w.z());
    csv += line;
    if (i < s.result.trajectory.segments.size()) t += s.result.trajectory.segments[i].T;
  }
  writeFileAtomic(job.out / "waypoints.csv", csv);
  io::writePng(job.out / "plan.png", picture(map, s));
  writeFileAtomic(job.out / "trajectory.json", j.dump(1) + "\n");
  return s;
}

}  // namespace autoland::jobs
