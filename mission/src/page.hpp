// The mission's page and pictures (page.cpp): mission.html, path.png and exploration.png, and what they need of a
// flown strategy. Internal to autoland::mission.
#pragma once

#include <autoland/mission/mission.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace autoland::mission {

struct World;

// The scene's top view: a class-coloured map (BGR) with its georeference.
struct TopView {
  cv::Mat bgr;
  double x0 = 0, y0 = 0, px_per_m = 4;  // world (x0, y0) is pixel (0, rows - 1) corner; y up in the picture
  cv::Point pixel(const Eigen::Vector3d& p) const {
    return {static_cast<int>((p.x() - x0) * px_per_m), bgr.rows - 1 - static_cast<int>((p.y() - y0) * px_per_m)};
  }
};

struct FlownStrategy {
  StrategyResult result;
  std::vector<Eigen::Vector3d> path;      // positions at every frame, then the landing
  std::vector<Eigen::Vector3d> clusters;  // best first
  std::vector<bool> cluster_safe;         // judged against the truth (the page's marks)
  std::size_t landing_states = 0;         // the last this-many path points are the landing
};

// The box's top view at 4 px per m: each column's top surface coloured by its class, shaded by its slope.
TopView topView(const World& w);
// path.png: the path over the class map, start, clusters, touchdown.
cv::Mat pathPicture(const TopView& view, const FlownStrategy& s);
// mission.html beside the strategies' files: a table, u(t) of every strategy in one SVG, the paths.
void writeMissionPage(const std::vector<FlownStrategy>& flown, const TopView& view, const Eigen::AlignedBox3d& box,
                      const MissionJob& job, const std::string& scene_id, const std::filesystem::path& path);
// exploration.png: u(t) of every strategy.
cv::Mat explorationPlot(const std::vector<FlownStrategy>& flown);

}  // namespace autoland::mission
