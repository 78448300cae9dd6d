#include <autoland/core/terrain_sites.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace autoland {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

int stateRank(SiteState s) { return s == SiteState::kResolvedSafe ? 0 : s == SiteState::kUnresolved ? 1 : 2; }

}  // namespace

const char* siteStateName(SiteState state) {
  switch (state) {
    case SiteState::kFrame: return "frame";
    case SiteState::kResolvedSafe: return "resolved-safe";
    case SiteState::kUnresolved: return "unresolved";
    case SiteState::kResolvedUnsafe: return "resolved-unsafe";
  }
  return "frame";
}

SiteState siteStateFromName(const std::string& name) {
  for (SiteState s : {SiteState::kFrame, SiteState::kResolvedSafe, SiteState::kUnresolved, SiteState::kResolvedUnsafe}) {
    if (name == siteStateName(s)) return s;
  }
  throw std::invalid_argument("unknown site state '" + name + "' (expected frame, resolved-safe, unresolved or resolved-unsafe)");
}

const ParamTable<TerrainSiteParams>& TerrainSiteParams::table() {
  using P = TerrainSiteParams;
  static const ParamTable<P> t = {
      {"site_radius_m", "m", 0.05, 10, "the footprint judged on the map (eval's: UAV radius and margin)",
       [](P& p) -> ParamRef { return &p.radius_m; }},
      {"site_ring_m", "m", 0, 10, "the ring around the footprint checked for obstacles", [](P& p) -> ParamRef { return &p.ring_m; }},
      {"site_max_slope_deg", "deg", 0, 90, "the steepest plane to land on", [](P& p) -> ParamRef { return &p.max_slope_deg; }},
      {"site_roughness_m", "m", 1e-4, 10, "the largest distance of a cell from the plane", [](P& p) -> ParamRef { return &p.roughness_m; }},
      {"site_clearance_m", "m", 1e-3, 100, "an obstacle rises more than this above the plane", [](P& p) -> ParamRef { return &p.clearance_m; }},
      {"site_sigmas", "", 0, 20, "upper confidence bounds: estimate + sigmas sigma", [](P& p) -> ParamRef { return &p.sigmas; }},
      {"site_unsafe_sigmas", "", 0, 20, "lower confidence bounds: estimate - this many sigma",
       [](P& p) -> ParamRef { return &p.unsafe_sigmas; }},
      {"site_min_coverage", "", 0, 1, "share of the footprint known to resolve a site safe", [](P& p) -> ParamRef { return &p.min_coverage; }},
      {"site_min_ring_coverage", "", 0, 1, "share of the ring known to resolve a site safe",
       [](P& p) -> ParamRef { return &p.min_ring_coverage; }},
      {"site_min_listed_coverage", "", 0, 1, "a footprint less known than this is no site",
       [](P& p) -> ParamRef { return &p.min_listed_coverage; }},
      {"site_stride_cells", "", 1, 1000, "candidate centres every this many cells", [](P& p) -> ParamRef { return &p.stride_cells; }},
      {"site_min_separation_m", "m", 0, 100, "no site within this of a better one", [](P& p) -> ParamRef { return &p.min_separation_m; }},
      {"site_max_sites", "", 1, 1e6, "at most this many sites", [](P& p) -> ParamRef { return &p.max_sites; }},
      {"c1", "", 0, 1, "weight of depth accuracy (the cells' sigma)", [](P& p) -> ParamRef { return &p.c1; }},
      {"c2", "", 0, 1, "weight of flatness (the expected roughness, the rise)", [](P& p) -> ParamRef { return &p.c2; }},
      {"c3", "", 0, 1, "weight of steepness (the plane's slope)", [](P& p) -> ParamRef { return &p.c3; }},
      {"c4", "", 0, 1, "weight of energy (the distance from the UAV)", [](P& p) -> ParamRef { return &p.c4; }},
      {"energy_range_m", "m", 0.1, 1e4, "the distance at which the energy score reaches 0",
       [](P& p) -> ParamRef { return &p.energy_range_m; }},
  };
  return t;
}

void TerrainSiteParams::validate() const {
  checkParams(*this, table(), "terrain sites");
  const double sum = c1 + c2 + c3 + c4;
  if (std::fabs(sum - 1.0) > 1e-6) {
    throw std::invalid_argument("terrain sites: c1 + c2 + c3 + c4 = " + std::to_string(sum) + " (the weights must sum to 1)");
  }
}

TerrainSiteFinder::TerrainSiteFinder(const TerrainSiteParams& params, double cell_m) : params_(params), cell_m_(cell_m) {
  params_.validate();
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) throw std::invalid_argument("terrain sites: the map's cell must be positive");
  const double r = params_.radius_m / cell_m, R = (params_.radius_m + params_.ring_m) / cell_m;
  const int n = static_cast<int>(std::ceil(R));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const double d = std::hypot(dx, dy);
      if (d <= r) foot_.emplace_back(dx, dy);
      else if (d <= R) ring_.emplace_back(dx, dy);
    }
  }
}

void TerrainSiteFinder::envelope(const TerrainMap& map, long ix, long iy, const TerrainCell& c, double* lo, double* hi) const {
  if (env_n_ > 0) {
    const long i = (iy - env_y0_) * env_n_ + (ix - env_x0_);
    *lo = env_lo_[static_cast<std::size_t>(i)];
    *hi = env_hi_[static_cast<std::size_t>(i)];
    return;
  }
  const double z = params_.sigmas;
  double l = c.height_m - z * std::sqrt(c.variance_m2), h = c.height_m + z * std::sqrt(c.variance_m2);
  for (long dy = -1; dy <= 1; ++dy) {
    for (long dx = -1; dx <= 1; ++dx) {
      const TerrainCell* n = map.cellAt(ix + dx, iy + dy);
      if (!n || !n->known() || (dx == 0 && dy == 0)) continue;
      const double s = z * std::sqrt(n->variance_m2);
      h = std::max(h, n->height_m - s);
      l = std::min(l, n->height_m + s);
    }
  }
  *lo = l;
  *hi = h;
}

void TerrainSiteFinder::buildEnvelope(const TerrainMap& map) {
  const long n = map.params().cells;
  env_n_ = 0;  // computed from the cells while it is being built
  env_lo_.resize(static_cast<std::size_t>(n * n));
  env_hi_.resize(static_cast<std::size_t>(n * n));
  for (long r = 0; r < n; ++r) {
    for (long q = 0; q < n; ++q) {
      const long ix = map.firstColumn() + q, iy = map.firstRow() + r;
      const TerrainCell* c = map.cellAt(ix, iy);
      double lo = 0.0, hi = 0.0;
      if (c && c->known()) envelope(map, ix, iy, *c, &lo, &hi);
      env_lo_[static_cast<std::size_t>(r * n + q)] = static_cast<float>(lo);
      env_hi_[static_cast<std::size_t>(r * n + q)] = static_cast<float>(hi);
    }
  }
  env_x0_ = map.firstColumn();
  env_y0_ = map.firstRow();
  env_n_ = n;
}

bool TerrainSiteFinder::judgeAt(const TerrainMap& map, long ix, long iy, const Eigen::Vector3d& uav_W, TerrainSite& site) const {
  const TerrainSiteParams& p = params_;
  const double cell = cell_m_;
  // The plane z = a x + b y + c through the known cells, weighted by their inverse variance (x, y from the centre).
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int known = 0;
  double sum_var = 0.0;
  for (const Eigen::Vector2i& o : foot_) {
    const TerrainCell* c = map.cellAt(ix + o.x(), iy + o.y());
    if (!c || !c->known()) continue;
    const double var = std::max(1e-12, static_cast<double>(c->variance_m2)), w = 1.0 / var;
    const Eigen::Vector3d q(o.x() * cell, o.y() * cell, 1.0);
    N.noalias() += w * q * q.transpose();
    rhs += w * c->height_m * q;
    sum_var += var;
    ++known;
  }
  site.coverage = static_cast<double>(known) / static_cast<double>(foot_.size());
  if (known < 3 || site.coverage < p.min_listed_coverage) return false;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(N);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) return false;
  const Eigen::Vector3d plane = ldlt.solve(rhs);
  const Eigen::Matrix3d cov = ldlt.solve(Eigen::Matrix3d::Identity());
  if (!plane.allFinite() || !cov.allFinite()) return false;
  const double x0 = (ix + 0.5) * cell, y0 = (iy + 0.5) * cell;
  site.p_W = Eigen::Vector3d(x0, y0, plane.z());
  site.sigma_height_m = std::sqrt(std::max(0.0, cov(2, 2)));
  site.cell_sigma_m = std::sqrt(sum_var / known);

  // Slope and its bounds: the gradient's norm with its sigma along the gradient.
  const Eigen::Vector2d g = plane.head<2>();
  const double gn = g.norm();
  const Eigen::Matrix2d cg = cov.topLeftCorner<2, 2>();
  const double sg = gn > 1e-9 ? std::sqrt(std::max(0.0, g.dot(cg * g)) ) / gn : std::sqrt(std::max(0.0, 0.5 * cg.trace()));
  site.slope_deg = {std::atan(gn) * kDegPerRad, std::atan(std::max(0.0, gn - p.unsafe_sigmas * sg)) * kDegPerRad,
                    std::atan(gn + p.sigmas * sg) * kDegPerRad};

  // Roughness: each cell's distance from the plane, bounded by its own sigma and the plane's there.
  HazardBound rough{0.0, 0.0, 0.0};
  double excess = 0.0;
  for (const Eigen::Vector2i& o : foot_) {
    const TerrainCell* c = map.cellAt(ix + o.x(), iy + o.y());
    if (!c || !c->known()) continue;
    const Eigen::Vector3d q(o.x() * cell, o.y() * cell, 1.0);
    const double at = q.dot(plane), r = std::fabs(c->height_m - at);
    const double plane_var = q.dot(cov * q), var = static_cast<double>(c->variance_m2) + plane_var;
    const double s = std::sqrt(std::max(0.0, var)), sp = p.sigmas * std::sqrt(std::max(0.0, plane_var));
    double env_lo = 0.0, env_hi = 0.0;
    envelope(map, ix + o.x(), iy + o.y(), *c, &env_lo, &env_hi);
    rough.value = std::max(rough.value, r);
    rough.hi = std::max({rough.hi, r + p.sigmas * s, env_hi - at + sp, at - env_lo + sp});
    rough.lo = std::max(rough.lo, r - p.unsafe_sigmas * s);
    excess += r * r - var;
  }
  site.roughness_m = rough;

  // Rise of the ring above the plane.
  HazardBound rise{0.0, 0.0, 0.0};
  int ring_known = 0;
  for (const Eigen::Vector2i& o : ring_) {
    const TerrainCell* c = map.cellAt(ix + o.x(), iy + o.y());
    if (!c || !c->known()) continue;
    const Eigen::Vector3d q(o.x() * cell, o.y() * cell, 1.0);
    const double at = q.dot(plane), up = c->height_m - at, plane_var = q.dot(cov * q);
    const double s = std::sqrt(std::max(0.0, static_cast<double>(c->variance_m2) + plane_var));
    double env_lo = 0.0, env_hi = 0.0;
    envelope(map, ix + o.x(), iy + o.y(), *c, &env_lo, &env_hi);
    rise.value = std::max(rise.value, up);
    rise.hi = std::max({rise.hi, up + p.sigmas * s, env_hi - at + p.sigmas * std::sqrt(std::max(0.0, plane_var))});
    rise.lo = std::max(rise.lo, up - p.unsafe_sigmas * s);
    ++ring_known;
  }
  site.rise_m = rise;
  site.ring_coverage = ring_.empty() ? 1.0 : static_cast<double>(ring_known) / static_cast<double>(ring_.size());

  if (site.slope_deg.lo > p.max_slope_deg || rough.lo > p.roughness_m || rise.lo > p.clearance_m) {
    site.state = SiteState::kResolvedUnsafe;
  } else if (site.coverage >= p.min_coverage && site.ring_coverage >= p.min_ring_coverage &&
             site.slope_deg.hi <= p.max_slope_deg && rough.hi <= p.roughness_m && rise.hi <= p.clearance_m) {
    site.state = SiteState::kResolvedSafe;
  } else {
    site.state = SiteState::kUnresolved;
  }

  // The paper's four costs on the map, each in [0, 1] with 1 best.
  const double expected_rough = 2.0 * std::sqrt(std::max(0.0, excess / known));
  const double j_de = 1.0 - std::min(1.0, site.cell_sigma_m / p.roughness_m);
  const double j_fl = rise.value > p.clearance_m ? 0.0 : 1.0 - std::min(1.0, expected_rough / p.roughness_m);
  const double j_n = p.max_slope_deg > 0.0 ? 1.0 - std::min(1.0, site.slope_deg.value / p.max_slope_deg) : 0.0;
  const double j_ec = 1.0 - std::min(1.0, std::hypot(x0 - uav_W.x(), y0 - uav_W.y()) / p.energy_range_m);
  site.score = std::clamp(p.c1 * j_de + p.c2 * j_fl + p.c3 * j_n + p.c4 * j_ec, 0.0, 1.0);
  return true;
}

void TerrainSiteFinder::find(const TerrainMap& map, const Eigen::Vector3d& uav_W, std::vector<TerrainSite>& out,
                             TerrainSiteCounts* counts, std::vector<TerrainSite>* unsafe) {
  if (std::fabs(map.params().cell_m - cell_m_) > 1e-12) throw std::invalid_argument("terrain sites: the map's cell is not the finder's");
  if (!uav_W.allFinite()) throw std::invalid_argument("terrain sites: the UAV's position must be finite");
  out.clear();
  if (unsafe) unsafe->clear();
  judged_.clear();
  TerrainSiteCounts n;
  buildEnvelope(map);
  const long stride = params_.stride_cells, cells = map.params().cells;
  // Centres on a world-fixed lattice, so that a site keeps its place as the window moves.
  const auto first = [stride](long i0) { return i0 + ((stride - i0 % stride) % stride); };
  for (long iy = first(map.firstRow()); iy < map.firstRow() + cells; iy += stride) {
    for (long ix = first(map.firstColumn()); ix < map.firstColumn() + cells; ix += stride) {
      const TerrainCell* c = map.cellAt(ix, iy);
      if (!c || !c->known()) continue;
      TerrainSite site;
      if (!judgeAt(map, ix, iy, uav_W, site)) continue;
      ++n.footprints;
      if (site.state == SiteState::kResolvedSafe) ++n.resolved_safe;
      else if (site.state == SiteState::kUnresolved) ++n.unresolved;
      else ++n.resolved_unsafe;
      if (site.state != SiteState::kResolvedUnsafe || unsafe) judged_.push_back(site);
    }
  }
  std::sort(judged_.begin(), judged_.end(), [](const TerrainSite& a, const TerrainSite& b) {
    const int ra = stateRank(a.state), rb = stateRank(b.state);
    if (ra != rb) return ra < rb;
    if (a.score != b.score) return a.score > b.score;
    if (a.p_W.y() != b.p_W.y()) return a.p_W.y() < b.p_W.y();
    return a.p_W.x() < b.p_W.x();
  });
  const double sep2 = params_.min_separation_m * params_.min_separation_m;
  for (const TerrainSite& s : judged_) {
    std::vector<TerrainSite>& to = s.state == SiteState::kResolvedUnsafe ? *unsafe : out;
    if (static_cast<int>(to.size()) >= params_.max_sites) continue;
    bool near = false;
    for (const TerrainSite& k : to) {
      const double dx = s.p_W.x() - k.p_W.x(), dy = s.p_W.y() - k.p_W.y();
      if (dx * dx + dy * dy < sep2) {
        near = true;
        break;
      }
    }
    if (!near) to.push_back(s);
  }
  if (counts) *counts = n;
  env_n_ = 0;
}

TerrainSite TerrainSiteFinder::judge(const TerrainMap& map, double x_W, double y_W, const Eigen::Vector3d& uav_W) const {
  TerrainSite site;
  site.p_W = Eigen::Vector3d(x_W, y_W, 0.0);
  if (!std::isfinite(x_W) || !std::isfinite(y_W) || std::fabs(map.params().cell_m - cell_m_) > 1e-12) return site;
  TerrainSite judged;
  if (!judgeAt(map, map.indexOf(x_W), map.indexOf(y_W), uav_W, judged)) {
    site.coverage = judged.coverage;
    return site;
  }
  return judged;
}

}  // namespace autoland
