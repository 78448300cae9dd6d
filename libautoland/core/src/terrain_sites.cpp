#include <autoland/core/terrain_sites.hpp>

#include "terrain_sites_kernels.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace autoland {

namespace {

constexpr double kDegPerRad = 57.29577951308232;
// The envelope of an unknown cell: below and above anything (the kernels' max reductions ignore it).
constexpr float kUnknownLo = 1e30f, kUnknownHi = -1e30f;

// P(x <= tolerance) for a Gaussian of mean `value` whose upper bound `hi` lies `sigmas` sigma above it.
double probabilityWithin(double value, double hi, double sigmas, double tolerance) {
  const double sigma = sigmas > 0.0 ? (hi - value) / sigmas : 0.0;
  if (!(sigma > 1e-12)) return value <= tolerance ? 1.0 : 0.0;
  return 0.5 * std::erfc((value - tolerance) / (sigma * 1.4142135623730951));
}

// What a site is expected to score: its score where it is safe, 0 where it is not.
double expectedScore(const TerrainSite& s) { return s.score * s.p_safe; }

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

Candidate terrainSiteCandidate(const TerrainSite& s, const PinholeCamera& camera, const Eigen::Isometry3d& T_C_W) {
  Candidate c;
  c.p_W = s.p_W;
  c.state = s.state;
  c.score = s.state == SiteState::kResolvedSafe ? kTerrainSafeScore + (1.0 - kTerrainSafeScore) * s.score
            : s.state == SiteState::kUnresolved ? kTerrainSafeScore * expectedScore(s)
                                                : 0.0;
  c.sigma_height_m = std::max(1e-6, s.sigma_height_m);
  c.sigma_flatness_m = 1.4142135623730951 * s.cell_sigma_m;
  c.resolved = s.state != SiteState::kUnresolved;
  const Eigen::Vector3d p_C = T_C_W * s.p_W;
  const Eigen::Vector2d uv = p_C.z() > 0.0 ? camera.project(p_C) : Eigen::Vector2d(-1.0, -1.0);
  c.u = std::clamp(static_cast<int>(std::lround(uv.x())), 0, std::max(0, camera.width - 1));
  c.v = std::clamp(static_cast<int>(std::lround(uv.y())), 0, std::max(0, camera.height - 1));
  return c;
}

void terrainSiteCandidates(const std::vector<TerrainSite>& sites, const PinholeCamera& camera, const Eigen::Isometry3d& T_C_W,
                           std::vector<Candidate>& out) {
  out.clear();
  out.reserve(sites.size());
  for (const TerrainSite& s : sites) out.push_back(terrainSiteCandidate(s, camera, T_C_W));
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
      {"site_confirm_looks", "", 1, 1000, "looks a cell needs to show a hazard when the depth may hold gross errors",
       [](P& p) -> ParamRef { return &p.confirm_looks; }},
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
  if (R > 1000.0) throw std::invalid_argument("terrain sites: the footprint and its ring span more than 1000 cells");
  const int n = static_cast<int>(std::ceil(R));
  margin_ = n + 1;
  const double Rm = params_.radius_m + params_.ring_m;
  for (int k = 0; k < 16; ++k) circle_.emplace_back(Rm * std::cos(k * 3.141592653589793 / 8.0), Rm * std::sin(k * 3.141592653589793 / 8.0));
  const auto add = [](std::vector<TerrainRun>& spans, int dx, int dy) {
    if (!spans.empty() && spans.back().dy == dy && spans.back().dx + spans.back().len == dx) {
      ++spans.back().len;
    } else {
      TerrainRun s;
      s.dx = dx;
      s.dy = dy;
      s.len = 1;
      spans.push_back(s);
    }
  };
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const double d = std::hypot(dx, dy);
      if (d <= r) {
        add(foot_, dx, dy);
        ++foot_cells_;
      } else if (d <= R) {
        add(ring_, dx, dy);
        ++ring_cells_;
      }
    }
  }
}

void TerrainSiteFinder::copyWindow(const TerrainMap& map) {
  const long n = map.params().cells, side = n + 2 * margin_;
  stride_ = side;
  x0_ = map.firstColumn() - margin_;
  y0_ = map.firstRow() - margin_;
  const std::size_t size = static_cast<std::size_t>(side * side);
  h_.assign(size, 0.0f);
  sd_.assign(size, 0.0f);
  known_.assign(size, 0.0f);
  shared_.assign(size, 0.0f);
  if (outliers_) confirmed_.assign(size, 0.0f);  // read only with outliers
  env_lo_.assign(size, kUnknownLo);
  env_hi_.assign(size, kUnknownHi);
  for (long r = 0; r < n; ++r) {
    for (long q = 0; q < n; ++q) {
      const TerrainCell* c = map.cellAt(map.firstColumn() + q, map.firstRow() + r);
      if (!c || !c->known()) continue;
      const std::size_t i = static_cast<std::size_t>((r + margin_) * side + q + margin_);
      h_[i] = c->height_m;
      sd_[i] = std::sqrt(std::max(0.0f, c->variance_m2));
      known_[i] = 1.0f;
      shared_[i] = c->shared;
      if (outliers_) confirmed_[i] = c->hits >= static_cast<std::uint32_t>(params_.confirm_looks) ? 1.0f : 0.0f;
    }
  }
  // The envelope: a cell's top surface may reach what a neighbour is known to reach (its height less sigmas sigma)
  // and fall to what a neighbour is known to stay under.
  const float z = static_cast<float>(params_.sigmas);
  for (long r = 1; r + 1 < side; ++r) {
    for (long q = 1; q + 1 < side; ++q) {
      const std::size_t i = static_cast<std::size_t>(r * side + q);
      if (known_[i] == 0.0f) continue;
      float lo = h_[i] - z * sd_[i], hi = h_[i] + z * sd_[i];
      for (const long o : {-side - 1, -side, -side + 1, -1L, 1L, side - 1, side, side + 1}) {
        const std::size_t j = static_cast<std::size_t>(static_cast<long>(i) + o);
        if (known_[j] == 0.0f) continue;
        hi = std::max(hi, h_[j] - z * sd_[j]);
        lo = std::min(lo, h_[j] + z * sd_[j]);
      }
      env_lo_[i] = lo;
      env_hi_[i] = hi;
    }
  }
  for (TerrainRun& run : foot_) run.at = static_cast<long>(run.dy) * side + run.dx;
  for (TerrainRun& run : ring_) run.at = static_cast<long>(run.dy) * side + run.dx;
}

terrain_kernels::Window TerrainSiteFinder::window() const {
  return {h_.data(), sd_.data(), known_.data(), env_lo_.data(), env_hi_.data(), shared_.data()};
}

bool TerrainSiteFinder::fitPlane(const terrain_kernels::Window& w, long centre, Eigen::Vector3d& plane, Eigen::Matrix3d& cov, int& known,
                                 double& sum_var) const {
  // The plane z = a x + b y + c through the known cells, weighted by their inverse variance (x, y from the centre, in
  // cells in the sums and scaled to metres after).
  terrain_kernels::PlaneSums ps;
  terrain_kernels::planeSums(w, centre, foot_.data(), foot_.size(), ps);
  known = ps.known;
  sum_var = ps.sum_var;
  const double cell = cell_m_;
  if (known < 3) return false;
  Eigen::Matrix3d N;
  N << ps.n00 * cell * cell, ps.n01 * cell * cell, ps.n02 * cell, ps.n01 * cell * cell, ps.n11 * cell * cell, ps.n12 * cell,
      ps.n02 * cell, ps.n12 * cell, ps.n22;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(N);
  // Degenerate (cells on a line): the smallest pivot against the largest, cheaper than rcond's estimate.
  const Eigen::Vector3d piv = ldlt.vectorD().cwiseAbs();
  if (ldlt.info() != Eigen::Success || !(piv.minCoeff() > 1e-12 * piv.maxCoeff())) return false;
  plane = ldlt.solve(Eigen::Vector3d(ps.b0 * cell, ps.b1 * cell, ps.b2));
  cov = ldlt.solve(Eigen::Matrix3d::Identity());
  // Cells that share their errors are fewer independent ones: the plane's covariance grows by their mean count, up to
  // what three independent cells would give.
  cov *= std::clamp(ps.sum_shared / known, 1.0, std::max(1.0, known / 3.0));
  return plane.allFinite() && cov.allFinite();
}

namespace {

// The plane's sigma at a cell is at most its largest over the disk of the ring's radius (q' cov q, q = (x, y, 1), is
// convex in x, y: largest on the circle); a cell's sigma and the plane's add to at most their sum. Both bounds widen
// the confidence interval, never narrow it, and keep square roots out of the kernels' loops.
double planeSigmaMax(const Eigen::Matrix3d& cov, const std::vector<Eigen::Vector2d>& circle) {
  const double c00 = cov(0, 0), c01 = cov(0, 1), c02 = cov(0, 2), c11 = cov(1, 1), c12 = cov(1, 2), c22 = cov(2, 2);
  double var_max = c22;
  for (const Eigen::Vector2d& d : circle) {
    const double x = d.x(), y = d.y();
    var_max = std::max(var_max, c00 * x * x + 2.0 * c01 * x * y + 2.0 * c02 * x + c11 * y * y + 2.0 * c12 * y + c22);
  }
  return std::sqrt(std::max(0.0, var_max));
}

// The slope and its bounds: the gradient's norm with its sigma along the gradient.
HazardBound slopeBounds(const Eigen::Vector3d& plane, const Eigen::Matrix3d& cov, double sigmas, double unsafe_sigmas) {
  const Eigen::Vector2d g = plane.head<2>();
  const double gn = g.norm();
  const Eigen::Matrix2d cg = cov.topLeftCorner<2, 2>();
  const double sg = gn > 1e-9 ? std::sqrt(std::max(0.0, g.dot(cg * g))) / gn : std::sqrt(std::max(0.0, 0.5 * cg.trace()));
  return {std::atan(gn) * kDegPerRad, std::atan(std::max(0.0, gn - unsafe_sigmas * sg)) * kDegPerRad,
          std::atan(gn + sigmas * sg) * kDegPerRad};
}

}  // namespace

void TerrainSiteFinder::confirmedLowerBounds(long centre, TerrainSite& site) const {
  const TerrainSiteParams& p = params_;
  terrain_kernels::Window w = window();
  w.known = confirmed_.data();
  Eigen::Vector3d plane;
  Eigen::Matrix3d cov;
  int known = 0;
  double sum_var = 0.0;
  site.slope_deg.lo = site.roughness_m.lo = site.rise_m.lo = 0.0;
  if (!fitPlane(w, centre, plane, cov, known, sum_var) || known < p.min_listed_coverage * foot_cells_) return;
  site.slope_deg.lo = slopeBounds(plane, cov, p.sigmas, p.unsafe_sigmas).lo;
  const float pa = static_cast<float>(plane.x() * cell_m_), pb = static_cast<float>(plane.y() * cell_m_), pc = static_cast<float>(plane.z());
  const float zs = static_cast<float>(p.sigmas), zu = static_cast<float>(p.unsafe_sigmas), spf = static_cast<float>(planeSigmaMax(cov, circle_));
  terrain_kernels::Bounds b;
  terrain_kernels::footprintBounds(w, centre, foot_.data(), foot_.size(), pa, pb, pc, zs, zu, spf, b);
  site.roughness_m.lo = b.lo;
  terrain_kernels::ringBounds(w, centre, ring_.data(), ring_.size(), pa, pb, pc, zs, zu, spf, b);
  site.rise_m.lo = b.lo;
}

bool TerrainSiteFinder::judgeAt(long col, long row, const Eigen::Vector3d& uav_W, TerrainSite& site) const {
  const TerrainSiteParams& p = params_;
  const double cell = cell_m_;
  const long centre = row * stride_ + col;
  Eigen::Vector3d plane;
  Eigen::Matrix3d cov;
  int known = 0;
  double sum_var = 0.0;
  const bool fitted = fitPlane(window(), centre, plane, cov, known, sum_var);
  site.coverage = static_cast<double>(known) / static_cast<double>(foot_cells_);
  if (!fitted || site.coverage < p.min_listed_coverage) return false;
  const long ix = col + x0_, iy = row + y0_;
  const double x0 = (ix + 0.5) * cell, y0 = (iy + 0.5) * cell;
  site.p_W = Eigen::Vector3d(x0, y0, plane.z());
  site.sigma_height_m = std::sqrt(std::max(0.0, cov(2, 2)));
  site.cell_sigma_m = std::sqrt(sum_var / known);
  const double sp = planeSigmaMax(cov, circle_);
  site.slope_deg = slopeBounds(plane, cov, p.sigmas, p.unsafe_sigmas);

  // Roughness: each cell's distance from the plane, bounded by its own sigma and the plane's there, and by the
  // envelope of its top surface.
  const float pa = static_cast<float>(plane.x() * cell), pb = static_cast<float>(plane.y() * cell), pc = static_cast<float>(plane.z());
  const float zs = static_cast<float>(p.sigmas), zu = static_cast<float>(p.unsafe_sigmas), spf = static_cast<float>(sp);
  const terrain_kernels::Window win = window();
  terrain_kernels::Bounds fb;
  terrain_kernels::footprintBounds(win, centre, foot_.data(), foot_.size(), pa, pb, pc, zs, zu, spf, fb);
  const HazardBound rough{fb.value, fb.lo, fb.hi};
  const double excess = fb.excess;
  site.roughness_m = rough;

  // Rise of the ring above the plane (not needed once the footprint is resolved unsafe).
  HazardBound rise{0.0, 0.0, 0.0};
  int ring_known = 0;
  if (outliers_ || !(site.slope_deg.lo > p.max_slope_deg || rough.lo > p.roughness_m)) {
    terrain_kernels::Bounds rb;
    terrain_kernels::ringBounds(win, centre, ring_.data(), ring_.size(), pa, pb, pc, zs, zu, spf, rb);
    rise = {rb.value, rb.lo, rb.hi};
    ring_known = rb.known;
  }
  site.rise_m = rise;
  site.ring_coverage = ring_cells_ == 0 ? 1.0 : static_cast<double>(ring_known) / static_cast<double>(ring_cells_);
  const auto unsafe = [&] {
    return site.slope_deg.lo > p.max_slope_deg || site.roughness_m.lo > p.roughness_m || site.rise_m.lo > p.clearance_m;
  };
  if (outliers_ && unsafe()) confirmedLowerBounds(centre, site);  // a hazard only where looks agree

  if (unsafe()) {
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
  // The chance that the site is safe, each hazard a Gaussian about its estimate with the sigma of its upper bound, the
  // three taken as independent: what the unresolved sites are ranked by (score times p_safe, the expected score).
  const double z = p.sigmas;
  const double rough_p = probabilityWithin(rough.value, rough.hi, z, p.roughness_m);
  site.p_safe = site.state == SiteState::kResolvedSafe ? 1.0
                : site.state == SiteState::kResolvedUnsafe
                    ? 0.0
                    : probabilityWithin(site.slope_deg.value, site.slope_deg.hi, z, p.max_slope_deg) * rough_p *
                          probabilityWithin(rise.value, rise.hi, z, p.clearance_m);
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
  copyWindow(map);
  const long stride = params_.stride_cells, cells = map.params().cells;
  // Centres on a world-fixed lattice, so that a site keeps its place as the window moves.
  const auto first = [stride](long i0) { return i0 + ((stride - i0 % stride) % stride); };
  for (long iy = first(map.firstRow()); iy < map.firstRow() + cells; iy += stride) {
    for (long ix = first(map.firstColumn()); ix < map.firstColumn() + cells; ix += stride) {
      const long col = ix - x0_, row = iy - y0_;
      if (known_[static_cast<std::size_t>(row * stride_ + col)] == 0.0f) continue;
      TerrainSite site;
      if (!judgeAt(col, row, uav_W, site)) continue;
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
    const double ea = expectedScore(a), eb = expectedScore(b);
    if (ea != eb) return ea > eb;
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
}

TerrainSite TerrainSiteFinder::judge(const TerrainMap& map, double x_W, double y_W, const Eigen::Vector3d& uav_W) {
  TerrainSite site;
  site.p_W = Eigen::Vector3d(x_W, y_W, 0.0);
  if (!std::isfinite(x_W) || !std::isfinite(y_W) || !uav_W.allFinite() || std::fabs(map.params().cell_m - cell_m_) > 1e-12 ||
      !map.cell(x_W, y_W)) {
    return site;
  }
  copyWindow(map);
  TerrainSite judged;
  const long col = map.indexOf(x_W) - x0_, row = map.indexOf(y_W) - y0_;
  if (known_[static_cast<std::size_t>(row * stride_ + col)] == 0.0f || !judgeAt(col, row, uav_W, judged)) {
    site.coverage = judged.coverage;
    return site;
  }
  return judged;
}

}  // namespace autoland
