// The global list of landing sites over a sequence (paper: "Clustering of Landing Sites"). A candidate
// joins the list only if no site lies within dedup_radius_m (k-d tree, nanoflann). Sites are clustered
// by single-linkage agglomerative hierarchical clustering cut at a Euclidean threshold and a z-difference
// threshold: two sites link when |p - q| <= cluster_distance_m and |p.z - q.z| <= cluster_dz_m; a cluster
// is a connected set of links, reported at its centroid with the mean score of its members. Links are
// kept in a union-find as sites arrive, so an update costs O(k log n) for k new candidates and the
// clustering is exactly the one a batch single-linkage run would give.
// Sites that know their sensor (candidates with sigma_height_m > 0, autoland/core/depth_noise.hpp): a z
// difference counts only beyond 2 sigma of the two heights (dz' = max(0, |dz| - 2 sqrt(s1^2 + s2^2))) in the
// repeat and link tests, and a repeat is fused into its site with inverse-variance weights (position, score
// and sigmas), so a site seen from 8 m outweighs the same site seen from 25 m. A site is found and linked
// where it was first seen; what it reports is the fusion. Without sigmas (0) the tests and the site are the
// paper's: a repeat is dropped.
// Sites of a terrain map (candidates whose state is not kFrame, autoland/core/terrain_sites.hpp): the map has fused
// every look already, so a repeat takes the map's latest verdict (position, score, sigmas, state) instead of being
// fused again, and refuse() marks the sites the map now resolves unsafe. A resolved-unsafe site is in no cluster (a
// cluster whose every site is refused is gone); the links it made stay, so two groups it joined stay one cluster.
// Memory is bounded: at most max_sites sites are kept; later candidates are counted as dropped, unless the
// owner compacts the list (compact(): the best site per spatial cell), as LandingSiteStream does on a flight of
// any length (autoland/core/stream.hpp).
// Not thread-safe: one SiteList per sequence, used from one thread.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/candidate.hpp>

#include <cstddef>
#include <memory>
#include <vector>

namespace autoland {

struct SiteListParams {
  double dedup_radius_m = 0.1;      // a candidate closer than this to a site is a repeat (not added)
  double cluster_distance_m = 0.5;  // single-linkage Euclidean threshold (paper, sim and real)
  double cluster_dz_m = 0.01;       // single-linkage z-difference threshold (paper: sim 0.01, real 0.05)
  std::size_t max_sites = 2'000'000;  // hard bound on memory (about 100 bytes a site)

  static const ParamTable<SiteListParams>& table();
  // Throws std::invalid_argument naming the bad member.
  void validate() const;
};

struct Site {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // world position (m), fused over its observations
  double score = 0.0;                              // the candidate's score when it was added (or fused)
  int frame_index = 0;                             // index of the frame that added it
  int u = 0;                                       // pixel in that frame
  int v = 0;
  double sigma_height_m = 0.0;    // sigma of p_W.z, fused (0: unknown)
  double sigma_flatness_m = 0.0;  // sigma of a depth step in its footprint, fused (0: unknown)
  bool resolved = true;           // some observation resolved its flatness (Candidate::resolved)
  int observations = 1;           // the candidates that found it (the first and its repeats)
  SiteState state = SiteState::kFrame;  // a terrain map's latest verdict (kFrame: a per-frame detector's site)
};

struct Cluster {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // centroid of the members (m)
  double score = 0.0;                              // mean score of the members
  std::vector<std::size_t> members;                // indices into SiteList::sites()
  double sigma_height_m = 0.0;    // sigma of the centroid's height: sqrt(sum of the members' variances) / n
  double sigma_flatness_m = 0.0;  // the largest of the members'
  bool resolved = true;           // every member resolved
};

class SiteList {
 public:
  explicit SiteList(const SiteListParams& params = SiteListParams());
  ~SiteList();
  SiteList(SiteList&&) noexcept;
  SiteList& operator=(SiteList&&) noexcept;

  // Adds the candidates of one frame; returns how many became new sites.
  std::size_t add(const std::vector<Candidate>& candidates, int frame_index);
  // The sites a terrain map resolves unsafe in this frame (DetectorOutput::refused): each one's repeat in the list,
  // if any, takes the verdict and its score and leaves the clusters. Adds no site; returns how many it marked.
  std::size_t refuse(const std::vector<Candidate>& refused);

  const std::vector<Site>& sites() const;
  std::size_t size() const;
  std::size_t droppedCount() const;  // candidates refused because max_sites was reached

  // The clusters of the sites that are not resolved unsafe, best score first (ties: more members first, then lower first member index).
  std::vector<Cluster> clusters() const;
  // The same clusters in the first N elements of storage, N returned. Elements and their member vectors are
  // reused and storage never shrinks, so once it has grown this allocates nothing.
  std::size_t clustersInto(std::vector<Cluster>& storage) const;

  // Room for n sites without reallocation (the tree grows on its own as sites arrive).
  void reserve(std::size_t n);

  // Eviction: keeps the best-scoring site of every cell_m x cell_m x cell_m cell of the world (ties: the
  // earliest), doubling the cell until at most keep_at_most sites remain, then rebuilds the tree and the links
  // from the kept sites in their original order: the clusters are those a list of only the kept sites would
  // give. Returns the cell size used. Allocates (the tree is rebuilt): call it when the list is full, not on
  // every frame.
  double compact(double cell_m, std::size_t keep_at_most);

  void reset();
  const SiteListParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autoland
