#include <autoland/core/pose.hpp>
#include <autoland/plan/exploration.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::plan {

using Cell = OccupancyMap::Cell;

ExplorationGrid::ExplorationGrid(const Eigen::AlignedBox3d& box, double res) : box_(box), res_(res) {
  if (!(res > 0) || box.isEmpty() || !box.min().allFinite() || !box.max().allFinite()) {
    throw std::invalid_argument("the exploration box must be finite and non-empty, with a positive resolution");
  }
  // OctoMap's cell k spans [k res, (k + 1) res) about the origin.
  Eigen::Vector3d lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::floor(box.min()[a] / res) * res;
    hi[a] = std::ceil(box.max()[a] / res) * res;
    dims_[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / res)));
  }
  const double cells = static_cast<double>(dims_.x()) * dims_.y() * dims_.z();
  if (cells > 4e8) throw std::invalid_argument("the exploration box holds more than 4e8 cells");
  origin_ = lo;
  state_.assign(static_cast<std::size_t>(cells), static_cast<std::uint8_t>(Cell::kUnknown));
  measured_.assign(state_.size(), 1);
  measured_count_ = measured_unknown_ = static_cast<long>(state_.size());
}

bool ExplorationGrid::cellOf(const Eigen::Vector3d& p, Eigen::Vector3i* ijk) const {
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((p[a] - origin_[a]) / res_);
    if (!(f >= 0 && f < dims_[a])) return false;
    (*ijk)[a] = static_cast<int>(f);
  }
  return true;
}

long ExplorationGrid::index(const Eigen::Vector3d& p) const {
  Eigen::Vector3i k;
  return cellOf(p, &k) ? index(k.x(), k.y(), k.z()) : -1;
}

Cell ExplorationGrid::state(const Eigen::Vector3d& p) const {
  const long i = index(p);
  return i < 0 ? Cell::kUnknown : state(i);
}

void ExplorationGrid::set(const Eigen::Vector3d& p, Cell c) {
  const long i = index(p);
  if (i < 0) return;
  auto& s = state_[static_cast<std::size_t>(i)];
  if (measured_[static_cast<std::size_t>(i)]) {
    measured_unknown_ += (c == Cell::kUnknown) - (static_cast<Cell>(s) == Cell::kUnknown);
  }
  if (track_ && s != static_cast<std::uint8_t>(c)) changed_.push_back(i);
  s = static_cast<std::uint8_t>(c);
}

void ExplorationGrid::update(OccupancyMap& map) {
  for (const auto& [p, c] : map.takeChanges()) set(p, c);
}

void ExplorationGrid::setMeasured(const std::function<bool(const Eigen::Vector3d&)>& measured) {
  measured_count_ = measured_unknown_ = 0;
  for (int z = 0; z < dims_.z(); ++z) {
    for (int y = 0; y < dims_.y(); ++y) {
      for (int x = 0; x < dims_.x(); ++x) {
        const long i = index(x, y, z);
        const bool m = measured(centre(x, y, z));
        measured_[static_cast<std::size_t>(i)] = m;
        measured_count_ += m;
        measured_unknown_ += m && state(i) == Cell::kUnknown;
      }
    }
  }
}

bool ExplorationGrid::flightValid(const Eigen::Vector3d& p, double rho) const {
  Eigen::Vector3i c;
  if (!cellOf(p, &c)) return false;
  const double reach = rho + res_ * std::sqrt(3.0) / 2.0;
  const int k = static_cast<int>(std::ceil(reach / res_));
  for (int dz = -k; dz <= k; ++dz) {
    for (int dy = -k; dy <= k; ++dy) {
      for (int dx = -k; dx <= k; ++dx) {
        const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
        if ((centre(q.x(), q.y(), q.z()) - p).norm() > reach) continue;
        if ((q.array() < 0).any() || (q.array() >= dims_.array()).any()) return false;
        const Cell s = state(index(q.x(), q.y(), q.z()));
        if (s == Cell::kOccupied) return false;
        if (s == Cell::kFree) continue;
        // Unknown: the nearest known cell below must be free.
        bool free_below = false;
        for (int z = q.z() - 1; z >= 0; --z) {
          const Cell b = state(index(q.x(), q.y(), z));
          if (b == Cell::kUnknown) continue;
          free_below = b == Cell::kFree;
          break;
        }
        if (!free_below) return false;
      }
    }
  }
  return true;
}

bool ExplorationGrid::flightSegmentValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double rho) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * res_))));
  for (int i = 0; i <= steps; ++i) {
    if (!flightValid(a + (b - a) * (static_cast<double>(i) / steps), rho)) return false;
  }
  return true;
}

const ParamTable<NbvParams>& NbvParams::table() {
  using P = NbvParams;
  static const ParamTable<P> t = {
      {"lambda_per_m", "1/m", 0, 100, "gain discount exp(-lambda c) (Bircher et al.: 0.5)", [](P& p) -> ParamRef { return &p.lambda_per_m; }},
      {"n_init", "", 1, 100000, "nodes before a branch may be chosen (Bircher et al.: 15)", [](P& p) -> ParamRef { return &p.n_init; }},
      {"n_cut", "", 1, 100000, "nodes without gain that end the exploration (Bircher et al.: 200)", [](P& p) -> ParamRef { return &p.n_cut; }},
      {"max_samples", "", 1, 1000000, "sample attempts per replan", [](P& p) -> ParamRef { return &p.max_samples; }},
      {"extension_m", "m", 0.1, 100, "longest tree edge (Bircher et al. indoors: 1)", [](P& p) -> ParamRef { return &p.extension_m; }},
      {"gain_range_m", "m", 0.5, 500, "range of the gain", [](P& p) -> ParamRef { return &p.gain_range_m; }},
      {"gain_stride", "", 1, 16, "cells per gain sample along each axis", [](P& p) -> ParamRef { return &p.gain_stride; }},
      {"rho_m", "m", 0, 50, "inflation radius of the flight check", [](P& p) -> ParamRef { return &p.rho_m; }},
      {"min_gain_m3", "m^3", 0, 1e9, "a smaller gain counts as none", [](P& p) -> ParamRef { return &p.min_gain_m3; }},
      {"min_height_m", "m", 0, 500, "the tree keeps this far above the box's floor", [](P& p) -> ParamRef { return &p.min_height_m; }},
  };
  return t;
}

void NbvParams::validate() const {
  checkParams(*this, table(), "NbvParams");
  if (n_cut < n_init) throw std::invalid_argument("NbvParams: n_cut must be at least n_init");
}

Eigen::Isometry3d MountedCamera::pose(const Eigen::Vector3d& p, double yaw) const {
  return cameraPoseFromMount(p, tilt_rad, yaw);
}

double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

namespace {

// Amanatides-Woo traversal from a to b over the grid's cells: true when a cell other than `target` on the
// way is occupied. Cells outside the grid do not block.
bool rayBlocked(const ExplorationGrid& grid, const Eigen::Vector3d& a, const Eigen::Vector3d& b, long target) {
  const double res = grid.resolution();
  const Eigen::Vector3d o = grid.centre(0, 0, 0) - Eigen::Vector3d::Constant(0.5 * res);
  const Eigen::Vector3d d = b - a;
  Eigen::Vector3i c = ((a - o) / res).array().floor().cast<int>();
  const Eigen::Vector3i end = ((b - o) / res).array().floor().cast<int>();
  Eigen::Vector3i step;
  Eigen::Vector3d t_max, t_delta;
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0) {
      step[k] = 1;
      t_max[k] = ((c[k] + 1) * res + o[k] - a[k]) / d[k];
      t_delta[k] = res / d[k];
    } else if (d[k] < 0) {
      step[k] = -1;
      t_max[k] = (c[k] * res + o[k] - a[k]) / d[k];
      t_delta[k] = -res / d[k];
    } else {
      step[k] = 0;
      t_max[k] = t_delta[k] = std::numeric_limits<double>::infinity();
    }
  }
  const Eigen::Vector3i& dims = grid.dims();
  for (int guard = 0; guard < 100000; ++guard) {
    if (c == end) return false;
    int k = 0;
    if (t_max[1] < t_max[k]) k = 1;
    if (t_max[2] < t_max[k]) k = 2;
    if (t_max[k] > 1.0) return false;
    c[k] += step[k];
    t_max[k] += t_delta[k];
    if ((c.array() >= 0).all() && (c.array() < dims.array()).all()) {
      const long j = grid.index(c.x(), c.y(), c.z());
      if (j != target && grid.state(j) == OccupancyMap::Cell::kOccupied) return true;
    }
  }
  return false;
}

}  // namespace

double nbvGain(const ExplorationGrid& grid, const MountedCamera& cam, const Eigen::Vector3d& p, double yaw,
               const NbvParams& params) {
  const Eigen::Isometry3d T_W_C = cam.pose(p, yaw);
  const Eigen::Matrix3d R_C_W = T_W_C.linear().transpose();
  const double res = grid.resolution();
  const double R = params.gain_range_m;
  // Side planes with a margin of sqrt(2) res (planning.md 5.2), in tangent form.
  const double tx = (cam.camera.width * 0.5) / cam.camera.fx, ty = (cam.camera.height * 0.5) / cam.camera.fy;
  const int s = params.gain_stride;
  const double weight = grid.cellVolume() * s * s * s;
  Eigen::Vector3i lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, static_cast<int>(std::floor((p[a] - R - grid.box().min()[a]) / res)) - 1);
    hi[a] = std::min(grid.dims()[a] - 1, static_cast<int>(std::ceil((p[a] + R - grid.box().min()[a]) / res)) + 1);
  }
  // Align the samples to a lattice fixed in the grid, so that a node's gain does not depend on p's cell.
  for (int a = 0; a < 3; ++a) lo[a] = (lo[a] / s) * s;
  double gain = 0.0;
  const double margin = std::sqrt(2.0) * res;
  const double nx = std::sqrt(1 + tx * tx), ny = std::sqrt(1 + ty * ty);
  for (int z = lo.z(); z <= hi.z(); z += s) {
    for (int y = lo.y(); y <= hi.y(); y += s) {
      for (int x = lo.x(); x <= hi.x(); x += s) {
        const long i = grid.index(x, y, z);
        if (grid.state(i) != Cell::kUnknown) continue;
        const Eigen::Vector3d c = grid.centre(x, y, z);
        const Eigen::Vector3d d = c - p;
        const double dist = d.norm();
        if (dist > R) continue;
        const Eigen::Vector3d q = R_C_W * d;
        if (q.z() <= 0) continue;
        if ((std::abs(q.x()) - tx * q.z()) / nx > margin || (std::abs(q.y()) - ty * q.z()) / ny > margin) continue;
        // The ray from the camera: blocked by an occupied cell it passes (exact cell traversal).
        const bool blocked = rayBlocked(grid, p, c, i);
        if (!blocked) gain += weight;
      }
    }
  }
  return gain < params.min_gain_m3 ? 0.0 : gain;
}

NbvResult planNextBestView(const ExplorationGrid& grid, const MountedCamera& cam, const Eigen::Vector3d& p, double yaw,
                           const NbvParams& params, SplitMix64& rng, const std::vector<NbvNode>& carry) {
  params.validate();
  NbvResult r;
  NbvNode root;
  root.p = p;
  root.yaw = yaw;
  r.tree.push_back(root);
  auto value = [&](NbvNode& n) {
    const NbvNode& parent = r.tree[static_cast<std::size_t>(n.parent)];
    n.cost_m = parent.cost_m + (n.p - parent.p).norm();
    n.gain_m3 = nbvGain(grid, cam, n.p, n.yaw, params);
    n.value = parent.value + n.gain_m3 * std::exp(-params.lambda_per_m * n.cost_m);
  };
  // The previous best branch, re-inserted while its edges stay valid (gains recomputed).
  for (const NbvNode& c : carry) {
    NbvNode n = c;
    n.parent = static_cast<int>(r.tree.size()) - 1;
    if (!grid.flightSegmentValid(r.tree.back().p, n.p, params.rho_m)) break;
    value(n);
    r.tree.push_back(n);
  }
  Eigen::AlignedBox3d box = grid.box();
  box.min().z() += params.min_height_m;
  box.min().array() += params.rho_m;
  box.max().array() -= params.rho_m;
  const bool box_ok = !box.isEmpty();
  auto best_index = [&]() {
    int b = 0;
    for (std::size_t i = 1; i < r.tree.size(); ++i) {
      if (r.tree[i].value > r.tree[static_cast<std::size_t>(b)].value) b = static_cast<int>(i);
    }
    return b;
  };
  int best = best_index();
  while (r.samples < params.max_samples) {
    const int n_nodes = static_cast<int>(r.tree.size());
    const double best_value = r.tree[static_cast<std::size_t>(best)].value;
    if (best_value > 0 && n_nodes >= params.n_init) break;
    if (n_nodes > params.n_cut && best_value <= 0) break;
    if (!box_ok) break;
    ++r.samples;
    Eigen::Vector3d q;
    for (int a = 0; a < 3; ++a) q[a] = rng.uniform(box.min()[a], box.max()[a]);
    const double q_yaw = rng.uniform(-kPi, kPi);
    int near = 0;
    double dmin = (r.tree[0].p - q).squaredNorm();
    for (std::size_t i = 1; i < r.tree.size(); ++i) {
      const double d = (r.tree[i].p - q).squaredNorm();
      if (d < dmin) {
        dmin = d;
        near = static_cast<int>(i);
      }
    }
    const Eigen::Vector3d from = r.tree[static_cast<std::size_t>(near)].p;
    Eigen::Vector3d to = q;
    const double len = std::sqrt(dmin);
    if (len > params.extension_m) to = from + (q - from) * (params.extension_m / len);
    if (len < 1e-6 || !grid.flightSegmentValid(from, to, params.rho_m)) continue;
    NbvNode n;
    n.p = to;
    n.yaw = q_yaw;
    n.parent = near;
    value(n);
    r.tree.push_back(n);
    if (n.value > r.tree[static_cast<std::size_t>(best)].value) best = static_cast<int>(r.tree.size()) - 1;
  }
  const double best_value = r.tree[static_cast<std::size_t>(best)].value;
  if (best_value <= 0 || best == 0) {
    r.finished = true;
    return r;
  }
  for (int i = best; i >= 0; i = r.tree[static_cast<std::size_t>(i)].parent) r.best_branch.push_back(i);
  std::reverse(r.best_branch.begin(), r.best_branch.end());
  r.next = r.tree[static_cast<std::size_t>(r.best_branch[1])];
  return r;
}

LawnmowerPlan planLawnmower(const Eigen::AlignedBox2d& area, double z, double h, double fov_h, double overlap) {
  if (area.isEmpty() || !(h > 0) || !(fov_h > 0 && fov_h < kPi) || !(overlap >= 0 && overlap < 1)) {
    throw std::invalid_argument("lawn-mower: a non-empty area, a positive height, a field of view in (0, pi) and an overlap in [0, 1)");
  }
  LawnmowerPlan out;
  const double w = 2.0 * h * std::tan(fov_h / 2.0);
  out.spacing_m = w * (1.0 - overlap);
  const double width = area.sizes().y();
  out.rows = std::max(1, static_cast<int>(std::ceil(width / out.spacing_m - 1e-9)));
  for (int i = 0; i < out.rows; ++i) {
    const double y = std::min(area.max().y(), area.min().y() + out.spacing_m * (0.5 + i));
    const bool forward = i % 2 == 0;
    const double xa = forward ? area.min().x() : area.max().x(), xb = forward ? area.max().x() : area.min().x();
    out.waypoints.emplace_back(xa, y, z);
    out.waypoints.emplace_back(xb, y, z);
  }
  for (std::size_t i = 1; i < out.waypoints.size(); ++i) out.length_m += (out.waypoints[i] - out.waypoints[i - 1]).norm();
  return out;
}

Leg Leg::make(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double yaw_a, double yaw_b, double v_max, double a_max,
              double yaw_rate_max) {
  if (!(v_max > 0 && a_max > 0 && yaw_rate_max > 0)) throw std::invalid_argument("a leg needs positive limits");
  Leg l;
  l.a = a;
  l.b = b;
  l.yaw_a = yaw_a;
  l.yaw_b = yaw_a + wrapAngle(yaw_b - yaw_a);
  const double L = (b - a).norm();
  const double T_move = L <= v_max * v_max / a_max ? 2.0 * std::sqrt(L / a_max) : L / v_max + v_max / a_max;
  const double T_yaw = std::abs(l.yaw_b - l.yaw_a) / yaw_rate_max;
  l.T = std::max(T_move, T_yaw);
  // A leg stretched for its yaw flies slower: the profile of a lower top speed that takes T.
  // Solve L = v (T - v / a) for the top speed v <= v_max (the smaller root).
  const double disc = l.T * l.T - 4.0 * L / a_max;
  l.v_max = L <= 0 ? v_max : std::min(v_max, 0.5 * a_max * (l.T - std::sqrt(std::max(0.0, disc))));
  l.a_max = a_max;
  return l;
}

void Leg::state(double t, Eigen::Vector3d* p, double* speed, double* yaw) const {
  t = std::clamp(t, 0.0, T);
  const double L = (b - a).norm();
  double s = 0.0, v = 0.0;
  if (L > 0) {
    const double t_acc = std::min(v_max / a_max, T / 2.0);
    const double v_top = a_max * t_acc;
    const double t_cruise = std::max(0.0, T - 2.0 * t_acc);
    if (t < t_acc) {
      s = 0.5 * a_max * t * t;
      v = a_max * t;
    } else if (t < t_acc + t_cruise) {
      s = 0.5 * a_max * t_acc * t_acc + v_top * (t - t_acc);
      v = v_top;
    } else {
      const double td = T - t;
      s = L - 0.5 * a_max * td * td;
      v = a_max * td;
    }
    s = std::clamp(s, 0.0, L);
  }
  if (p) *p = L > 0 ? Eigen::Vector3d(a + (b - a) * (s / L)) : a;
  if (speed) *speed = v;
  if (yaw) *yaw = wrapAngle(T > 0 ? yaw_a + (yaw_b - yaw_a) * (t / T) : yaw_b);
}

}  // namespace autoland::plan
