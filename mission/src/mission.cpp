#include "internal.hpp"
#include "mesh.hpp"

#include <autoland/base/check.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/core/depth_noise.hpp>
#include <autoland/core/footprint_check.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/pictures.hpp>
#include <autoland/io/sites_json.hpp>
#include <autoland/scenes/scene.hpp>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_set>

namespace autoland::mission {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }
ojson vec(const Eigen::Vector3d& v) { return ojson::array({v.x(), v.y(), v.z()}); }

void validate(const MissionJob& j) {
  const std::string who = "mission";
  checkPositive(who, "--duration-s", j.duration_s);
  checkRange(who, "--duration-s", j.duration_s, 1e-3, 86400);
  if (j.strategy != "nbv" && j.strategy != "lawnmower" && j.strategy != "both") {
    throw std::invalid_argument("--strategy must be nbv, lawnmower or both, got '" + j.strategy + "'");
  }
  if (j.depth != "truth" && j.depth != "stereo") throw std::invalid_argument("--depth must be truth or stereo, got '" + j.depth + "'");
  if (j.situation != "planned" && j.situation != "low-battery" && j.situation != "lost-link") {
    throw std::invalid_argument("--situation must be planned, low-battery or lost-link, got '" + j.situation + "'");
  }
  checkRange(who, "--rate-hz", j.rate_hz, 0.1, 30);
  checkRange(who, "--v-max", j.v_max_mps, 0.1, 30);
  checkRange(who, "--a-max", j.a_max_mps2, 0.1, 30);
  checkRange(who, "--yaw-rate", j.yaw_rate_max_rps, 0.01, 10);
  checkRange(who, "--altitude-m", j.altitude_m, 2, 200);
  checkRange(who, "--mount-tilt-deg", j.mount_tilt_deg, 0, 60);
  checkRange(who, "--overlap", j.overlap, 0, 0.9);
  checkRange(who, "--margin-m", j.margin_m, 0, 1000);
  checkRange(who, "--max-range", j.max_range_m, 1, 200);
  checkRange(who, "--clear-radius", j.clear_radius_m, 0, 20);
  checkRange(who, "--battery-s", j.battery_s, 0, 1e6);
  if (j.min_cluster_sites < 1 || j.min_cluster_sites > 1000000) throw std::invalid_argument("--min-cluster-sites must be 1 to 1e6");
  if (j.map_stride < 1 || j.map_stride > 64) throw std::invalid_argument("the mapping stride must be 1 to 64");
  if (j.methods.empty()) throw std::invalid_argument("--methods needs at least one method");
  if (j.start_W && !j.start_W->allFinite()) throw std::invalid_argument("--start must be finite");
  j.nbv.validate();
  j.planner.validate();
}

// The scene, its renderer, the mission box, what the metric counts, and the start.
struct World {
  scenes::Scene scene;
  scenes::SceneRecipe recipe;
  std::string scene_json, scene_id;
  std::unique_ptr<datasets::EmbreeRenderer> renderer;
  Eigen::AlignedBox3d box;
  double ground_z = 0, fly_z = 0, tallest_z = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  cv::Mat top;  // CV_32FC1 top-surface height per grid column (NaN: none)
};

// The scene directory's files are known to exist (runMission checks them first).
World loadWorld(const MissionJob& job) {
  const fs::path ply = job.scene_dir / "scene.ply", recipe = job.scene_dir / "scene.json";
  World w;
  w.scene = scenes::readScenePly(ply);
  w.scene_json = readTextFile(recipe);
  w.recipe = scenes::readSceneRecipe(recipe);
  w.scene_id = fs::absolute(job.scene_dir).lexically_normal().filename().string();
  if (w.scene_id.empty()) w.scene_id = "scene";
  w.renderer = std::make_unique<datasets::EmbreeRenderer>(w.scene, datasets::sceneMaterials(w.scene, w.recipe), datasets::LightSettings());
  const Eigen::AlignedBox3f ground = w.scene.bounds(SemanticClass::kTerrain);
  if (ground.isEmpty()) throw std::invalid_argument("the scene has no Terrain to fly over");
  const double x0 = ground.min().x() + job.margin_m, x1 = ground.max().x() - job.margin_m;
  const double y0 = ground.min().y() + job.margin_m, y1 = ground.max().y() - job.margin_m;
  if (!(x1 - x0 > 4 && y1 - y0 > 4)) throw std::invalid_argument("the scene is too small for the box's margin (--margin-m)");
  // The top surface over the box's columns (the metric counts the air above it).
  const double res = 0.5;
  const int nx = static_cast<int>(std::ceil((x1 - x0) / res)), ny = static_cast<int>(std::ceil((y1 - y0) / res));
  w.top = cv::Mat(ny, nx, CV_32FC1);
  tbb::parallel_for(0, ny, [&](int r) {
    for (int c = 0; c < nx; ++c) {
      double z = 0;
      const bool hit = w.renderer->surfaceBelow(x0 + (c + 0.5) * res, y0 + (r + 0.5) * res, &z, nullptr);
      w.top.at<float>(r, c) = hit ? static_cast<float>(z) : std::numeric_limits<float>::quiet_NaN();
    }
  });
  double lowest = std::numeric_limits<double>::infinity(), tallest = -lowest;
  for (int r = 0; r < ny; ++r) {
    for (int c = 0; c < nx; ++c) {
      const float z = w.top.at<float>(r, c);
      if (!std::isfinite(z)) continue;
      lowest = std::min(lowest, static_cast<double>(z));
      tallest = std::max(tallest, static_cast<double>(z));
    }
  }
  if (!std::isfinite(lowest)) throw std::invalid_argument("the box holds no surface to map");
  w.tallest_z = tallest;
  const Eigen::Vector2d corner(x0 + 5.0, y0 + 5.0);
  w.ground_z = w.renderer->terrainHeight(corner.x(), corner.y());
  if (!std::isfinite(w.ground_z)) w.ground_z = lowest;
  const double rho = job.nbv.rho_m + res * std::sqrt(3.0) / 2.0;
  // The flight altitude clears the tallest geometry in the box by the inflation and 2 m.
  w.fly_z = std::max(w.ground_z + job.altitude_m, tallest + rho + 2.0);
  w.box = Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, lowest - 0.5), Eigen::Vector3d(x1, y1, w.fly_z + rho + 0.5));
  w.start = job.start_W ? *job.start_W : Eigen::Vector3d(corner.x(), corner.y(), w.fly_z);
  if (!w.box.contains(w.start)) {
    throw std::invalid_argument("the start is outside the mission box (x " + std::to_string(x0) + ".." + std::to_string(x1) + ", y " +
                                std::to_string(y0) + ".." + std::to_string(y1) + ", z up to " + std::to_string(w.box.max().z()) + ")");
  }
  if (!w.renderer->clearOfGeometry(w.start, job.clear_radius_m + job.planner.uav_radius_m)) {
    throw std::invalid_argument("the start is inside or within " + std::to_string(job.clear_radius_m + job.planner.uav_radius_m) +
                                " m of the scene's geometry: no free space around it to take off in");
  }
  return w;
}

// Top-down class map of the box at 4 px per m.
TopView topView(const World& w) {
  TopView v;
  v.px_per_m = 4.0;
  v.x0 = w.box.min().x();
  v.y0 = w.box.min().y();
  const int W = static_cast<int>(w.box.sizes().x() * v.px_per_m), H = static_cast<int>(w.box.sizes().y() * v.px_per_m);
  v.bgr = cv::Mat(H, W, CV_8UC3, cv::Scalar(40, 40, 40));
  tbb::parallel_for(0, H, [&](int r) {
    for (int c = 0; c < W; ++c) {
      double z = 0;
      Eigen::Vector3d n;
      std::uint8_t cls = 255;
      const double x = v.x0 + (c + 0.5) / v.px_per_m, y = v.y0 + (H - 1 - r + 0.5) / v.px_per_m;
      if (!w.renderer->surfaceBelow(x, y, &z, &n, &cls) || cls >= kClasses.size()) continue;
      const auto& col = kClasses[cls].color;
      const double shade = 0.55 + 0.45 * std::clamp(n.z(), 0.0, 1.0);
      v.bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(col[2] * shade), static_cast<uchar>(col[1] * shade),
                                            static_cast<uchar>(col[0] * shade));
    }
  });
  return v;
}

// A frame's own seed (stereo noise): the job's seed and the frame's index.
std::uint64_t frameSeed(std::uint64_t seed, int index) { return seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) * 0xBF58476D1CE4E5B9ull + 1; }

// The flight of one strategy.
class Flight {
 public:
  Flight(const World& w, const MissionJob& job, const std::string& strategy, const fs::path& dir)
      : w_(w), job_(job), dir_(dir), map_(0.5), grid_(w.box, 0.5), rng_(job.seed * 0x2545F4914F6CDD1Dull + (strategy == "nbv" ? 1 : 2)) {
    r_.result.strategy = strategy;
    r_.result.dir = dir;
    cam_.camera = PinholeCamera::defaultCamera();
    cam_.tilt_rad = degToRad(job.mount_tilt_deg);
    map_.trackChanges(true);
    const cv::Mat& top = w.top;
    const double x0 = w.box.min().x(), y0 = w.box.min().y();
    grid_.setMeasured([&](const Eigen::Vector3d& c) {
      const int col = static_cast<int>((c.x() - x0) / 0.5), row = static_cast<int>((c.y() - y0) / 0.5);
      if (col < 0 || row < 0 || col >= top.cols || row >= top.rows) return false;
      // The air between the top surface and the flight altitude: a downward camera never sees above itself.
      const float z = top.at<float>(row, col);
      return c.z() < w.fly_z && (!std::isfinite(z) || c.z() > z);
    });
    u0_ = grid_.unknownVolume();
    const auto& reg = detectorRegistry();
    for (const std::string& m : job.methods) {
      DetectorConfig config;
      if (&m == &job.methods.front()) config.preset = job.preset;
      // On stereo depth a method with a stereo preset uses it unless another is asked for (docs/mission.md).
      const auto& presets = reg.info(m).presets;
      if (config.preset.empty() && job.depth == "stereo" && std::find(presets.begin(), presets.end(), "stereo") != presets.end()) {
        config.preset = "stereo";
      }
      if (job.situation == "low-battery") config.preset = reg.info(m).emergency_preset;
      detectors_.push_back(reg.create(m, config));
      sequences_.push_back(std::make_unique<io::SequenceSites>(*detectors_.back(), config.preset, w.scene_id, job.depth, "truth"));
    }
    if (job.mesh) tsdf_ = std::make_unique<TsdfMesh>(0.1, 0.3, job.max_range_m);
    if (job.depth == "stereo") {
      sgbm_ = sensor::SgbmSettings::forRig(rig_, cam_.camera, 2.0);
      noise_ = DepthNoise::fromRig(sensor::StereoModel::forSettings(sgbm_).sigma_d_px, rig_.fb(cam_.camera));
    }
    if (job.save_frames) {
      ojson extra;
      extra["mission"] = {{"strategy", strategy}, {"seed", job.seed}, {"rate_hz", job.rate_hz}, {"mount_tilt_deg", job.mount_tilt_deg}};
      extra["seed"] = job.seed;
      // The stereo camera as `render` records it, so that detect and eval take --depth stereo on the frames.
      ojson st = {{"method", job.depth == "stereo" ? "sgbm" : "none"}};
      if (job.depth == "stereo") {
        extra["rig"] = {{"type", "rectified stereo"}, {"baseline_m", rig_.baseline_m},
                        {"right_camera", "T_W_R = T_W_C * translation(baseline_m, 0, 0), the same intrinsics"},
                        {"fb_px_m", rig_.fb(cam_.camera)}};
        st["nearest_m"] = 2.0;
        st["sgbm"] = {{"mode", "SGBM (5 paths)"}, {"num_disparities", sgbm_.num_disparities}, {"block_size", sgbm_.block_size},
                      {"P1", sgbm_.p1()}, {"P2", sgbm_.p2()}, {"image_noise_dn", sgbm_.image_noise_dn}};
        st["model"] = {{"sigma_d_px", sensor::StereoModel::forSettings(sgbm_).sigma_d_px}};
      }
      extra["stereo"] = st;
      writer_ = std::make_unique<io::DatasetWriter>(dir / "frames", cam_.camera, "autoland mission", io::SensorDescription{}, extra.dump());
      writer_->beginScene(w.scene_id, w.scene_json);
    }
    // Default capacity: the budget (half of it in the low-battery situation) plus the reserve to land from
    // the box's far corner with its margin, so that only the low-battery situation lands early.
    const double reserve = 1.5 * (w.box.sizes().head<2>().norm() / (0.5 * job.v_max_mps) + 10.0);
    battery_ = job.battery_s > 0 ? job.battery_s : (job.situation == "low-battery" ? 0.5 : 1.2) * job.duration_s + reserve;
    capacity_ = battery_;
    pos_ = w.start;
    map_.clearSphere(pos_, job.clear_radius_m);
    grid_.update(map_);
  }

  FlownStrategy run() {
    const auto t_wall = Clock::now();
    capture(0.0, pos_, yaw_);
    bool done = false;
    std::vector<plan::NbvNode> carry;
    plan::LawnmowerPlan mower;
    std::size_t next_wp = 0;
    if (r_.result.strategy == "lawnmower") {
      const Eigen::AlignedBox2d area(w_.box.min().head<2>(), w_.box.max().head<2>());
      const double fov_h = 2.0 * std::atan(cam_.camera.width * 0.5 / cam_.camera.fx);
      mower = plan::planLawnmower(area, w_.fly_z, w_.fly_z - w_.ground_z, fov_h, job_.overlap);
      note_ = "lawn-mower: " + std::to_string(mower.rows) + " rows " + std::to_string(mower.spacing_m) + " m apart";
    }
    while (!done && t_ < job_.duration_s && !stop_) {
      Eigen::Vector3d to;
      double to_yaw = yaw_;
      if (r_.result.strategy == "nbv") {
        const auto t_plan = Clock::now();
        const plan::NbvResult nr = plan::planNextBestView(grid_, cam_, pos_, yaw_, job_.nbv, rng_, carry);
        plan_ms_.push_back(1e3 * seconds(t_plan));
        if (nr.finished || !nr.next) {
          exploration_finished_ = true;
          break;
        }
        carry.clear();
        for (std::size_t k = 2; k < nr.best_branch.size(); ++k) carry.push_back(nr.tree[static_cast<std::size_t>(nr.best_branch[k])]);
        to = nr.next->p;
        to_yaw = nr.next->yaw;
      } else {
        if (next_wp >= mower.waypoints.size()) {
          exploration_finished_ = true;
          break;
        }
        to = mower.waypoints[next_wp++];
        const Eigen::Vector3d d = to - pos_;
        if (d.head<2>().norm() > 1e-6) to_yaw = std::atan2(d.y(), d.x());
      }
      fly(plan::Leg::make(pos_, to, yaw_, to_yaw, job_.v_max_mps, job_.a_max_mps2, job_.yaw_rate_max_rps));
    }
    r_.result.wall_s = seconds(t_wall);
    land();
    finishSeries();
    if (job_.mesh) buildMesh();
    r_.result.wall_s = seconds(t_wall);
    return std::move(r_);
  }

 private:
  // Flies a leg; frames at the camera rate (the next one due after the last).
  void fly(const plan::Leg& leg) {
    const double t0 = t_;
    const double period = 1.0 / job_.rate_hz;
    Eigen::Vector3d prev = pos_;
    while (!stop_) {
      const double t_next = next_frame_t_;
      if (t_next > t0 + leg.T || t_next > job_.duration_s) break;
      Eigen::Vector3d p;
      double v = 0, yaw = 0;
      leg.state(t_next - t0, &p, &v, &yaw);
      path_m_ += (p - prev).norm();
      prev = p;
      drain(t_next - t_, v);
      t_ = t_next;
      pos_ = p;
      yaw_ = yaw;
      capture(t_, p, yaw);
      next_frame_t_ += period;
      checkSituation();
    }
    if (stop_ || t0 + leg.T > job_.duration_s) return;  // stopped on the way (the landing starts from here)
    Eigen::Vector3d p;
    double v = 0, yaw = 0;
    leg.state(leg.T, &p, &v, &yaw);
    path_m_ += (p - prev).norm();
    drain(t0 + leg.T - t_, 0.0);
    t_ = t0 + leg.T;
    pos_ = p;
    yaw_ = yaw;
    map_.clearSphere(pos_, job_.clear_radius_m);
    grid_.update(map_);
    if (t_ < job_.duration_s) checkSituation();
  }

  // Energy in hover-seconds: hovering costs 1 per second, full speed 1.2.
  void drain(double dt, double speed) {
    const double s = speed / job_.v_max_mps;
    battery_ -= dt * (1.0 + 0.2 * s * s);
  }

  // The reserve to reach the best cluster at half the top speed and descend, with 50 % margin.
  double reserveFor(const Eigen::Vector3d& site) const {
    const double d = (site - pos_).norm();
    return 1.5 * (d / (0.5 * job_.v_max_mps) + 10.0);
  }

  void checkSituation() {
    if (job_.situation == "lost-link" && t_ >= 0.5 * job_.duration_s) {
      stop_ = true;
      stop_reason_ = "the link was lost at t = " + fmt(t_) + " s (half the budget): land at the safe cluster closest to the remote station";
      return;
    }
    const Eigen::Vector3d target = best_cluster_ ? *best_cluster_ : w_.start;
    if (battery_ <= reserveFor(target)) {
      stop_ = true;
      stop_reason_ = "battery at " + fmt(100.0 * battery_ / capacity_) + " %, the reserve to land: land now";
    }
  }

  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
  }

  // Renders the view at T_W_C into img; with stereo depth also the right image and SGBM's depth, its sensor noise
  // drawn from noise_seed. Returns the depth the detectors and the maps see (img's rendered or stereo depth).
  const cv::Mat& sense(const Eigen::Isometry3d& T_W_C, FrameImages& img, std::uint64_t noise_seed) {
    w_.renderer->render(cam_.camera, T_W_C, img);
    if (job_.depth != "stereo") return img.depth_m;
    FrameImages right;
    w_.renderer->render(cam_.camera, rig_.rightPose(T_W_C), right);
    img.rgb_right = right.rgb;
    img.depth_stereo_m = sensor::disparityToDepth(sensor::matchSgbm(img.rgb, img.rgb_right, sgbm_, noise_seed), rig_, cam_.camera);
    return img.depth_stereo_m;
  }

  // The detectors' frame of a sensed view, with the depth's sigma unless the depth is exact.
  DetectorFrame detectorFrame(const std::string& id, const cv::Mat& depth, const FrameImages& img, const Eigen::Isometry3d& T_W_C) const {
    DetectorFrame f;
    f.frame_id = id;
    f.depth_m = depth;
    f.rgb = img.rgb;
    f.camera = cam_.camera;
    f.T_W_C = T_W_C;
    if (!noise_.exact()) depthSigmaMap(depth, DepthRange{}, noise_, f.depth_sigma_m);
    return f;
  }

  void capture(double t, const Eigen::Vector3d& p, double yaw) {
    const Eigen::Isometry3d T_W_C = cam_.pose(p, yaw);
    FrameImages img;
    auto t_stage = Clock::now();
    const cv::Mat& depth = sense(T_W_C, img, frameSeed(job_.seed, frames_));
    render_ms_ += 1e3 * seconds(t_stage);
    t_stage = Clock::now();
    integrateView(depth, cam_.camera, job_.map_stride, T_W_C, p);
    map_ms_ += 1e3 * seconds(t_stage);
    if (!w_.renderer->clearOfGeometry(p, job_.planner.uav_radius_m)) ++collisions_;
    t_stage = Clock::now();
    const io::FrameRecord rec = io::viewRecord(frames_, p.x(), p.y(), std::max(0.0, p.z() - w_.ground_z), job_.mount_tilt_deg,
                                               std::fmod(radToDeg(yaw) + 360.0, 360.0), T_W_C);
    const DetectorFrame f = detectorFrame(rec.frame_id, depth, img, T_W_C);
    for (std::size_t m = 0; m < detectors_.size(); ++m) {
      DetectorOutput out = detectors_[m]->process(f);
      sequences_[m]->add(f.frame_id, std::move(out.candidates));
    }
    detect_ms_ += 1e3 * seconds(t_stage);
    if (tsdf_) {
      t_stage = Clock::now();
      tsdf_->integrate(img.rgb, depth, cam_.camera, T_W_C);
      tsdf_ms_ += 1e3 * seconds(t_stage);
      // The true surface this frame saw, for the mesh's completeness: every 8th pixel, 5 cm apart at most once.
      for (int v = 4; v < img.depth_m.rows; v += 8) {
        for (int u = 4; u < img.depth_m.cols; u += 8) {
          const float z = img.depth_m.at<float>(v, u);
          if (!(z > 0) || z > job_.max_range_m) continue;
          const Eigen::Vector3d q = T_W_C * cam_.camera.backProject(u, v, z);
          const std::int64_t key = (static_cast<std::int64_t>(std::floor(q.x() / 0.05)) * 73856093) ^
                                   (static_cast<std::int64_t>(std::floor(q.y() / 0.05)) * 19349663) ^
                                   (static_cast<std::int64_t>(std::floor(q.z() / 0.05)) * 83492791);
          if (seen_keys_.insert(key).second) seen_.push_back(q.cast<float>());
        }
      }
    }
    if (writer_) writer_->writeFrame(rec, img);
    path_.push_back(p);
    ++frames_;
    SeriesPoint s;
    s.t_s = t;
    s.unknown_m3 = grid_.unknownVolume();
    s.known_m3 = grid_.knownVolume();
    s.u = u0_ > 0 ? s.unknown_m3 / u0_ : 0.0;
    s.path_m = path_m_;
    s.frames = frames_;
    s.sites = static_cast<int>(sequences_.front()->sites().size());
    s.battery = battery_ / capacity_;
    // The clusters once a frame: the series counts them, the battery check flies to the best.
    const std::vector<Cluster> clusters = sequences_.front()->sites().clusters();
    s.clusters = static_cast<int>(clusters.size());
    if (!clusters.empty()) best_cluster_ = clusters.front().p_W;
    r_.result.series.push_back(s);
    if (job_.progress && frames_ % 20 == 0) {
      char line[200];
      std::snprintf(line, sizeof line, "%s: t %.0f s, u %.3f, %d frames, %d sites", r_.result.strategy.c_str(), t, s.u, frames_, s.sites);
      job_.progress(line);
    }
  }

  // The height above a site where the rig resolves its footprint (MissionJob::confirm).
  double confirmHeight() const { return confirmationHeight(noise_, cam_.tilt_rad); }

  // The point h above the site from which the camera, at yaw, sees the site on its optical axis (the tilted
  // camera looks ahead: the UAV stands back by h tan(tilt)).
  Eigen::Vector3d lookPoint(const Eigen::Vector3d& site, double h, double yaw) const {
    return site + Eigen::Vector3d(0, 0, h) - h * std::tan(cam_.tilt_rad) * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
  }

  // Flies to a look point at the site for height h. First heading toward the site from where the UAV is: the
  // look point then lies near the line of sight along which the UAV's tilted camera saw the site, space the map
  // knows to be free; then its own heading, then the first's quarter, three-quarter and half turns. The height
  // halves (not below h_min) while no look point can be planned to. Turning costs its time at the yaw-rate
  // limit. Returns the height reached; throws the last PlanningError.
  double flyToLook(const Eigen::Vector3d& site, double h, double h_min, const plan::PlannerParams& pp) {
    const Eigen::Vector2d to_site = (site - pos_).head<2>();
    const double toward = to_site.norm() > 0.1 ? std::atan2(to_site.y(), to_site.x()) : yaw_;
    for (;;) {
      std::optional<plan::PlanningError> last;
      for (const double heading : {toward, yaw_, toward + 0.5 * kPi, toward - 0.5 * kPi, toward + kPi}) {
        const double yaw = plan::wrapAngle(heading);
        const double turn = plan::wrapAngle(yaw - yaw_);
        try {
          const plan::PlanResult pr = plan::planFlight(map_, pos_, lookPoint(site, h, yaw), pp);
          const auto states = plan::sample(pr.trajectory, 1.0 / job_.rate_hz);
          flyStates(states, states.size() - 1, site);
          pos_ = lookPoint(site, h, yaw);
          const double dt = std::fabs(turn) / job_.yaw_rate_max_rps;
          drain(dt, 0.0);
          t_ += dt;
          yaw_ = yaw;
          return h;
        } catch (const plan::PlanningError& e) {
          last = e;
        }
      }
      if (h <= h_min + 1e-9) throw *last;
      h = std::max(h_min, 0.5 * h);
    }
  }

  // Flies the sampled states (at the camera rate) up to index last (the path, the battery and the clock), ending
  // there. The camera keeps running: each state's view goes into the map (not to the detectors), so that the
  // air the UAV descends into is known by the time it plans the next, lower look point. (With stereo depth each
  // view is a stereo render and SGBM: in cli.mission.city_stereo's low stereo mission 156 views, 52 s of its 103 s wall. A
  // view every 1.5 m instead, 38 views, landed 1 of the 3 rubble-field missions of scripts/stereo-missions.sh
  // that every view landed; docs/results.md.)
  void flyStates(const std::vector<plan::TrajectoryState>& states, std::size_t last, const Eigen::Vector3d& site) {
    for (std::size_t i = 1; i <= last && i < states.size(); ++i) {
      const double d = (states[i].p - states[i - 1].p).norm();
      path_m_ += d;
      path_.push_back(states[i].p);
      if (!w_.renderer->clearOfGeometry(states[i].p, 0.1) && (states[i].p - site).norm() > 0.6) ++collisions_;
      const double dt = states[i].t - states[i - 1].t;
      drain(dt, d / std::max(dt, 1e-9));
      t_ += dt;
      mapView(states[i].p);
    }
    if (last < states.size()) pos_ = states[last].p;
  }

  // A view's depth into the OctoMap and the exploration grid, every stride-th pixel per axis of camera's image
  // (the full camera and map_stride, or the map's rays already subsampled and 1); the air around the UAV at p is free.
  void integrateView(const cv::Mat& depth, const PinholeCamera& camera, int stride, const Eigen::Isometry3d& T_W_C,
                     const Eigen::Vector3d& p) {
    map_.integrate(depth, camera, T_W_C, job_.max_range_m, stride);
    map_.clearSphere(p, job_.clear_radius_m);
    grid_.update(map_);
  }

  // The view from p at the UAV's yaw, into the map only. Exact depth is rendered at the map's rays alone (the
  // pixels integrateView would take of a full render, and their depths, the same); stereo needs both full images.
  void mapView(const Eigen::Vector3d& p) {
    const auto t0 = Clock::now();
    const Eigen::Isometry3d T_W_C = cam_.pose(p, yaw_);
    const std::uint64_t noise_seed = frameSeed(job_.seed, 2000000 + mapped_views_++);
    if (job_.depth != "stereo") {
      const PinholeCamera rays = cam_.camera.subsampled(job_.map_stride);
      cv::Mat depth;
      w_.renderer->renderDepth(rays, T_W_C, depth);
      integrateView(depth, rays, 1, T_W_C, p);
    } else {
      FrameImages img;
      integrateView(sense(T_W_C, img, noise_seed), cam_.camera, job_.map_stride, T_W_C, p);
    }
    descent_views_ms_ += 1e3 * seconds(t0);
  }

  // The footprint check (core/footprint_check.hpp) with the planner's UAV radius, as mission.json records it.
  FootprintCheck checkFootprintAt(const cv::Mat& depth, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                                  const Eigen::Vector3d& site, const DepthNoise& noise) const {
    FootprintCheckParams p;
    p.radius_m = job_.planner.uav_radius_m;
    return checkFootprint(depth, camera, T_W_C, site, noise, p);
  }
  static ojson footprintJson(const FootprintCheck& c) {
    ojson j = {{"radius_m", c.radius_m}, {"cell_m", c.cell_m}, {"cells", c.cells}, {"cells_measured", c.cells_measured},
               {"ring_cells", c.ring_cells}, {"ring_cells_measured", c.ring_cells_measured}, {"sigma_z_m", c.sigma_z_m},
               {"resolved", c.resolved}, {"flat", c.flat()}};
    if (c.has_plane) {
      j["slope_deg"] = c.slope_deg;
      j["offset_m"] = c.offset_m;
      j["max_residual_m"] = c.max_residual_m;
      j["rms_residual_m"] = c.rms_residual_m;
      j["ring_max_rise_m"] = c.ring_max_rise_m;
    }
    j["allowed"] = {{"max_residual_m", c.max_residual_allowed_m}, {"rms_residual_m", c.rms_allowed_m},
                    {"ring_rise_m", c.rise_allowed_m}};
    if (!c.flat()) j["failed"] = c.failed;
    return j;
  }

  // One frame at the UAV's pose, detected by the landing method: the best candidate within radius_m of the site
  // (horizontally; in z 0.5 m, or 1 m plus 2 sigma while descending), resolved if need_resolved, if any; without
  // one, the site itself when its footprint is flat (job_.footprint_check). rec gets what was seen, and its
  // outcome: "confirmed" (at the last stage, or by a resolved flat footprint), "followed" or "not confirmed".
  struct Look {
    std::optional<Eigen::Vector3d> site;  // the site confirmed or followed
    bool confirmed = false;               // the descent ends here
  };
  Look confirmAt(const Eigen::Vector3d& site, ojson& rec, double radius_m, bool need_resolved) {
    const Eigen::Isometry3d T_W_C = cam_.pose(pos_, yaw_);
    FrameImages img;
    const cv::Mat& depth = sense(T_W_C, img, frameSeed(job_.seed, 1000000 + confirmations_));
    // The map learns what the low view sees, as it does from every exploration frame: the air around the site,
    // which the survey from high up saw past buildings or not at all, so that the next, lower look point can
    // be planned to.
    integrateView(depth, cam_.camera, job_.map_stride, T_W_C, pos_);
    const DetectorFrame f = detectorFrame("confirm-" + std::to_string(confirmations_), depth, img, T_W_C);
    ++confirmations_;
    const DetectorOutput out = detectors_.front()->process(f);
    int resolved = 0, near = 0;
    std::optional<Eigen::Vector3d> best;
    for (const Candidate& c : out.candidates) {  // best first
      resolved += c.resolved;
      const double dz = need_resolved ? 0.5 : 1.0 + 2.0 * c.sigma_height_m;
      const bool close = (c.p_W - site).head<2>().norm() <= radius_m && std::fabs(c.p_W.z() - site.z()) <= dz;
      if (!close || (need_resolved && !c.resolved)) continue;
      ++near;
      if (!best) best = c.p_W;
    }
    const Eigen::Vector3d site_C = T_W_C.inverse() * site;
    const double depth_at_site = site_C.z();
    // What the sensor gave over the footprint around the site: the share of pixels with a depth, and the
    // median of its error against the rendered depth there (the pixel box clamped to the image in doubles).
    if (depth_at_site > 0.0) {
      const Eigen::Vector2d uv = f.camera.project(site_C);
      const double r_px = f.camera.fx * 0.5 / depth_at_site;  // a 0.5 m disk
      const auto clampTo = [](double x, int size) { return static_cast<int>(std::clamp(std::floor(x), -1.0, static_cast<double>(size))); };
      int n = 0, valid = 0;
      std::vector<float> err;
      for (int v = clampTo(uv.y() - r_px, f.depth_m.rows); v <= clampTo(uv.y() + r_px, f.depth_m.rows); ++v) {
        for (int u = clampTo(uv.x() - r_px, f.depth_m.cols); u <= clampTo(uv.x() + r_px, f.depth_m.cols); ++u) {
          if (u < 0 || v < 0 || u >= f.depth_m.cols || v >= f.depth_m.rows || std::hypot(u - uv.x(), v - uv.y()) > r_px) continue;
          ++n;
          const float z = f.depth_m.at<float>(v, u), z_true = img.depth_m.at<float>(v, u);
          if (!(z > 0.0f) || !std::isfinite(z)) continue;
          ++valid;
          if (z_true > 0.0f) err.push_back(std::fabs(z - z_true));
        }
      }
      rec["site_px"] = {uv.x(), uv.y()};
      rec["depth_valid_share_at_site"] = n > 0 ? static_cast<double>(valid) / n : 0.0;
      if (!err.empty()) {
        std::nth_element(err.begin(), err.begin() + static_cast<long>(err.size() / 2), err.end());
        rec["depth_error_median_at_site_m"] = err[err.size() / 2];
      }
    }
    // The footprint check on the sensed depth with its noise, and on the rendered depth as exact (the truth's
    // view of the same rule). Without a resolved candidate near the site, a flat footprint confirms the site
    // itself at the plane's height (job_.footprint_check).
    const FootprintCheck fc = checkFootprintAt(f.depth_m, f.camera, T_W_C, site, noise_);
    rec["footprint_plane"] = footprintJson(fc);
    rec["footprint_plane_truth"] = footprintJson(checkFootprintAt(img.depth_m, f.camera, T_W_C, site, DepthNoise{}));
    // The footprint confirms, at any stage, only where the rig resolves it (the target within the margin of
    // confirmationHeight, FootprintCheck::confirms); above that a flat footprint with no candidate near is
    // followed down as the site itself.
    bool confirmed = need_resolved && best;
    rec["confirmed_by"] = confirmed ? ojson("detector") : ojson(nullptr);
    if (!best && job_.footprint_check && (need_resolved ? fc.confirms() : fc.flat())) {
      best = site + Eigen::Vector3d(0, 0, fc.offset_m);
      confirmed = fc.confirms();
      rec["confirmed_by"] = confirmed ? ojson("footprint") : ojson(nullptr);
      if (!confirmed) rec["followed"] = "footprint";
    }
    rec["from_W"] = vec(pos_);
    rec["height_m"] = pos_.z() - site.z();
    rec["depth_m"] = depth_at_site;
    rec["sigma_z_m"] = noise_.sigmaAt(depth_at_site);
    rec["candidates"] = out.candidates.size();
    rec["resolved"] = resolved;
    rec["near_site"] = near;
    rec["outcome"] = best ? (confirmed ? "confirmed" : "followed") : "not confirmed";
    if (best) rec["confirmed_W"] = vec(*best);
    return {best, confirmed};
  }

  void land();
  void finishSeries();
  void buildMesh();

  const World& w_;
  const MissionJob& job_;
  fs::path dir_;
  plan::OccupancyMap map_;
  plan::ExplorationGrid grid_;
  SplitMix64 rng_;
  plan::MountedCamera cam_;
  sensor::StereoRig rig_;
  sensor::SgbmSettings sgbm_;
  DepthNoise noise_;  // the depth's: the rig's with stereo, none for the rendered depth
  int confirmations_ = 0, mapped_views_ = 0;
  std::vector<std::unique_ptr<Detector>> detectors_;
  std::vector<std::unique_ptr<io::SequenceSites>> sequences_;
  std::unique_ptr<TsdfMesh> tsdf_;
  std::unique_ptr<io::DatasetWriter> writer_;
  std::vector<Eigen::Vector3f> seen_;
  std::unordered_set<std::int64_t> seen_keys_;
  FlownStrategy r_;
  std::vector<Eigen::Vector3d> path_;
  Eigen::Vector3d pos_;
  double yaw_ = 0.0, t_ = 0.0, next_frame_t_ = 0.0, path_m_ = 0.0, u0_ = 0.0;
  double battery_ = 0.0, capacity_ = 1.0;
  bool stop_ = false, exploration_finished_ = false;
  std::string stop_reason_, note_;
  int frames_ = 0, collisions_ = 0;
  std::optional<Eigen::Vector3d> best_cluster_;
  double render_ms_ = 0, map_ms_ = 0, detect_ms_ = 0, tsdf_ms_ = 0, landing_plan_s_ = 0, descent_views_ms_ = 0;
  std::vector<double> plan_ms_;
  ojson landing_json_ = ojson::object(), mesh_json_ = ojson::object();

 public:
  ojson stats() const {
    auto median = [](std::vector<double> v) {
      if (v.empty()) return -1.0;
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    const double n = std::max(1, frames_);
    return {{"render_ms_per_frame", render_ms_ / n}, {"map_ms_per_frame", map_ms_ / n}, {"detect_ms_per_frame", detect_ms_ / n},
            {"tsdf_ms_per_frame", tsdf_ms_ / n}, {"nbv_replans", plan_ms_.size()}, {"nbv_ms_per_replan_median", median(plan_ms_)},
            {"landing_planning_s", landing_plan_s_}, {"descent_views", mapped_views_}, {"descent_views_s", 1e-3 * descent_views_ms_},
            {"collisions", collisions_}};
  }
  const ojson& landingJson() const { return landing_json_; }
  const ojson& meshJson() const { return mesh_json_; }
  std::string stopReason() const { return stop_reason_; }
  std::string note() const { return note_; }
  bool explorationFinished() const { return exploration_finished_; }
  double batteryLeft() const { return battery_ / capacity_; }
};

void Flight::land() {
  const auto t_land = Clock::now();
  io::SequenceSites& seq = *sequences_.front();
  const io::SitesDocument& doc = seq.finish(w_.start);
  writeFileAtomic(dir_ / "sites.json", io::sitesToJson(doc));
  for (std::size_t m = 1; m < sequences_.size(); ++m) {
    writeFileAtomic(dir_ / ("sites-" + job_.methods[m] + ".json"), io::sitesToJson(sequences_[m]->finish(w_.start)));
  }
  // The situation's choice first, then the clusters best first (at most 5 tries), each only when it holds
  // at least min_cluster_sites sites: a cluster of one site is one pixel of one frame, never confirmed by
  // another view. The UAV flies to the cluster's site nearest its centroid (a point the detector found on
  // the surface; the centroid of a large cluster need not be).
  const auto& sites = seq.sites().sites();
  auto target = [&](const Cluster& c) {
    Eigen::Vector3d best = c.p_W;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t m : c.members) {
      const double e = (sites[m].p_W - c.p_W).squaredNorm();
      if (e < d) {
        d = e;
        best = sites[m].p_W;
      }
    }
    return best;
  };
  const std::size_t min_sites = static_cast<std::size_t>(job_.min_cluster_sites);
  std::vector<std::pair<Eigen::Vector3d, std::string>> order;
  if (job_.situation == "low-battery" && doc.low_battery && doc.low_battery->members.size() >= min_sites) {
    order.emplace_back(target(*doc.low_battery), "low-battery choice (best cluster, emergency preset)");
  }
  if (job_.situation == "lost-link" && doc.lost_link && doc.lost_link->members.size() >= min_sites) {
    order.emplace_back(target(*doc.lost_link), "lost-link choice (safe cluster closest to the remote station)");
  }
  for (const Cluster& c : doc.clusters) {
    if (c.members.size() < min_sites) continue;
    order.emplace_back(target(c), "cluster ranked " + std::to_string(&c - doc.clusters.data() + 1) + " (" +
                                      std::to_string(c.members.size()) + " sites)");
  }
  // Judged against the truth: every cluster (for the page) and the touchdown.
  eval::TruthParams truth;
  auto judge = [&](const Eigen::Vector3d& p) {
    const double half = 3.0;
    const eval::LandabilityMap lm = eval::computeLandability(
        [this](double x, double y, double* z, std::uint8_t* cls) { return w_.renderer->surfaceBelow(x, y, z, nullptr, cls); },
        cv::Rect2d(p.x() - half, p.y() - half, 2 * half, 2 * half), truth);
    return eval::judgeSite(lm, p);
  };
  for (std::size_t i = 0; i < doc.clusters.size() && i < 20; ++i) {
    r_.clusters.push_back(target(doc.clusters[i]));
    r_.cluster_safe.push_back(judge(r_.clusters.back()).safe);
  }
  ojson tries = ojson::array();
  plan::PlannerParams pp = job_.planner;
  pp.v_max_mps = job_.v_max_mps;
  pp.a_max_mps2 = job_.a_max_mps2;
  pp.seed = static_cast<int>(job_.seed % 2147483647);
  StrategyResult& res = r_.result;
  ojson confirmations = ojson::array();
  const double began_s = t_;
  for (std::size_t k = 0; k < order.size() && k < 5; ++k) {
    Eigen::Vector3d site = order[k].first;
    ojson tr = {{"site_W", vec(site)}, {"why", order[k].second}};
    try {
      if (job_.confirm) {
        // Descend over the site in stages, halving the height down to where the rig resolves its footprint; at
        // each stage look again and follow the best site near the target (within 2 m), at the last require a
        // resolved one within confirm_radius_m or, without one, the target's footprint flat within the noise.
        const double h_final = confirmHeight();
        double h = std::max(h_final, pos_.z() - site.z());
        std::optional<Eigen::Vector3d> confirmed = site;
        while (confirmed) {
          h = std::max(h_final, 0.5 * h);
          // Lower when no look point at the height asked for can be planned to (not below the lower of the
          // confirmation height and the landing's approach height).
          h = flyToLook(site, h, std::min(h_final, pp.approach_height_m), pp);
          const bool last = h <= h_final + 1e-9;
          ojson c = {{"site_W", vec(site)}, {"at_s", t_}, {"stage", last ? "confirm" : "descend"}};
          c["target_safe_in_truth"] = judge(site).safe;  // for judging the confirmation; no decision reads it
          const Look look = confirmAt(site, c, last ? job_.confirm_radius_m : 2.0, last);
          confirmed = look.site;
          confirmations.push_back(c);
          if (!confirmed || last || look.confirmed) break;
          site = *confirmed;
        }
        if (!confirmed) {
          tr["outcome"] = "not confirmed at " + fmt(pos_.z() - site.z()) + " m above the site";
          tries.push_back(tr);
          continue;
        }
        site = *confirmed;
        tr["confirmed_W"] = vec(site);
      }
      const plan::PlanResult pr = plan::planLanding(map_, pos_, site, pp);
      const auto states = plan::sample(pr.trajectory, 1.0 / job_.rate_hz);
      double len = 0;
      for (std::size_t i = 1; i < states.size(); ++i) len += (states[i].p - states[i - 1].p).norm();
      for (const auto& s : states) {
        path_.push_back(s.p);
        if (!w_.renderer->clearOfGeometry(s.p, 0.1) && (s.p - site).norm() > 0.6) ++collisions_;
      }
      r_.landing_states = states.size();
      drain(pr.trajectory.duration(), 0.5 * job_.v_max_mps);
      const eval::SiteTruth st = judge(site);
      res.landed = true;
      res.safe = st.safe;
      res.touchdown = site;
      res.flight_s = t_ + pr.trajectory.duration();
      res.path_m = path_m_ + len;
      res.landing_note = order[k].second;
      tr["outcome"] = "landed";
      landing_json_ = {{"site_W", vec(site)}, {"why", order[k].second}, {"from_W", vec(pos_)}, {"at_s", t_},
                       {"trajectory_s", pr.trajectory.duration()}, {"length_m", len}, {"waypoints", pr.waypoints.size()},
                       {"repairs", pr.repairs}, {"stop_and_go", pr.stop_and_go},
                       {"judgement", {{"safe", st.safe}, {"on_surface", st.on_surface}, {"debris", st.debris},
                                      {"z_error_m", std::isfinite(st.z_error_m) ? ojson(st.z_error_m) : ojson(nullptr)}}}};
      tries.push_back(tr);
      break;
    } catch (const plan::PlanningError& e) {
      tr["outcome"] = std::string("no plan: ") + e.what();
      tries.push_back(tr);
    }
  }
  if (!res.landed) {
    res.flight_s = t_;
    res.path_m = path_m_;
    res.landing_note = order.empty() ? "no cluster was found to land on"
                       : confirmations.empty() ? "no cluster could be reached"
                                               : "no cluster was confirmed from where the rig resolves its footprint";
  }
  landing_json_["tries"] = tries;
  landing_json_["began_s"] = began_s;
  landing_json_["confirm"] = job_.confirm;
  landing_json_["footprint_check"] = job_.confirm && job_.footprint_check;
  landing_json_["confirmations"] = confirmations;
  landing_json_["battery_left"] = batteryLeft();
  landing_plan_s_ = seconds(t_land);
  r_.path = path_;
}

void Flight::finishSeries() {
  StrategyResult& res = r_.result;
  res.frames = frames_;
  for (const SeriesPoint& s : res.series) {
    if (res.t50_s < 0 && s.u <= 0.5) res.t50_s = s.t_s;
    if (res.t10_s < 0 && s.u <= 0.1) res.t10_s = s.t_s;
  }
}

void Flight::buildMesh() {
  const auto t0 = Clock::now();
  const ColouredMesh mesh = tsdf_->extract();
  writeMeshPly(mesh, dir_ / "mesh.ply");
  writeMeshGlb(mesh, dir_ / "mesh.glb");
  const double extract_s = seconds(t0);
  const auto t1 = Clock::now();
  const MeshQuality q = measureMesh(mesh, w_.scene.vertices(), w_.scene.triangles(), seen_);
  StrategyResult& res = r_.result;
  res.accuracy_10 = q.accuracy_10;
  res.accuracy_20 = q.accuracy_20;
  res.completeness_10 = q.completeness_10;
  res.completeness_20 = q.completeness_20;
  mesh_json_ = {{"voxel_m", 0.1}, {"truncation_m", 0.3}, {"vertices", mesh.vertices.size()}, {"triangles", mesh.triangles.size()},
                {"accuracy", {{"within_0.1_m", q.accuracy_10}, {"within_0.2_m", q.accuracy_20}, {"vertices_checked", q.vertices_checked}}},
                {"completeness", {{"within_0.1_m", q.completeness_10}, {"within_0.2_m", q.completeness_20},
                                  {"seen_samples", seen_.size()}, {"samples_checked", q.samples_checked}}},
                {"files", {"mesh.ply", "mesh.glb"}}, {"extract_s", extract_s}, {"measure_s", seconds(t1)}};
}

ojson strategyJson(const FlownStrategy& f, const Flight& flight, const World& w, const MissionJob& job) {
  const StrategyResult& r = f.result;
  ojson j;
  j["format"] = "autoland-mission";
  j["version"] = 1;
  j["complete"] = true;
  j["strategy"] = r.strategy;
  j["scene"] = w.scene_id;
  j["scene_preset"] = w.recipe.params.preset;
  j["settings"] = {{"duration_s", job.duration_s}, {"depth", job.depth}, {"seed", job.seed}, {"situation", job.situation},
                   {"rate_hz", job.rate_hz}, {"v_max_mps", job.v_max_mps}, {"a_max_mps2", job.a_max_mps2},
                   {"yaw_rate_max_rps", job.yaw_rate_max_rps}, {"mount_tilt_deg", job.mount_tilt_deg}, {"overlap", job.overlap},
                   {"max_range_m", job.max_range_m}, {"clear_radius_m", job.clear_radius_m}, {"map_resolution_m", 0.5},
                   {"methods", job.methods}, {"min_cluster_sites", job.min_cluster_sites}};
  j["settings"]["nbv"] = paramsToJson(job.nbv, plan::NbvParams::table());
  j["box"] = {{"min_W", vec(w.box.min())}, {"max_W", vec(w.box.max())}, {"flight_altitude_z", w.fly_z},
              {"tallest_surface_z", w.tallest_z}, {"measured_m3", r.series.empty() ? 0.0 : r.series.front().unknown_m3 + r.series.front().known_m3}};
  j["start_W"] = vec(w.start);
  if (!flight.note().empty()) j["note"] = flight.note();
  j["exploration"] = {{"finished", flight.explorationFinished()}, {"stopped", flight.stopReason().empty() ? ojson(nullptr) : ojson(flight.stopReason())},
                      {"t50_s", r.t50_s >= 0 ? ojson(r.t50_s) : ojson(nullptr)}, {"t10_s", r.t10_s >= 0 ? ojson(r.t10_s) : ojson(nullptr)},
                      {"u_end", r.series.empty() ? 1.0 : r.series.back().u}};
  j["flight"] = {{"flight_s", r.flight_s}, {"path_m", r.path_m}, {"frames", r.frames}};
  j["landing"] = flight.landingJson();
  j["landing"]["landed"] = r.landed;
  j["landing"]["safe"] = r.safe;
  j["landing"]["note"] = r.landing_note;
  ojson cl = ojson::array();
  for (std::size_t i = 0; i < f.clusters.size(); ++i) cl.push_back({{"p_W", vec(f.clusters[i])}, {"safe_in_truth", f.cluster_safe[i] ? true : false}});
  j["clusters_best_first"] = cl;
  j["mesh"] = flight.meshJson();
  j["timing"] = flight.stats();
  j["timing"]["wall_s"] = r.wall_s;
  j["timing"]["simulated_s_per_wall_s"] = r.wall_s > 0 ? r.flight_s / r.wall_s : 0.0;
  ojson cols = ojson::array({"t_s", "unknown_m3", "known_m3", "u", "path_m", "frames", "sites", "clusters", "battery"});
  ojson rows = ojson::array();
  for (const SeriesPoint& s : r.series) {
    rows.push_back(ojson::array({s.t_s, s.unknown_m3, s.known_m3, s.u, s.path_m, s.frames, s.sites, s.clusters, s.battery}));
  }
  j["series"] = {{"columns", cols}, {"rows", rows}};
  return j;
}

}  // namespace

MissionSummary runMission(const MissionJob& job) {
  validate(job);
  if (!fs::exists(job.scene_dir / "scene.ply") || !fs::exists(job.scene_dir / "scene.json")) {
    throw IoError(job.scene_dir.string() + " is not a scene directory (scene.ply and scene.json are needed)");
  }
  // A re-run into the same directory first removes what claimed a finished mission, before anything else.
  std::vector<std::string> strategies = job.strategy == "both" ? std::vector<std::string>{"nbv", "lawnmower"} : std::vector<std::string>{job.strategy};
  std::error_code ec;
  for (const char* f : {"mission.json", "mission.html", "exploration.png"}) fs::remove(job.out / f, ec);
  for (const std::string& s : strategies) {
    for (const char* f : {"mission.json", "path.png"}) fs::remove(job.out / s / f, ec);
  }
  const World w = loadWorld(job);
  ensureWritableDirectory(job.out);
  const TopView view = topView(w);
  MissionSummary summary;
  std::vector<FlownStrategy> flown;
  std::vector<ojson> docs;
  for (const std::string& s : strategies) {
    const fs::path dir = job.strategy == "both" ? job.out / s : job.out;
    ensureWritableDirectory(dir);
    Flight flight(w, job, s, dir);
    FlownStrategy f = flight.run();
    io::writePng(dir / "path.png", pathPicture(view, f));
    docs.push_back(strategyJson(f, flight, w, job));
    if (job.strategy == "both") writeFileAtomic(dir / "mission.json", docs.back().dump(1) + "\n");
    summary.results.push_back(f.result);
    flown.push_back(std::move(f));
  }
  io::writePng(job.out / "exploration.png", explorationPlot(flown));
  // mission.json first (it is complete when written), the page that presents it after it.
  if (job.strategy == "both") {
    ojson j;
    j["format"] = "autoland-mission-comparison";
    j["version"] = 1;
    j["complete"] = true;
    j["strategies"] = ojson::array();
    for (std::size_t i = 0; i < flown.size(); ++i) j["strategies"].push_back({{"strategy", strategies[i]}, {"mission", strategies[i] + "/mission.json"}});
    writeFileAtomic(job.out / "mission.json", j.dump(1) + "\n");
  } else {
    writeFileAtomic(job.out / "mission.json", docs.front().dump(1) + "\n");
  }
  writeMissionPage(flown, view, w.box, job, w.scene_id, job.out / "mission.html");
  return summary;
}

}  // namespace autoland::mission
