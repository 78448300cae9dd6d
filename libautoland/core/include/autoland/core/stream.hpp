// The detector as the UAV runs it: one frame at a time from a live stream (depth, pose, stamp, optionally
// RGB), the frame's candidates out, and the global site list, its clusters and the site for the current
// situation kept across frames, with bounded memory and no heap allocation per frame in steady state.
//
// Memory: the site list never holds more than site_capacity sites. Before a frame whose candidates might
// not fit, the list is compacted: per cell of eviction_cell_m (doubled until at most half the capacity
// remains) only the best-scoring site stays (ties: the earliest), and the links and clusters are rebuilt
// from the kept sites. A flight of any length therefore keeps the best site of every place it has seen,
// at a resolution that coarsens only as the area grows.
//
// Allocation: once a frame of the size has been seen, process() allocates nothing on a frame that adds no
// new site (hovering or flying over mapped ground), with OpenCV on one thread. A frame that adds sites may
// allocate inside the k-d tree (nanoflann's dynamic index grows in blocks), and a compaction rebuilds the
// tree. stream_alloc_test counts every malloc to show both.
// With StreamOptions::terrain_map, the frames go into a terrain map (core/terrain_map.hpp) instead of the per-frame
// detector, and the frame's candidates are the map's sites after it (core/terrain_sites.hpp: resolved-safe, then
// unresolved; terrainSiteCandidate's scores), so that the site list and the situation's choice rest on the fused map;
// the lost-link choice takes only resolved-safe clusters. The map's memory is fixed at construction.
// Not thread-safe: one stream per camera, used from one thread.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/core/mittal_detector.hpp>
#include <autoland/core/selection.hpp>
#include <autoland/core/site_list.hpp>
#include <autoland/core/terrain_map.hpp>
#include <autoland/core/terrain_sites.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace autoland {

// "planned", "low-battery" or "lost-link" (the command line's names); throws std::invalid_argument.
LandingSituation situationFromName(const std::string& name);
const char* situationName(LandingSituation situation);

struct StreamOptions {
  std::size_t site_capacity = 20000;   // the most sites the list holds (about 100 bytes each)
  double eviction_cell_m = 1.0;        // the compaction's first cell size
  LandingSituation situation = LandingSituation::kPlanned;
  Eigen::Vector3d remote_station_W = Eigen::Vector3d::Zero();  // for kLostLink
  bool terrain_map = false;            // candidates from a terrain map fused over the flight
  TerrainMapParams map;
  TerrainSiteParams map_sites;         // its weights: set them from the MittalParams' c1..c4 to keep the preset's
  double map_max_jump_m = 5.0;         // a camera move larger than this between frames resets the map
  bool map_depth_outliers = false;     // the depth may hold gross errors (a stereo camera: DetectorFrame::depth_outliers)
  // Throws std::invalid_argument naming the bad member (a capacity below two frames of candidates, ...).
  void validate(const MittalParams& params) const;
};

// What process() did with one frame.
struct StreamFrameStats {
  std::size_t frame_index = 0;
  double stamp_s = 0.0;
  int valid_pixels = 0;
  std::size_t candidates = 0;
  std::size_t new_sites = 0;
  bool compacted = false;
  double detect_ms = 0.0;   // the detector's stages
  double update_ms = 0.0;   // site list, compaction, clusters and selection
};

// A view of the clusters, best first; valid until the next process() or reset().
struct ClusterSpan {
  const Cluster* first = nullptr;
  std::size_t count = 0;
  const Cluster* begin() const { return first; }
  const Cluster* end() const { return first + count; }
  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
  const Cluster& operator[](std::size_t i) const { return first[i]; }
};

class LandingSiteStream {
 public:
  explicit LandingSiteStream(const MittalParams& params = MittalParams::sim(),
                             const StreamOptions& options = StreamOptions());

  // One frame. depth_m: CV_32FC1 metres of the camera's size (else std::invalid_argument; bad pixel values
  // are invalid pixels). stamp_s must be finite and not earlier than the last frame's. rgb, when not empty,
  // must be CV_8UC3 of the same size (the paper's detector does not use it). An exception leaves the stream
  // as it was before the call. depth_sigma_m, when not empty, is the sigma of each depth pixel (CV_32FC1 of
  // the same size; autoland/core/depth_noise.hpp): the candidates and sites carry it, and repeats are fused.
  const StreamFrameStats& process(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                                  double stamp_s, const cv::Mat& rgb = cv::Mat(), const cv::Mat& depth_sigma_m = cv::Mat());

  const std::vector<Candidate>& candidates() const { return result_.candidates; }  // the last frame's
  const MittalMaps* maps() const { return result_.maps; }                          // the last frame's
  const StreamFrameStats& last() const { return stats_; }
  const SiteList& sites() const { return sites_; }
  ClusterSpan clusters() const { return {clusters_.data(), cluster_count_}; }
  // The site for the situation: planned, the top-ranked cluster; low battery, the best-scoring one; lost
  // link, the safe cluster (score >= the threshold) closest to the remote station. nullptr when none.
  const Cluster* selected() const { return selected_ < 0 ? nullptr : &clusters_[selected_]; }

  // The terrain map and its last frame's sites (resolved-safe, then unresolved, best first), nullptr and empty without
  // terrain_map.
  const TerrainMap* terrainMap() const { return map_.get(); }
  const std::vector<TerrainSite>& terrainSites() const { return terrain_sites_; }
  // Every footprint the map's last search judged, in all three states (TerrainSiteFinder::judged); empty without it.
  const std::vector<TerrainSite>& terrainJudged() const { return finder_ ? finder_->judged() : terrain_unsafe_; }
  std::size_t mapResets() const { return jumps_ ? static_cast<std::size_t>(jumps_->resets()) : 0; }

  std::size_t frames() const { return frames_; }
  std::size_t compactions() const { return compactions_; }
  const MittalParams& params() const { return detector_.params(); }
  const StreamOptions& options() const { return options_; }

  void reset();  // forget the flight

 private:
  // The terrain map's part of process(): fuse, sites, candidates into result_.
  void processMap(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, const cv::Mat& depth_sigma_m);

  MittalDetector detector_;
  StreamOptions options_;
  std::unique_ptr<TerrainMap> map_;
  std::unique_ptr<TerrainSiteFinder> finder_;
  std::vector<TerrainSite> terrain_sites_, terrain_unsafe_;
  std::vector<Candidate> refused_;  // the terrain map's resolved-unsafe sites of the last frame, as candidates
  std::unique_ptr<MapJumpGuard> jumps_;  // the map's reset on a pose jump
  SiteList sites_;
  MittalResult result_;
  StreamFrameStats stats_;
  std::vector<Cluster> clusters_;
  std::size_t cluster_count_ = 0;
  int selected_ = -1;
  std::size_t frames_ = 0;
  std::size_t compactions_ = 0;
  double last_stamp_s_ = 0.0;
};

}  // namespace autoland
