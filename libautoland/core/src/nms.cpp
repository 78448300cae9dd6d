#include <autoland/core/nms.hpp>

#include <algorithm>

namespace autoland {

std::vector<Candidate> suppressNearby(const std::vector<Candidate>& best_first, double radius_m, std::size_t max_count) {
  std::vector<Candidate> out;
  suppressNearbyInto(best_first, radius_m, max_count, out);
  return out;
}

void suppressNearbyInto(const std::vector<Candidate>& best_first, double radius_m, std::size_t max_count,
                        std::vector<Candidate>& out) {
  out.clear();
  const double r2 = radius_m * radius_m;
  for (const Candidate& c : best_first) {
    if (out.size() >= max_count) break;
    const bool near_taken =
        std::any_of(out.begin(), out.end(), [&](const Candidate& t) { return (t.p_W - c.p_W).squaredNorm() < r2; });
    if (!near_taken) out.push_back(c);
  }
}

std::vector<Candidate> suppressNearbyByScore(std::vector<Candidate> candidates, double radius_m, std::size_t max_count) {
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  return suppressNearby(candidates, radius_m, max_count);
}

}  // namespace autoland
