// The CI regression on scored sites: a golden file holds the clusters (centroid, score) of chosen
// detectors on a small seeded dataset; compareSites() says, in readable lines, which sites moved, changed
// score, appeared or disappeared beyond the tolerances.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace autoland::eval {

struct ScoredSite {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double score = 0.0;
  int members = 0;
};

// The clusters of one method on one scene (best first), and the method's acceptance threshold (0 when
// its params have none): a site within the score tolerance of the threshold may come and go.
struct SiteSet {
  std::string method, scene;
  double threshold = 0.0;
  std::vector<ScoredSite> sites;
};

struct RegressTolerance {
  double position_m = 0.10;  // a matched site moved further than this
  double score = 0.02;       // a matched site's score changed more than this
  double match_m = 1.0;      // sites further apart than this are different sites
};

// A sites.json of `autoland detect` or `autoland eval` (its clusters). Throws IoError naming the file.
SiteSet readSitesJson(const std::filesystem::path& sites_json);

// The golden file (format "autoland-golden-sites", version 1): the sets and the tolerances it was made
// with. Throws IoError naming the file.
struct Golden {
  RegressTolerance tolerance;
  std::vector<SiteSet> sets;
};
Golden readGolden(const std::filesystem::path& path);
void writeGolden(const Golden& golden, const std::filesystem::path& path);

struct RegressReport {
  int differences = 0;
  std::vector<std::string> lines;  // a heading per set, then one line per difference (or note)
  bool pass() const { return differences == 0; }
};
// Every golden set must have a current set of the same method and scene and the other way round; within
// a set, sites are paired greedily (golden best first, nearest current site within match_m). Two sets of
// the same method and scene on one side are refused (std::invalid_argument).
RegressReport compareSites(const std::vector<SiteSet>& golden, const std::vector<SiteSet>& current,
                           const RegressTolerance& tolerance);

}  // namespace autoland::eval
