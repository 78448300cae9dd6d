// Choosing where to land among the clusters of a sequence, for the paper's three situations.
#pragma once

#include <autoland/core/site_list.hpp>

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace autoland {

enum class LandingSituation {
  kPlanned,     // an operator picks from a ranked list
  kLowBattery,  // land now: the best site of a run with the energy-weighted (emergency) preset
  kLostLink,    // no link: the safe site closest to the remote station
};

// Planned: the clusters ranked for an operator, best score first (the order SiteList::clusters()
// already gives), at most max_count of them (0 = all).
std::vector<Cluster> rankForOperator(const std::vector<Cluster>& clusters, std::size_t max_count = 0);

// Low battery: the best-scoring cluster. Run the detector with MittalParams::emergency() so that the
// scores already weigh energy at 0.7. Empty when there is no cluster.
std::optional<Cluster> chooseLowBattery(const std::vector<Cluster>& clusters);

// Lost link: among clusters scoring at least min_safe_score, the one closest (Euclidean) to the remote
// station; ties go to the higher score. Empty when no cluster is safe enough.
std::optional<Cluster> chooseLostLink(const std::vector<Cluster>& clusters,
                                      const Eigen::Vector3d& remote_station_W,
                                      double min_safe_score);

// The same two choices as indices into clusters[0, n), -1 when there is none: no copy, for the streaming
// API's per-frame selection.
int lowBatteryIndex(const Cluster* clusters, std::size_t n);
int lostLinkIndex(const Cluster* clusters, std::size_t n, const Eigen::Vector3d& remote_station_W,
                  double min_safe_score);

}  // namespace autoland
