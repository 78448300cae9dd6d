// Forster et al. 2015: a robot-centred 2.5D elevation map with recursive Bayesian height fusion
// (docs/baselines.md, section 3).
#include <autoland/base/check.hpp>
#include <autoland/core/nms.hpp>

#include "factory.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::baselines {

const ParamTable<ForsterParams>& ForsterParams::table() {
  using P = ForsterParams;
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const ParamTable<P> t = [] {
    ParamTable<P> t;
    appendParams<P, CommonParams>(t, CommonParams::table(), [](P& p) -> CommonParams& { return p.common; });
    t.insert(t.end(), {
        {"grid_cells", "", 8, 4096, "the map is N x N cells, centred on the UAV", [](P& p) -> ParamRef { return &p.grid_cells; }},
        {"cell_m", "m", 1e-6, 10, "cell size rho", [](P& p) -> ParamRef { return &p.cell_m; }},
        {"k_z", "1/m", 0, inf, "depth noise sigma_z = k_z z^2", [](P& p) -> ParamRef { return &p.k_z; }},
        {"sigma0_m", "m", 1e-9, inf, "floor of a measurement's height sigma", [](P& p) -> ParamRef { return &p.sigma0_m; }},
        {"q_m2", "m^2", 0, inf, "process noise added to observed cells each frame", [](P& p) -> ParamRef { return &p.q_m2; }},
        {"gate", "", 0, 1, "outlier gate at 3 sigma", [](P& p) -> ParamRef { return &p.gate; }},
        {"min_observed", "", 0, 1, "share of the footprint's cells that must be observed",
         [](P& p) -> ParamRef { return &p.min_observed; }},
        {"tau_h_m", "m", 1e-9, inf, "largest height spread in the footprint", [](P& p) -> ParamRef { return &p.tau_h_m; }},
        {"tau_sigma_m", "m", 1e-9, inf, "largest height sigma in the footprint", [](P& p) -> ParamRef { return &p.tau_sigma_m; }},
    });
    return t;
  }();
  return t;
}

void ForsterParams::validate() const {
  const std::string who = "ForsterParams";
  common.validate(who);
  checkParams(*this, table(), who);
}

struct ForsterDetector::Grid {
  int n = 0;
  double cell = 0.1;
  long x0 = 0, y0 = 0;  // world cell index of the map's first column and row
  bool placed = false;
  cv::Mat mean, var;    // CV_32FC1, var 0 = never observed; storage index = world index mod n

  int slot(long i) const { return static_cast<int>(((i % n) + n) % n); }
  bool inside(long ix, long iy) const { return ix >= x0 && ix < x0 + n && iy >= y0 && iy < y0 + n; }
  void clearColumn(long ix) {
    const int c = slot(ix);
    for (int r = 0; r < n; ++r) {
      mean.at<float>(r, c) = 0;
      var.at<float>(r, c) = 0;
    }
  }
  void clearRow(long iy) {
    const int r = slot(iy);
    mean.row(r).setTo(0);
    var.row(r).setTo(0);
  }
  // Centre the window on the UAV's cell; cells that scroll out are cleared.
  void scrollTo(double x, double y) {
    const long nx0 = static_cast<long>(std::floor(x / cell)) - n / 2;
    const long ny0 = static_cast<long>(std::floor(y / cell)) - n / 2;
    if (!placed || std::labs(nx0 - x0) >= n || std::labs(ny0 - y0) >= n) {
      mean.setTo(0);
      var.setTo(0);
    } else {
      for (long ix = x0; ix < x0 + n; ++ix) {
        if (ix < nx0 || ix >= nx0 + n) clearColumn(ix);
      }
      for (long iy = y0; iy < y0 + n; ++iy) {
        if (iy < ny0 || iy >= ny0 + n) clearRow(iy);
      }
    }
    x0 = nx0;
    y0 = ny0;
    placed = true;
  }
};

ForsterDetector::ForsterDetector(const ForsterParams& params) : params_(params) {
  params_.validate();
  reset();
}

ParamList ForsterDetector::params() const { return listParams(params_, ForsterParams::table()); }

void ForsterDetector::reset() {
  grid_ = std::make_shared<Grid>();
  grid_->n = params_.grid_cells;
  grid_->cell = params_.cell_m;
  grid_->mean = cv::Mat::zeros(grid_->n, grid_->n, CV_32FC1);
  grid_->var = cv::Mat::zeros(grid_->n, grid_->n, CV_32FC1);
}

void ForsterDetector::update(const DetectorFrame& frame) {
  const PinholeCamera& cam = frame.camera;
  checkDepthImage(frame.depth_m, cam, "ForsterDetector::update");
  Grid& g = *grid_;
  const Eigen::Matrix3d R = frame.T_W_C.linear();
  const Eigen::Vector3d t = frame.T_W_C.translation();
  g.scrollTo(t.x(), t.y());
  if (params_.q_m2 > 0) {
    for (int r = 0; r < g.n; ++r) {
      float* var = g.var.ptr<float>(r);
      for (int c = 0; c < g.n; ++c) {
        if (var[c] > 0) var[c] += static_cast<float>(params_.q_m2);
      }
    }
  }
  const DepthRange range = params_.common.range();
  for (int v = 0; v < cam.height; ++v) {
    const float* d = frame.depth_m.ptr<float>(v);
    for (int u = 0; u < cam.width; ++u) {
      if (!isValidDepth(d[u], range)) continue;
      const double z = d[u];
      const Eigen::Vector3d ray((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      const Eigen::Vector3d p = R * (z * ray) + t;
      const long ix = static_cast<long>(std::floor(p.x() / g.cell)), iy = static_cast<long>(std::floor(p.y() / g.cell));
      if (!g.inside(ix, iy)) continue;
      const double sigma_z = params_.k_z * z * z;
      const double sigma_h = std::max(params_.sigma0_m, std::fabs(R.row(2).dot(ray)) * sigma_z);
      const double mh = sigma_h * sigma_h;
      float& mu = g.mean.at<float>(g.slot(iy), g.slot(ix));
      float& var = g.var.at<float>(g.slot(iy), g.slot(ix));
      if (var <= 0) {
        mu = static_cast<float>(p.z());
        var = static_cast<float>(mh);
        continue;
      }
      if (params_.gate && std::fabs(p.z() - mu) > 3.0 * std::sqrt(var + mh)) {
        if (p.z() > mu) {
          mu = static_cast<float>(p.z());
          var = static_cast<float>(mh);
        }
        continue;
      }
      const double s2 = var;
      mu = static_cast<float>((mh * mu + s2 * p.z()) / (s2 + mh));
      var = static_cast<float>(s2 * mh / (s2 + mh));
    }
  }
}

bool ForsterDetector::cell(double x, double y, double* mean_m, double* variance_m2) const {
  const Grid& g = *grid_;
  const long ix = static_cast<long>(std::floor(x / g.cell)), iy = static_cast<long>(std::floor(y / g.cell));
  if (!g.placed || !g.inside(ix, iy)) return false;
  const float var = g.var.at<float>(g.slot(iy), g.slot(ix));
  if (var <= 0) return false;
  if (mean_m) *mean_m = g.mean.at<float>(g.slot(iy), g.slot(ix));
  if (variance_m2) *variance_m2 = var;
  return true;
}

std::vector<Candidate> ForsterDetector::query(const DetectorFrame& frame) {
  const Grid& g = *grid_;
  const int n = g.n;
  const double reff = params_.common.reff();
  const int rc = static_cast<int>(std::ceil(reff / g.cell));
  // Window-ordered copies: row r is world row y0 + r.
  cv::Mat mean(n, n, CV_32FC1), var(n, n, CV_32FC1);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      mean.at<float>(r, c) = g.mean.at<float>(g.slot(g.y0 + r), g.slot(g.x0 + c));
      var.at<float>(r, c) = g.var.at<float>(g.slot(g.y0 + r), g.slot(g.x0 + c));
    }
  }
  landable_ = cv::Mat::zeros(n, n, CV_8UC1);
  cv::Mat sigma_max = cv::Mat::zeros(n, n, CV_32FC1);
  std::vector<std::pair<int, int>> disk;
  for (int dy = -rc; dy <= rc; ++dy) {
    for (int dx = -rc; dx <= rc; ++dx) {
      if ((dx * g.cell) * (dx * g.cell) + (dy * g.cell) * (dy * g.cell) <= reff * reff) disk.emplace_back(dx, dy);
    }
  }
  for (int r = rc; r < n - rc; ++r) {
    for (int c = rc; c < n - rc; ++c) {
      if (var.at<float>(r, c) <= 0) continue;
      int observed = 0;
      float lo = 1e30f, hi = -1e30f, smax = 0;
      for (const auto& [dx, dy] : disk) {
        const float vv = var.at<float>(r + dy, c + dx);
        if (vv <= 0) continue;
        ++observed;
        const float m = mean.at<float>(r + dy, c + dx);
        lo = std::min(lo, m);
        hi = std::max(hi, m);
        smax = std::max(smax, std::sqrt(vv));
      }
      if (observed < params_.min_observed * disk.size()) continue;
      if (hi - lo > params_.tau_h_m || smax > params_.tau_sigma_m) continue;
      landable_.at<unsigned char>(r, c) = 255;
      sigma_max.at<float>(r, c) = smax;
    }
  }
  cv::Mat dist;
  cv::distanceTransform(landable_, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  score_ = cv::Mat::zeros(n, n, CV_32FC1);
  const Eigen::Vector3d t = frame.T_W_C.translation();
  const Eigen::Isometry3d T_C_W = frame.T_W_C.inverse();
  struct Cell {
    double score, dist2;
    Candidate c;
  };
  std::vector<Cell> cells;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      if (!landable_.at<unsigned char>(r, c)) continue;
      const double D = dist.at<float>(r, c) * g.cell;
      const double s = std::min(1.0, D / (2.0 * reff)) * (1.0 - sigma_max.at<float>(r, c) / params_.tau_sigma_m);
      score_.at<float>(r, c) = static_cast<float>(std::max(0.0, s));
      if (s <= 0) continue;
      Candidate cand;
      cand.p_W = Eigen::Vector3d((g.x0 + c + 0.5) * g.cell, (g.y0 + r + 0.5) * g.cell, mean.at<float>(r, c));
      const Eigen::Vector3d p_C = T_C_W * cand.p_W;
      if (p_C.z() <= 0) continue;
      const Eigen::Vector2d px = frame.camera.project(p_C);
      cand.u = static_cast<int>(std::lround(px.x()));
      cand.v = static_cast<int>(std::lround(px.y()));
      if (cand.u < 0 || cand.v < 0 || cand.u >= frame.camera.width || cand.v >= frame.camera.height) continue;
      cand.score = std::min(1.0, s);
      cells.push_back({cand.score, (cand.p_W.head<2>() - t.head<2>()).squaredNorm(), cand});
    }
  }
  // Highest score first; within 1e-3 of each other, the cell closest to the UAV first.
  std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    const long qa = std::lround(a.score / 1e-3), qb = std::lround(b.score / 1e-3);
    if (qa != qb) return qa > qb;
    return a.dist2 < b.dist2;
  });
  std::vector<Candidate> ordered;
  ordered.reserve(cells.size());
  for (const Cell& c : cells) ordered.push_back(c.c);
  return suppressNearby(ordered, 2.0 * reff, static_cast<std::size_t>(params_.common.max_sites));
}

DetectorOutput ForsterDetector::run(const DetectorFrame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  update(frame);
  const auto t1 = std::chrono::steady_clock::now();
  DetectorOutput out;
  out.candidates = query(frame);
  const auto t2 = std::chrono::steady_clock::now();
  out.stage_ms = {{"map update", std::chrono::duration<double, std::milli>(t1 - t0).count()},
                  {"query", std::chrono::duration<double, std::milli>(t2 - t1).count()}};
  return out;
}

DetectorInfo forsterDetectorInfo() {
  DetectorInfo i;
  i.name = "forster";
  i.description = "Forster et al. 2015: probabilistic 2.5D elevation map over the sequence";
  i.presets = defaultPresetOnly();
  i.tuning_grid = {{"tau_h_m", {0.03, 0.05, 0.08}}, {"cell_m", {0.1, 0.2}}};
  i.colour_rgb = {40, 220, 40};
  i.colour_hex = "#2e9e44";
  i.params = paramDocs(ForsterParams(), ForsterParams::table());
  i.factory = [](const DetectorConfig& c) -> std::unique_ptr<Detector> {
    return std::make_unique<ForsterDetector>(paramsFromConfig<ForsterParams>(c, "forster"));
  };
  return i;
}

}  // namespace autoland::baselines
