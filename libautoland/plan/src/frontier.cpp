#include <autoland/plan/frontier.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::plan {

using Cell = OccupancyMap::Cell;

const ParamTable<FrontierParams>& FrontierParams::table() {
  using P = FrontierParams;
  static const ParamTable<P> t = {
      {"tile_m", "m", 0, 200, "the clusters' tile (0: the camera's footprint at the flight height)", [](P& p) -> ParamRef { return &p.tile_m; }},
      {"min_cluster_cells", "", 1, 1e6, "frontier cells a tile needs to be a cluster", [](P& p) -> ParamRef { return &p.min_cluster_cells; }},
      {"replan_s", "s", 0.01, 10, "the tour is planned again this often while flying", [](P& p) -> ParamRef { return &p.replan_s; }},
      {"exact_tour_max", "", 0, 12, "clusters up to which the tour is exact", [](P& p) -> ParamRef { return &p.exact_tour_max; }},
      {"reached_m", "m", 0.1, 50, "a viewpoint this close counts as a visit", [](P& p) -> ParamRef { return &p.reached_m; }},
      {"visits", "", 1, 100, "a cluster still there after this many visits is dropped", [](P& p) -> ParamRef { return &p.visits; }},
      {"rest_s", "s", 0, 600, "after a visit a cluster waits this long before the tour takes it again", [](P& p) -> ParamRef { return &p.rest_s; }},
      {"blind_m", "m", 0, 100, "frontier cells within this of the flight height are left out", [](P& p) -> ParamRef { return &p.blind_m; }},
      {"commit", "", 0, 1, "1: the tour keeps the viewpoint it flies to while that cluster is there", [](P& p) -> ParamRef { return &p.commit; }},
      {"site_min_value", "", 0, 1, "landing objective: a proposal's least expected value", [](P& p) -> ParamRef { return &p.site_min_value; }},
      {"site_looks", "", 1, 100, "landing objective: frames hovered at a site's look point", [](P& p) -> ParamRef { return &p.site_looks; }},
      {"site_seen_m", "m", 0, 100, "landing objective: a proposal this close to a looked-at site is not looked at again",
       [](P& p) -> ParamRef { return &p.site_seen_m; }},
  };
  return t;
}

void FrontierParams::validate() const { checkParams(*this, table(), "frontier parameter"); }

FrontierMap::FrontierMap(const ExplorationGrid& grid, double tile_m, double max_z) : tile_m_(tile_m), max_z_(max_z) {
  if (!(tile_m > 0.0) || !std::isfinite(tile_m)) throw std::invalid_argument("the frontier's tile must be a positive length");
  const long n = static_cast<long>(grid.dims().x()) * grid.dims().y() * grid.dims().z();
  for (long i = 0; i < n; ++i) examine(grid, i);
}

std::int64_t FrontierMap::tileOf(const Eigen::Vector3d& p) const {
  const auto tx = static_cast<std::int64_t>(std::floor(p.x() / tile_m_)), ty = static_cast<std::int64_t>(std::floor(p.y() / tile_m_));
  return (tx + (1ll << 30)) * (1ll << 31) + (ty + (1ll << 30));
}

void FrontierMap::examine(const ExplorationGrid& grid, long i) {
  const Eigen::Vector3i& d = grid.dims();
  const int x = static_cast<int>(i % d.x()), y = static_cast<int>((i / d.x()) % d.y()), z = static_cast<int>(i / (static_cast<long>(d.x()) * d.y()));
  bool is_frontier = false;
  if (grid.measured(i) && grid.state(i) == Cell::kUnknown && grid.centre(x, y, z).z() <= max_z_) {
    const int nb[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& o : nb) {
      const int xx = x + o[0], yy = y + o[1], zz = z + o[2];
      if (xx < 0 || yy < 0 || zz < 0 || xx >= d.x() || yy >= d.y() || zz >= d.z()) continue;
      if (grid.state(grid.index(xx, yy, zz)) == Cell::kFree) {
        is_frontier = true;
        break;
      }
    }
  }
  const bool was = frontier_.count(i) != 0;
  if (is_frontier == was) return;
  const Eigen::Vector3d c = grid.centre(x, y, z);
  Tile& t = tiles_[tileOf(c)];
  if (is_frontier) {
    frontier_.insert(i);
    ++t.cells;
    t.sum += c;
  } else {
    frontier_.erase(i);
    --t.cells;
    t.sum -= c;
  }
}

void FrontierMap::update(const ExplorationGrid& grid, const std::vector<long>& changed) {
  const Eigen::Vector3i& d = grid.dims();
  const long sx = 1, sy = d.x(), sz = static_cast<long>(d.x()) * d.y(), n = sz * d.z();
  std::unordered_set<long> seen;
  for (const long i : changed) {
    for (const long j : {i, i - sx, i + sx, i - sy, i + sy, i - sz, i + sz}) {
      if (j < 0 || j >= n || !seen.insert(j).second) continue;
      examine(grid, j);  // a neighbour across a row's end is examined needlessly, never wrongly
    }
  }
}

std::vector<FrontierCluster> FrontierMap::clusters(const ExplorationGrid& grid, int min_cells, double fly_z, double margin_m) const {
  std::vector<FrontierCluster> out;
  const Eigen::AlignedBox3d& b = grid.box();
  const double x0 = b.min().x() + margin_m, x1 = std::max(x0, b.max().x() - margin_m);
  const double y0 = b.min().y() + margin_m, y1 = std::max(y0, b.max().y() - margin_m);
  for (const auto& [key, t] : tiles_) {
    if (t.cells < min_cells) continue;
    FrontierCluster c;
    c.tile = key;
    c.cells = t.cells;
    c.centroid = t.sum / t.cells;
    c.viewpoint = Eigen::Vector3d(std::clamp(c.centroid.x(), x0, x1), std::clamp(c.centroid.y(), y0, y1), fly_z);
    out.push_back(c);
  }
  // A fixed order (the hash map's is not): by tile.
  std::sort(out.begin(), out.end(), [](const FrontierCluster& a, const FrontierCluster& b) { return a.tile < b.tile; });
  return out;
}

namespace {

// Held-Karp over an open path from start: best[mask][last] the shortest path from start through mask ending at last.
std::vector<int> exactTour(const Eigen::Vector3d& start, const std::vector<Eigen::Vector3d>& pts) {
  const int n = static_cast<int>(pts.size());
  const std::size_t full = (std::size_t{1} << n);
  std::vector<double> best(full * n, std::numeric_limits<double>::infinity());
  std::vector<int> from(full * n, -1);
  for (int k = 0; k < n; ++k) best[(std::size_t{1} << k) * n + k] = (pts[k] - start).norm();
  for (std::size_t mask = 1; mask < full; ++mask) {
    for (int last = 0; last < n; ++last) {
      const double here = best[mask * n + last];
      if (!(mask & (std::size_t{1} << last)) || !std::isfinite(here)) continue;
      for (int next = 0; next < n; ++next) {
        if (mask & (std::size_t{1} << next)) continue;
        const std::size_t m2 = mask | (std::size_t{1} << next);
        const double c = here + (pts[next] - pts[last]).norm();
        if (c < best[m2 * n + next]) {
          best[m2 * n + next] = c;
          from[m2 * n + next] = last;
        }
      }
    }
  }
  int last = 0;
  for (int k = 1; k < n; ++k) {
    if (best[(full - 1) * n + k] < best[(full - 1) * n + last]) last = k;
  }
  std::vector<int> order;
  std::size_t mask = full - 1;
  while (last >= 0) {
    order.push_back(last);
    const int prev = from[mask * n + last];
    mask &= ~(std::size_t{1} << last);
    last = prev;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace

std::vector<int> planTour(const Eigen::Vector3d& start, const std::vector<Eigen::Vector3d>& pts, int exact_max) {
  const int n = static_cast<int>(pts.size());
  if (n == 0) return {};
  if (n <= std::min(exact_max, 16)) return exactTour(start, pts);
  // Nearest neighbour, then 2-opt moves (reverse a stretch) while one shortens the path.
  std::vector<int> order;
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  Eigen::Vector3d at = start;
  for (int step = 0; step < n; ++step) {
    int pick = -1;
    double d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      if (!used[static_cast<std::size_t>(k)] && (pts[static_cast<std::size_t>(k)] - at).norm() < d) {
        d = (pts[static_cast<std::size_t>(k)] - at).norm();
        pick = k;
      }
    }
    used[static_cast<std::size_t>(pick)] = 1;
    order.push_back(pick);
    at = pts[static_cast<std::size_t>(pick)];
  }
  const auto point = [&](int i) { return i < 0 ? start : pts[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])]; };
  for (bool better = true; better;) {
    better = false;
    for (int i = 0; i + 1 < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        // Reversing order[i..j]: the edges (i-1, i) and (j, j+1) become (i-1, j) and (i, j+1); the path is open at its end.
        const double before = (point(i) - point(i - 1)).norm() + (j + 1 < n ? (point(j + 1) - point(j)).norm() : 0.0);
        const double after = (point(j) - point(i - 1)).norm() + (j + 1 < n ? (point(j + 1) - point(i)).norm() : 0.0);
        if (after < before - 1e-9) {
          std::reverse(order.begin() + i, order.begin() + j + 1);
          better = true;
        }
      }
    }
  }
  return order;
}

int pickProposal(const Eigen::Vector3d& from, const std::vector<SiteProposal>& proposals, const std::vector<Eigen::Vector3d>& looked,
                 double min_value, double v_mps, double seen_m) {
  int best = -1;
  double best_rate = 0.0;
  for (std::size_t i = 0; i < proposals.size(); ++i) {
    const SiteProposal& s = proposals[i];
    if (!(s.value >= min_value) || !s.p_W.allFinite()) continue;
    const bool seen = std::any_of(looked.begin(), looked.end(), [&](const Eigen::Vector3d& q) { return (q - s.p_W).head<2>().norm() <= seen_m; });
    if (seen) continue;
    const double rate = s.value / (1.0 + (s.p_W - from).norm() / v_mps);
    if (best < 0 || rate > best_rate) {
      best = static_cast<int>(i);
      best_rate = rate;
    }
  }
  return best;
}

void Follower::step(double dt, const Eigen::Vector3d& target, bool stop, double v_max, double a_max, double yaw_rate_max) {
  if (!(dt > 0.0)) return;
  const Eigen::Vector3d to = target - p;
  const double d = to.norm();
  Eigen::Vector3d v_want = Eigen::Vector3d::Zero();
  if (d > 1e-9) {
    // Stopping: no faster than braking allows, nor than the distance left in one step (no overshoot, no limit cycle).
    const double speed = stop ? std::min({v_max, std::sqrt(2.0 * a_max * d), d / dt}) : v_max;
    v_want = to / d * speed;
  }
  Eigen::Vector3d dv = v_want - v;
  const double most = a_max * dt;
  if (dv.norm() > most) dv *= most / dv.norm();
  const Eigen::Vector3d v_next = v + dv;
  p += 0.5 * (v + v_next) * dt;
  v = v_next;
  // Within what one step can still brake away: at rest on the target.
  if (stop && (target - p).norm() < 0.5 * a_max * dt * dt && v.norm() <= a_max * dt) {
    p = target;
    v.setZero();
  }
  // The yaw toward the motion, at most yaw_rate_max.
  if (v.head<2>().norm() > 0.2) {
    const double want = std::atan2(v.y(), v.x());
    const double turn = wrapAngle(want - yaw);
    yaw = wrapAngle(yaw + std::clamp(turn, -yaw_rate_max * dt, yaw_rate_max * dt));
  }
}

}  // namespace autoland::plan
