#include <autoland/core/selection.hpp>

namespace autoland {

std::vector<Cluster> rankForOperator(const std::vector<Cluster>& clusters, std::size_t max_count) {
  std::vector<Cluster> out = clusters;
  if (max_count > 0 && out.size() > max_count) out.resize(max_count);
  return out;
}

std::optional<Cluster> chooseLowBattery(const std::vector<Cluster>& clusters) {
  std::optional<Cluster> best;
  for (const Cluster& c : clusters) {
    if (!best || c.score > best->score) best = c;
  }
  return best;
}

std::optional<Cluster> chooseLostLink(const std::vector<Cluster>& clusters,
                                      const Eigen::Vector3d& remote_station_W,
                                      double min_safe_score) {
  std::optional<Cluster> best;
  double best_d2 = 0.0;
  for (const Cluster& c : clusters) {
    if (c.score < min_safe_score) continue;
    const double d2 = (c.p_W - remote_station_W).squaredNorm();
    if (!best || d2 < best_d2 || (d2 == best_d2 && c.score > best->score)) {
      best = c;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace autoland
