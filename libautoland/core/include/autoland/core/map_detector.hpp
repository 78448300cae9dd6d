// The terrain-map detector, registered as "mittal+map" (docs/detector.md, "Sites on the terrain map"): every frame
// is fused into a TerrainMap (its pixels' sigma from the frame's depth sigma map), and the frame's candidates are the
// map's best sites after it (TerrainSiteFinder), each with its state. A resolved-safe site scores 0.5 + score / 2,
// an unresolved one score / 2: the method's minimum safe score, 0.5, is the line between them, so that the lost-link
// choice takes only what the map resolves safe. The paper's presets (sim, real, emergency, stereo) set the weights
// c1..c4 and the site list as they do for mittal.
// The window follows the view: it is centred on the median ground point of the frame when that lies more than a
// quarter of the window from its centre. A camera that moves more than max_jump_m between two frames (a
// relocalisation, a new survey position) resets the map, so that no surface is smeared across the jump.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/detector.hpp>
#include <autoland/core/site_list.hpp>
#include <autoland/core/terrain_map.hpp>
#include <autoland/core/terrain_sites.hpp>

#include <memory>
#include <string>

namespace autoland {

struct MapDetectorParams {
  TerrainMapParams map;
  TerrainSiteParams sites;
  SiteListParams site_list;
  double max_jump_m = 5.0;  // a camera move larger than this between frames resets the map

  // The weights and site list of a mittal preset ("" = sim); std::invalid_argument on an unknown one.
  static MapDetectorParams preset(const std::string& name);
  static const ParamTable<MapDetectorParams>& table();
  void validate() const;  // std::invalid_argument naming the member
};

std::unique_ptr<Detector> makeMapDetector(const DetectorConfig& config);
DetectorInfo mapDetectorInfo();

}  // namespace autoland
