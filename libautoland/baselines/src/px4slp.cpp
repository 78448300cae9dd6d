// PX4-Avoidance's safe landing planner (its grid, its landability test, its waypoint generator's hysteresis
// and patch search), behind the Detector interface (docs/baselines-impl.md, "px4slp").
#include <autoland/base/check.hpp>
#include <autoland/baselines/baselines.hpp>

#include "factory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::baselines {

// ---------------------------------------------------------------- parameters
Px4SlpParams Px4SlpParams::preset(const std::string& name) {
  Px4SlpParams p;
  if (name.empty() || name == "px4-default") return p;  // safe_landing_planner_node.cfg, waypoint_generator_node.cfg
  if (name == "px4-sim") {                              // + cfg/slpn.yaml, which its simulation launch file loads
    p.n_points_threshold = 1;
    return p;
  }
  throw std::invalid_argument("px4slp: no preset '" + name + "' (presets: px4-default, px4-sim)");
}

const ParamTable<Px4SlpParams>& Px4SlpParams::table() {
  using P = Px4SlpParams;
  static const ParamTable<P> t = [] {
    ParamTable<P> t;
    appendParams<P, CommonParams>(t, CommonParams::table(), [](P& p) -> CommonParams& { return p.common; });
    t.insert(t.end(), {
        {"grid_size_m", "m", 1, 200, "side of the square grid under the vehicle (PX4: 1 to 20)",
         [](P& p) -> ParamRef { return &p.grid_size_m; }},
        {"cell_size_m", "m", 0.01, 10, "cell size", [](P& p) -> ParamRef { return &p.cell_size_m; }},
        {"alpha", "", 0, 1, "temporal filter of each cell's mean and variance", [](P& p) -> ParamRef { return &p.alpha; }},
        {"n_points_threshold", "", 0, 1e7, "a cell needs at least this many points", [](P& p) -> ParamRef { return &p.n_points_threshold; }},
        {"std_dev_threshold", "m", 0, 100, "a cell's largest height spread", [](P& p) -> ParamRef { return &p.std_dev_threshold; }},
        {"smoothing_size", "", -1, 100, "neighbourhood radius in cells (<= 0: no neighbourhood test)",
         [](P& p) -> ParamRef { return &p.smoothing_size; }},
        {"min_n_land_cells", "", 0, 1e6, "more than this many landable cells in the neighbourhood",
         [](P& p) -> ParamRef { return &p.min_n_land_cells; }},
        {"mean_diff_thr", "m", 0, 100, "a neighbour whose mean differs by more is not level", [](P& p) -> ParamRef { return &p.mean_diff_thr; }},
        {"max_n_mean_diff_cells", "", 0, 1e6, "at most this many neighbours that are not level",
         [](P& p) -> ParamRef { return &p.max_n_mean_diff_cells; }},
        {"beta", "", 0, 1, "hysteresis of each cell over the hover's grids", [](P& p) -> ParamRef { return &p.beta; }},
        {"can_land_thr", "", 0, 1, "a cell whose hysteresis exceeds this can be landed on", [](P& p) -> ParamRef { return &p.can_land_thr; }},
        {"smoothing_land_cell", "", 0, 100, "the landing patch: a disk of this radius in cells",
         [](P& p) -> ParamRef { return &p.smoothing_land_cell; }},
        {"hover_grids", "", 1, 10000, "grids of one hover that the hysteresis sees", [](P& p) -> ParamRef { return &p.hover_grids; }},
    });
    return t;
  }();
  return t;
}

void Px4SlpParams::validate() const {
  const std::string who = "Px4SlpParams";
  common.validate(who);
  checkParams(*this, table(), who);
  const double cells = std::ceil(grid_size_m / cell_size_m);
  if (cells > 4000) throw std::invalid_argument(who + ": grid_size_m / cell_size_m = " + std::to_string(cells) + " cells a side (at most 4000)");
}

// ---------------------------------------------------------------- the planner's steps
Px4SlpGrid binPointCloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector2d& centre, double grid_size_m,
                         double cell_size_m) {
  Px4SlpGrid g;
  g.cells = static_cast<int>(std::ceil(grid_size_m / cell_size_m));
  g.cell_m = cell_size_m;
  g.min_W = centre - Eigen::Vector2d::Constant(0.5 * grid_size_m);
  const Eigen::Vector2d max_W = centre + Eigen::Vector2d::Constant(0.5 * grid_size_m);
  g.count = cv::Mat::zeros(g.cells, g.cells, CV_32SC1);
  g.mean = cv::Mat::zeros(g.cells, g.cells, CV_64FC1);
  g.variance = cv::Mat::zeros(g.cells, g.cells, CV_64FC1);
  g.land = cv::Mat::zeros(g.cells, g.cells, CV_8UC1);
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) continue;
    if (!(p.x() > g.min_W.x() && p.x() < max_W.x() && p.y() > g.min_W.y() && p.y() < max_W.y())) continue;
    const int c = std::min(g.cells - 1, static_cast<int>(std::floor((p.x() - g.min_W.x()) / cell_size_m)));
    const int r = std::min(g.cells - 1, static_cast<int>(std::floor((p.y() - g.min_W.y()) / cell_size_m)));
    const int n = ++g.count.at<int>(r, c);
    double& mean = g.mean.at<double>(r, c);
    double& var = g.variance.at<double>(r, c);
    const double old_mean = mean;
    mean = (mean * (n - 1) + p.z()) / n;                                 // running mean
    var = (var * (n - 1) + (p.z() - old_mean) * (p.z() - mean)) / n;     // Welford, population variance
  }
  return g;
}

void combineGrids(Px4SlpGrid& current, const Px4SlpGrid& previous, double alpha) {
  if (previous.cells != current.cells) return;  // a resized grid starts afresh
  current.mean = alpha * previous.mean + (1.0 - alpha) * current.mean;
  current.variance = alpha * previous.variance + (1.0 - alpha) * current.variance;
}

void landableCells(Px4SlpGrid& g, const Px4SlpParams& p) {
  const int n = g.cells;
  cv::Mat own = cv::Mat::zeros(n, n, CV_8UC1);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const bool enough = g.count.at<int>(r, c) >= p.n_points_threshold;
      const bool level = std::sqrt(g.variance.at<double>(r, c)) <= p.std_dev_threshold;
      own.at<unsigned char>(r, c) = enough && level ? 1 : 0;
    }
  }
  if (p.smoothing_size <= 0) {
    g.land = own;
    return;
  }
  // The neighbourhood of (2 s + 1)^2 cells, the cell itself included; beyond the grid's edge it is padded
  // with cells that are not landable and whose mean is 0.
  const int s = p.smoothing_size;
  g.land = cv::Mat::zeros(n, n, CV_8UC1);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double m = g.mean.at<double>(r, c);
      int landable = 0, differing = 0;
      for (int dr = -s; dr <= s; ++dr) {
        for (int dc = -s; dc <= s; ++dc) {
          const int rr = r + dr, cc = c + dc;
          const bool inside = rr >= 0 && cc >= 0 && rr < n && cc < n;
          landable += inside ? own.at<unsigned char>(rr, cc) : 0;
          differing += std::fabs(m - (inside ? g.mean.at<double>(rr, cc) : 0.0)) > p.mean_diff_thr;
        }
      }
      g.land.at<unsigned char>(r, c) = landable > p.min_n_land_cells && differing <= p.max_n_mean_diff_cells ? 1 : 0;
    }
  }
}

namespace {

// The waypoint generator's compass order.
constexpr int kDirections[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

bool patchLandable(const cv::Mat& can, int col, int row, int radius) {
  for (int dr = -radius; dr <= radius; ++dr) {
    for (int dc = -radius; dc <= radius; ++dc) {
      if (!(std::hypot(dr, dc) < radius + 0.5)) continue;
      const int r = row + dr, c = col + dc;
      if (r < 0 || c < 0 || r >= can.rows || c >= can.cols || !can.at<unsigned char>(r, c)) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<cv::Point> landingPatches(const cv::Mat& can, int radius, bool all) {
  std::vector<cv::Point> out;
  const int centre_c = can.cols / 2, centre_r = can.rows / 2;
  if (patchLandable(can, centre_c, centre_r, radius)) {
    out.emplace_back(centre_c, centre_r);
    if (!all) return out;
  }
  const int rings = (1 + (can.rows - (2 * radius + 1))) / 2;  // the generator's n_it, stride 1
  for (int i = 1; i < rings; ++i) {
    for (const auto& d : kDirections) {
      const int c = centre_c + d[0] * i, r = centre_r + d[1] * i;
      if (patchLandable(can, c, r, radius)) {
        out.emplace_back(c, r);
        if (!all) return out;
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------- detector
Px4SlpDetector::Px4SlpDetector(const Px4SlpParams& params) : params_(params) { params_.validate(); }

ParamList Px4SlpDetector::params() const { return listParams(params_, Px4SlpParams::table()); }

DetectorOutput Px4SlpDetector::run(const DetectorFrame& frame) {
  const PinholeCamera& cam = frame.camera;
  checkDepthImage(frame.depth_m, cam, "Px4SlpDetector::process");
  const Px4SlpParams& p = params_;
  const auto t0 = std::chrono::steady_clock::now();
  // The cloud in the world frame (the planner takes the camera's cloud transformed to its local origin).
  std::vector<Eigen::Vector3d> cloud;
  cloud.reserve(static_cast<std::size_t>(cam.width) * cam.height);
  const DepthRange range = p.common.range();
  for (int v = 0; v < cam.height; ++v) {
    const float* d = frame.depth_m.ptr<float>(v);
    for (int u = 0; u < cam.width; ++u) {
      if (isValidDepth(d[u], range)) cloud.push_back(frame.T_W_C * cam.backProject(u, v, d[u]));
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  const Eigen::Vector3d vehicle = frame.T_W_C.translation();
  // One hover over this view: every grid of it bins the same cloud, so the temporal filter (combineGrids)
  // stands at its fixed point, the current grid, and the hysteresis climbs from 0 (its value on entering
  // the loiter) over the hover's grids.
  grid_ = binPointCloud(cloud, vehicle.head<2>(), p.grid_size_m, p.cell_size_m);
  landableCells(grid_, p);
  hysteresis_ = cv::Mat::zeros(grid_.cells, grid_.cells, CV_64FC1);
  cv::Mat land64;
  grid_.land.convertTo(land64, CV_64FC1);
  for (int k = 0; k < p.hover_grids; ++k) hysteresis_ = p.beta * hysteresis_ + (1.0 - p.beta) * land64;
  const cv::Mat can_land = hysteresis_ > p.can_land_thr;
  cv::Mat can01;
  can_land.convertTo(can01, CV_8UC1, 1.0 / 255.0);
  const std::vector<cv::Point> patches = landingPatches(can01, p.smoothing_land_cell, true);
  const auto t2 = std::chrono::steady_clock::now();

  DetectorOutput out;
  const Eigen::Isometry3d T_C_W = frame.T_W_C.inverse();
  const int centre = grid_.cells / 2, radius = p.smoothing_land_cell;
  for (const cv::Point& patch : patches) {
    if (static_cast<int>(out.candidates.size()) >= p.common.max_sites) break;
    // The spot as the generator flies to it: the vehicle's x, y plus the patch's offset in cells; its height
    // is the mean of the patch's observed cells (the planner itself descends until touchdown).
    double z = 0.0, h = 0.0;
    int observed = 0, cells = 0;
    for (int dr = -radius; dr <= radius; ++dr) {
      for (int dc = -radius; dc <= radius; ++dc) {
        if (!(std::hypot(dr, dc) < radius + 0.5)) continue;
        const int r = patch.y + dr, c = patch.x + dc;
        h += hysteresis_.at<double>(r, c);
        ++cells;
        if (grid_.count.at<int>(r, c) > 0) {
          z += grid_.mean.at<double>(r, c);
          ++observed;
        }
      }
    }
    if (observed == 0) continue;
    Candidate cand;
    cand.p_W = Eigen::Vector3d(vehicle.x() + (patch.x - centre) * grid_.cell_m, vehicle.y() + (patch.y - centre) * grid_.cell_m,
                               z / observed);
    cand.score = std::clamp(h / cells, 0.0, 1.0);
    const Eigen::Vector3d p_C = T_C_W * cand.p_W;
    const Eigen::Vector2d px = p_C.z() > 0 ? cam.project(p_C) : Eigen::Vector2d(cam.cx, cam.cy);
    cand.u = std::clamp(static_cast<int>(std::lround(px.x())), 0, cam.width - 1);  // a spot out of view is drawn at the edge
    cand.v = std::clamp(static_cast<int>(std::lround(px.y())), 0, cam.height - 1);
    out.candidates.push_back(cand);
  }
  // The decision map: each valid pixel's cell hysteresis (0 outside the grid).
  map_ = cv::Mat::zeros(frame.depth_m.size(), CV_32FC1);
  cv::Mat valid = cv::Mat::zeros(frame.depth_m.size(), CV_8UC1);
  for (int v = 0; v < cam.height; ++v) {
    const float* d = frame.depth_m.ptr<float>(v);
    for (int u = 0; u < cam.width; ++u) {
      if (!isValidDepth(d[u], range)) continue;
      valid.at<unsigned char>(v, u) = 255;
      const Eigen::Vector3d q = frame.T_W_C * cam.backProject(u, v, d[u]);
      const int c = static_cast<int>(std::floor((q.x() - grid_.min_W.x()) / grid_.cell_m));
      const int r = static_cast<int>(std::floor((q.y() - grid_.min_W.y()) / grid_.cell_m));
      if (r >= 0 && c >= 0 && r < grid_.cells && c < grid_.cells) map_.at<float>(v, u) = static_cast<float>(hysteresis_.at<double>(r, c));
    }
  }
  out.maps = {{"landable", map_}};
  out.decision_map = 0;
  out.valid = valid;
  out.stage_ms = {{"point cloud", std::chrono::duration<double, std::milli>(t1 - t0).count()},
                  {"grid and landing spot", std::chrono::duration<double, std::milli>(t2 - t1).count()}};
  return out;
}

DetectorInfo px4slpDetectorInfo() {
  DetectorInfo i;
  i.name = "px4slp";
  i.description = "PX4-Avoidance's safe landing planner: a 10 m grid under the vehicle, cell statistics, a landable patch";
  i.presets = {"px4-default", "px4-sim"};
  i.tuning_grid = {{"n_points_threshold", {1, 10, 100}}, {"std_dev_threshold", {0.1, 0.2}}};
  i.colour_rgb = {255, 0, 255};
  i.colour_hex = "#b0279e";
  i.params = paramDocs(Px4SlpParams(), Px4SlpParams::table());
  i.factory = [](const DetectorConfig& c) -> std::unique_ptr<Detector> {
    return std::make_unique<Px4SlpDetector>(paramsFromConfig(c, "px4slp", Px4SlpParams::preset(c.preset)));
  };
  return i;
}

}  // namespace autoland::baselines
