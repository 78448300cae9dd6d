// sites.json of docs/conventions.md ("Landing sites on disk"): method, params, per-frame candidates,
// the global site list and its clusters (best first), plus the landing choice for each situation; its
// writer and its reader.
#pragma once

#include <autoland/core/candidate.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/site_list.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace autoland::io {

inline constexpr int kSitesFormatVersion = 1;

struct FrameCandidates {
  std::string frame_id;
  std::vector<Candidate> candidates;
};

struct SitesDocument {
  std::string method;
  std::string preset;
  std::string scene_id;
  std::string depth = "truth", pose = "truth";  // what the detector saw (--depth, --pose)
  ParamList params;
  double min_safe_score = 0.0;  // the method's own (Detector::minSafeScore)
  std::vector<FrameCandidates> frames;
  std::vector<std::string> site_frame_ids;  // frame_id of each site's frame (by Site::frame_index)
  const SiteList* sites = nullptr;
  std::vector<Cluster> clusters;
  std::optional<Cluster> low_battery;   // best cluster (meaningful with the emergency preset)
  std::optional<Cluster> lost_link;     // safe cluster closest to the remote station
  std::optional<Eigen::Vector3d> remote_station_W;
  std::size_t dropped_candidates = 0;
};

std::string sitesToJson(const SitesDocument& doc);

// One detector's sequence on one scene as sites.json holds it, built frame by frame: the candidates of
// each frame in order, the global site list, and at the end its clusters and the landing choices. What
// `autoland detect` and `autoland eval` both write.
class SequenceSites {
 public:
  SequenceSites(const Detector& detector, const std::string& preset, const std::string& scene_id,
                const std::string& depth = "truth", const std::string& pose = "truth");
  // The next frame's candidates (best first), and the sites it refused (DetectorOutput::refused: a terrain map's
  // resolved-unsafe sites, which take that verdict in the site list and leave its clusters).
  void add(const std::string& frame_id, std::vector<Candidate> candidates, const std::vector<Candidate>& refused = {});
  // The detector's parameters as they stand after the sequence (a detector may report state, such as
  // hinzmann's "degraded"), the clusters, the low-battery choice and, with a remote station, the lost-link
  // choice among clusters scoring at least the detector's minimum safe score. The document refers to this
  // object's site list.
  const SitesDocument& finish(const std::optional<Eigen::Vector3d>& remote_station_W = std::nullopt);
  const SiteList& sites() const { return sites_; }
  // The detector's parameters after the sequence as another instance reported them (a merged evaluation,
  // whose detectors never ran): finish() writes these instead of asking the detector.
  void setReportedParams(ParamList params) { reported_params_ = std::move(params); }

 private:
  const Detector* detector_;
  std::optional<ParamList> reported_params_;
  SiteList sites_;
  SitesDocument doc_;
};

// What a reader gets back of a sites.json: the method, its parameters and the sequence's clusters and
// landing choices (the per-frame candidates and the site list are left in the file).
struct SitesFile {
  struct Site {
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    double score = 0.0;
    int members = 0;
    // What the sensor could tell (absent: exact depth or unknown noise): 0, 0 and resolved.
    double sigma_height_m = 0.0;
    double sigma_flatness_m = 0.0;
    bool resolved = true;
  };
  int version = 0;
  std::string method, preset, scene;
  std::string depth = "truth", pose = "truth";  // absent in files before dataset version 2: truth
  ParamList params;
  std::optional<double> min_safe_score;  // absent in files written before it was added
  std::vector<Site> clusters;             // best first
  std::optional<Site> low_battery;
  std::optional<Site> lost_link;
};
// Refuses a foreign format or a newer version, and malformed entries, with one IoError naming the file.
SitesFile readSitesFile(const std::filesystem::path& path);

}  // namespace autoland::io
