#include <autoland/core/selection.hpp>

namespace autoland {

std::vector<Cluster> rankForOperator(const std::vector<Cluster>& clusters, std::size_t max_count) {
  std::vector<Cluster> out = clusters;
  if (max_count > 0 && out.size() > max_count) out.resize(max_count);
  return out;
}

int lowBatteryIndex(const Cluster* clusters, std::size_t n) {
  int best = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (best < 0 || clusters[i].score > clusters[best].score) best = static_cast<int>(i);
  }
  return best;
}

int lostLinkIndex(const Cluster* clusters, std::size_t n, const Eigen::Vector3d& remote_station_W,
                  double min_safe_score) {
  int best = -1;
  double best_d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Cluster& c = clusters[i];
    if (c.score < min_safe_score) continue;
    const double d2 = (c.p_W - remote_station_W).squaredNorm();
    if (best < 0 || d2 < best_d2 || (d2 == best_d2 && c.score > clusters[best].score)) {
      best = static_cast<int>(i);
      best_d2 = d2;
    }
  }
  return best;
}

std::optional<Cluster> chooseLowBattery(const std::vector<Cluster>& clusters) {
  const int i = lowBatteryIndex(clusters.data(), clusters.size());
  return i < 0 ? std::nullopt : std::optional<Cluster>(clusters[i]);
}

std::optional<Cluster> chooseLostLink(const std::vector<Cluster>& clusters,
                                      const Eigen::Vector3d& remote_station_W,
                                      double min_safe_score) {
  const int i = lostLinkIndex(clusters.data(), clusters.size(), remote_station_W, min_safe_score);
  return i < 0 ? std::nullopt : std::optional<Cluster>(clusters[i]);
}

}  // namespace autoland
