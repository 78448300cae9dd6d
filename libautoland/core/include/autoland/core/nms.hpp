// Non-maximum suppression of landing candidates in the world frame, the one rule every detector uses:
// candidates are taken best first, and one whose world point lies closer than radius_m to a candidate
// already taken is dropped, so that no candidate lies inside another's footprint.
#pragma once

#include <autoland/core/candidate.hpp>

#include <cstddef>
#include <vector>

namespace autoland {

// best_first must already be in the order to take them; at most max_count are kept.
std::vector<Candidate> suppressNearby(const std::vector<Candidate>& best_first, double radius_m, std::size_t max_count);
// The same into out (cleared first; its capacity is reused, so nothing is allocated once it has grown).
void suppressNearbyInto(const std::vector<Candidate>& best_first, double radius_m, std::size_t max_count,
                        std::vector<Candidate>& out);

// Sorts by score, best first, keeping the given order among equal scores (stable), then suppressNearby.
std::vector<Candidate> suppressNearbyByScore(std::vector<Candidate> candidates, double radius_m, std::size_t max_count);

}  // namespace autoland
