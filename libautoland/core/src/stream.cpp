#include <autoland/core/depth.hpp>
#include <autoland/core/stream.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace autoland {

LandingSituation situationFromName(const std::string& name) {
  if (name == "planned") return LandingSituation::kPlanned;
  if (name == "low-battery") return LandingSituation::kLowBattery;
  if (name == "lost-link") return LandingSituation::kLostLink;
  throw std::invalid_argument("unknown situation '" + name + "' (planned, low-battery or lost-link)");
}

const char* situationName(LandingSituation situation) {
  switch (situation) {
    case LandingSituation::kLowBattery:
      return "low-battery";
    case LandingSituation::kLostLink:
      return "lost-link";
    case LandingSituation::kPlanned:
      break;
  }
  return "planned";
}

void StreamOptions::validate(const MittalParams& params) const {
  const std::size_t per_frame = static_cast<std::size_t>(terrain_map ? map_sites.max_sites : params.max_candidates);
  if (site_capacity < 2 * per_frame || site_capacity > 100'000'000) {
    throw std::invalid_argument("StreamOptions: site_capacity = " + std::to_string(site_capacity) +
                                " (must hold at least two frames of candidates, " + std::to_string(2 * per_frame) +
                                ", and at most 100000000)");
  }
  if (!(eviction_cell_m > 0.0) || eviction_cell_m > 1e4) {
    throw std::invalid_argument("StreamOptions: eviction_cell_m = " + std::to_string(eviction_cell_m) +
                                " (must be in (0, 10000] m)");
  }
  if (!remote_station_W.allFinite()) throw std::invalid_argument("StreamOptions: remote_station_W is not finite");
  if (terrain_map) {
    map.validate();
    map_sites.validate();
    if (!(map_max_jump_m > 0.0) || !std::isfinite(map_max_jump_m)) {
      throw std::invalid_argument("StreamOptions: map_max_jump_m = " + std::to_string(map_max_jump_m) + " (must be positive)");
    }
  }
}

namespace {

SiteListParams boundedSites(const MittalParams& params, const StreamOptions& options) {
  options.validate(params);
  SiteListParams p = params.sites;
  p.max_sites = options.site_capacity;
  return p;
}

}  // namespace

LandingSiteStream::LandingSiteStream(const MittalParams& params, const StreamOptions& options)
    : detector_(params), options_(options), sites_(boundedSites(params, options)) {
  sites_.reserve(options_.site_capacity);
  if (options_.terrain_map) {
    map_ = std::make_unique<TerrainMap>(options_.map);
    finder_ = std::make_unique<TerrainSiteFinder>(options_.map_sites, options_.map.cell_m);
    jumps_ = std::make_unique<MapJumpGuard>(options_.map_max_jump_m, "StreamOptions");
    finder_->setDepthOutliers(options_.map_depth_outliers);
    const std::size_t n = static_cast<std::size_t>(options_.map_sites.max_sites);
    terrain_sites_.reserve(n);
    terrain_unsafe_.reserve(n);
    result_.candidates.reserve(n);
    refused_.reserve(n);
  }
}

void LandingSiteStream::processMap(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                                   const cv::Mat& depth_sigma_m) {
  const Eigen::Vector3d t = T_W_C.translation();
  map_->checkFrame(depth_m, camera, T_W_C, depth_sigma_m);  // refused before anything changes
  if (jumps_->jumped(t)) map_->clear();
  map_->follow(depth_m, camera, T_W_C);
  result_.valid_pixels = static_cast<int>(map_->fuse(depth_m, camera, T_W_C, depth_sigma_m));
  finder_->find(*map_, t, terrain_sites_, nullptr, &terrain_unsafe_);
  const Eigen::Isometry3d T_C_W = T_W_C.inverse();
  terrainSiteCandidates(terrain_sites_, camera, T_C_W, result_.candidates);
  terrainSiteCandidates(terrain_unsafe_, camera, T_C_W, refused_);
  result_.maps = nullptr;
}

const StreamFrameStats& LandingSiteStream::process(const cv::Mat& depth_m, const PinholeCamera& camera,
                                                   const Eigen::Isometry3d& T_W_C, double stamp_s, const cv::Mat& rgb,
                                                   const cv::Mat& depth_sigma_m) {
  static const std::string who = "LandingSiteStream::process";
  checkDepthImage(depth_m, camera, who);
  if (!rgb.empty() && (rgb.type() != CV_8UC3 || rgb.size() != depth_m.size())) {
    throw std::invalid_argument(who + ": rgb must be CV_8UC3 of the depth's size");
  }
  if (!std::isfinite(stamp_s) || (frames_ > 0 && stamp_s < last_stamp_s_)) {
    throw std::invalid_argument(who + ": stamp " + std::to_string(stamp_s) + " s is not finite or goes back in time (last " +
                                std::to_string(last_stamp_s_) + " s)");
  }
  if (!T_W_C.matrix().allFinite()) throw std::invalid_argument(who + ": the pose is not finite");

  const auto t0 = std::chrono::steady_clock::now();
  if (map_) {
    processMap(depth_m, camera, T_W_C, depth_sigma_m);
  } else {
    detector_.detect(depth_m, camera, T_W_C, result_, depth_sigma_m);
  }
  const auto t1 = std::chrono::steady_clock::now();

  stats_.compacted = false;
  const std::size_t incoming = result_.candidates.size();
  if (sites_.size() + incoming > options_.site_capacity) {
    sites_.compact(options_.eviction_cell_m, options_.site_capacity / 2);
    stats_.compacted = true;
    ++compactions_;
  }
  stats_.new_sites = sites_.add(result_.candidates, static_cast<int>(frames_));
  if (map_) sites_.refuse(refused_);  // what the map now resolves unsafe leaves the clusters
  cluster_count_ = sites_.clustersInto(clusters_);
  switch (options_.situation) {
    case LandingSituation::kPlanned:
      selected_ = cluster_count_ > 0 ? 0 : -1;
      break;
    case LandingSituation::kLowBattery:
      selected_ = lowBatteryIndex(clusters_.data(), cluster_count_);
      break;
    case LandingSituation::kLostLink:
      selected_ = lostLinkIndex(clusters_.data(), cluster_count_, options_.remote_station_W,
                                map_ ? kTerrainSafeScore : detector_.params().threshold);
      break;
  }
  const auto t2 = std::chrono::steady_clock::now();

  stats_.frame_index = frames_;
  stats_.stamp_s = stamp_s;
  stats_.valid_pixels = result_.valid_pixels;
  stats_.candidates = incoming;
  stats_.detect_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  stats_.update_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  ++frames_;
  last_stamp_s_ = stamp_s;
  return stats_;
}

void LandingSiteStream::reset() {
  sites_.reset();
  sites_.reserve(options_.site_capacity);
  result_.candidates.clear();
  result_.maps = nullptr;
  cluster_count_ = 0;
  selected_ = -1;
  frames_ = 0;
  compactions_ = 0;
  stats_ = StreamFrameStats();
  if (map_) map_->clear();
  terrain_sites_.clear();
  terrain_unsafe_.clear();
  if (jumps_) jumps_->reset();
}

}  // namespace autoland
