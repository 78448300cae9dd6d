#include <autoland/core/map_detector.hpp>
#include <autoland/core/mittal_detector.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace autoland {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

class MapDetector final : public Detector {
 public:
  explicit MapDetector(const MapDetectorParams& p)
      : params_(p), map_(p.map), finder_(p.sites, p.map.cell_m), jumps_(p.max_jump_m, "mittal+map") {}
  std::string name() const override { return "mittal+map"; }
  ParamList params() const override {
    ParamList out = listParams(params_, MapDetectorParams::table());
    out.emplace_back("map_resets", jumps_.resets());  // reported state: resets for a jump over the sequence
    return out;
  }
  SiteListParams siteListParams() const override { return params_.site_list; }
  double uavRadius() const override { return params_.sites.radius_m - 0.05; }
  double minSafeScore() const override { return kTerrainSafeScore; }
  bool keepsSequenceState() const override { return true; }
  void reset() override {
    map_.clear();
    jumps_.reset();
  }

 protected:
  DetectorOutput run(const DetectorFrame& frame) override {
    const Eigen::Vector3d t = frame.T_W_C.translation();
    if (!t.allFinite()) throw std::invalid_argument("mittal+map: the pose is not finite");
    map_.checkFrame(frame.depth_m, frame.camera, frame.T_W_C, frame.depth_sigma_m);  // refused before anything changes
    if (jumps_.jumped(t)) map_.clear();  // a relocalisation: start over, never smear
    finder_.setDepthOutliers(frame.depth_outliers);
    const auto t0 = std::chrono::steady_clock::now();
    map_.follow(frame.depth_m, frame.camera, frame.T_W_C);
    map_.fuse(frame.depth_m, frame.camera, frame.T_W_C, frame.depth_sigma_m);
    DetectorOutput out;
    out.stage_ms.emplace_back("fuse", msSince(t0));
    const auto t1 = std::chrono::steady_clock::now();
    finder_.find(map_, t, sites_, nullptr, &unsafe_);
    out.stage_ms.emplace_back("sites", msSince(t1));
    const Eigen::Isometry3d T_C_W = frame.T_W_C.inverse();
    terrainSiteCandidates(sites_, frame.camera, T_C_W, out.candidates);
    terrainSiteCandidates(unsafe_, frame.camera, T_C_W, out.refused);
    return out;
  }

 private:
  MapDetectorParams params_;
  TerrainMap map_;
  TerrainSiteFinder finder_;
  std::vector<TerrainSite> sites_, unsafe_;
  MapJumpGuard jumps_;
};

}  // namespace

MapDetectorParams MapDetectorParams::preset(const std::string& name) {
  const MittalParams m = MittalParams::preset(name.empty() ? "sim" : name);
  MapDetectorParams p;
  p.sites.c1 = m.c1;
  p.sites.c2 = m.c2;
  p.sites.c3 = m.c3;
  p.sites.c4 = m.c4;
  p.site_list = m.sites;
  return p;
}

const ParamTable<MapDetectorParams>& MapDetectorParams::table() {
  using P = MapDetectorParams;
  static const ParamTable<P> t = [] {
    ParamTable<P> t = {
        {"map_cell_m", "m", 0.005, 5, "the terrain map's cell", [](P& p) -> ParamRef { return &p.map.cell_m; }},
        {"map_cells", "", 2, 4096, "the window's side in cells", [](P& p) -> ParamRef { return &p.map.cells; }},
        {"map_gate_sigma", "", 1e-3, 100, "a pixel further than this many sigma from the estimate is an outlier",
         [](P& p) -> ParamRef { return &p.map.gate_sigma; }},
        {"map_replace_after", "", 1, 1000, "frames in a row that restart a cell at a higher surface",
         [](P& p) -> ParamRef { return &p.map.replace_after; }},
        {"map_min_sigma_m", "m", 1e-5, 10, "the floor of a pixel's depth sigma", [](P& p) -> ParamRef { return &p.map.min_sigma_m; }},
        {"map_max_range_m", "m", 0.1, 1e4, "pixels beyond are not fused", [](P& p) -> ParamRef { return &p.map.max_range_m; }},
        {"map_pixels_per_look", "", 1, 1e6, "pixels of a frame whose errors are one", [](P& p) -> ParamRef { return &p.map.pixels_per_look; }},
        {"map_pose_sigma_m", "m", 0, 100, "the pose's height error within a look", [](P& p) -> ParamRef { return &p.map.pose_sigma_m; }},
        {"max_jump_m", "m", 1e-3, 1e6, "a camera move larger than this between frames resets the map",
         [](P& p) -> ParamRef { return &p.max_jump_m; }},
    };
    appendParams<P, TerrainSiteParams>(t, TerrainSiteParams::table(), [](P& p) -> TerrainSiteParams& { return p.sites; });
    appendParams<P, SiteListParams>(t, SiteListParams::table(), [](P& p) -> SiteListParams& { return p.site_list; });
    return t;
  }();
  return t;
}

void MapDetectorParams::validate() const {
  checkParams(*this, table(), "mittal+map");
  map.validate();
  sites.validate();
  site_list.validate();
}

std::unique_ptr<Detector> makeMapDetector(const DetectorConfig& config) {
  MapDetectorParams p = MapDetectorParams::preset(config.preset);
  for (const auto& [key, value] : config.overrides) setParam(p, MapDetectorParams::table(), key, value, "mittal+map");
  p.validate();
  return std::make_unique<MapDetector>(p);
}

DetectorInfo mapDetectorInfo() {
  DetectorInfo i;
  i.name = "mittal+map";
  i.description = "the paper's costs on a terrain map fused over the sequence: sites resolved-safe, unresolved or resolved-unsafe";
  i.presets = {"sim", "real", "emergency", "stereo"};
  i.emergency_preset = "emergency";
  i.tuning_grid = {{"site_sigmas", {2.0, 3.0}}, {"map_pixels_per_look", {9.0, 25.0}}};
  i.colour_rgb = {0, 160, 255};
  i.colour_hex = "#0070c0";
  i.params = paramDocs(MapDetectorParams::preset("sim"), MapDetectorParams::table());
  i.factory = makeMapDetector;
  return i;
}

}  // namespace autoland
