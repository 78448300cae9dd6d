// Ground-truth landability from a scene's exact geometry (the evaluation toolkit's first part): the top
// surface on a fine grid, and for each cell whether a UAV of radius R (plus a margin) can land there.
// A cell is landable when, over the footprint disk: every cell has a surface (no hole), the least-squares
// plane is at most max_slope_deg steep, no cell deviates from it by more than roughness_m (no step, no
// drop, no edge), no cell is Trees, Flora or Sky; and no cell of the ring around the footprint rises more
// than clearance_m above the plane (no obstacle). Landable cells on Rocks or Houses are mission-relevant
// (a bioradar can look into the debris there).
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/camera.hpp>
#include <autoland/scenes/scene.hpp>

#include <Eigen/Geometry>

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace autoland::datasets {
class EmbreeRenderer;
}

namespace autoland::eval {

struct TruthParams {
  double cell_m = 0.05;          // grid spacing
  double uav_radius_m = 0.26;    // R
  double margin_m = 0.05;        // added to R for the footprint
  double max_slope_deg = 15.0;   // steepest plane
  double roughness_m = 0.05;     // largest deviation from the plane inside the footprint
  double ring_m = 0.30;          // width of the obstacle ring around the footprint
  double clearance_m = 0.50;     // an obstacle rises more than this above the plane
  static const ParamTable<TruthParams>& table();
  void validate() const;         // throws std::invalid_argument naming the member
};

struct LandabilityMap {
  double x0 = 0, y0 = 0, cell = 0.05;  // world position of cell (0, 0)'s centre; row = y, column = x
  cv::Mat height;    // CV_32FC1 top-surface height, NaN where nothing is hit
  cv::Mat semantic;  // CV_8UC1 class of the top surface, 255 where nothing is hit
  cv::Mat landable;  // CV_8UC1, 255 = landable
  cv::Mat mission;   // CV_8UC1, 255 = landable on Rocks or Houses
  TruthParams params;
  int border = 0;    // cells along each edge that are not judged (closer than footprint + ring to it)
  bool cellOf(double x, double y, int* col, int* row) const;
  bool landableAt(double x, double y) const;
  // Inside the judged part of the grid (the truth says landable or not there); the border is not.
  bool judgedCell(int col, int row) const {
    return col >= border && row >= border && col < landable.cols - border && row < landable.rows - border;
  }
};

// The top surface under (x, y): its height and class; false where there is none. Called from several
// threads at once.
using SurfaceProbe = std::function<bool(double x_m, double y_m, double* z_m, std::uint8_t* class_id)>;
// The class a probe reports for a surface that was not measured: a survey's cells filled in from their neighbours
// (objects of kind "survey_filled", scenes::surveyScene). The rule never finds such a cell landable (kUnmeasured).
inline constexpr std::uint8_t kUnmeasuredClass = 254;
// The probe of a scene's exact mesh through its renderer (which must outlive it): kUnmeasuredClass on the objects of
// kind "survey_filled".
SurfaceProbe sceneProbe(const datasets::EmbreeRenderer& renderer, const scenes::Scene& scene);

// Over `region` (x-y); cells closer than footprint + ring to the region's edge are not judged (not
// landable). Parallel over rows (TBB).
LandabilityMap computeLandability(const SurfaceProbe& probe, const cv::Rect2d& region, const TruthParams& params);
// The same over a scene's exact mesh (Embree), over its bounds or `region` when given.
LandabilityMap computeLandability(const scenes::Scene& scene, const TruthParams& params,
                                  const cv::Rect2d& region = cv::Rect2d());

// Why a cell is not landable, in the order the rule tests it: no surface under part of the footprint (an edge or a
// hole), vegetation in it (trees, flora), the plane too steep, a step (neighbouring cells parting by more than twice
// roughness_m) or roughness (the plane's deviation above roughness_m without one), an obstacle in the ring. kNotJudged:
// outside the judged part of the map.
enum class Unlandable { kNone, kNoSurface, kVegetation, kSlope, kStep, kRoughness, kObstacle, kNotJudged, kUnmeasured };
std::string unlandableName(Unlandable u);  // "landable", "no surface", "vegetation", "slope", "step", ..., "unmeasured"
// The reason at (x, y), by the rule computeLandability applied to the map's cell there.
Unlandable unlandableAt(const LandabilityMap& map, double x, double y);

// The ground-truth landable mask of one frame (CV_8UC1, 255 = landable): a valid pixel is landable when its
// back-projected point lies on the map's top surface (within surface_tolerance_m) in a landable cell.
// Invalid pixels and pixels outside the map are 0. `judged`, when given, receives the pixels the truth
// speaks for (CV_8UC1, 255): valid depth whose point falls on a judged map cell that has a surface.
cv::Mat frameMask(const LandabilityMap& map, const cv::Mat& depth_m, const PinholeCamera& camera,
                  const Eigen::Isometry3d& T_W_C, double surface_tolerance_m = 0.10, cv::Mat* judged = nullptr);

// truth.json (georeference, parameters, counts), landable.png (mask), landability.png (a picture:
// landable green, mission-relevant cyan, not landable in the class colours, darker), height.exr.
// mission.png and semantic.png (uint8 per cell) beside them, so that readLandability() gets the map back.
void writeLandability(const LandabilityMap& map, const std::filesystem::path& dir);
// The map writeLandability() wrote (truth.json's format and version checked; IoError naming the file).
LandabilityMap readLandability(const std::filesystem::path& dir);

// A scene's ground truth computed once and shared: kept in <cache_dir>/<key> with the key made of the mesh
// file's SHA-256 and the parameters, so that every shard of an evaluation (and every later evaluation of
// the same scene) reads the same map. Shards that start together take a lock on <key>.lock: one computes,
// the others wait, then read; the map appears by one rename of a finished directory, never half written.
// The map returned is the one read back from the cache, whoever computed it.
struct CachedTruth {
  LandabilityMap map;
  std::string key;
  std::filesystem::path dir;
  bool computed = false;  // this call computed the map (false: it was in the cache)
};
std::string truthCacheKey(const std::filesystem::path& scene_ply, const TruthParams& params);
// key: truthCacheKey(scene_ply, params) when the caller has it already (it hashes the whole mesh file);
// empty: computed here.
CachedTruth cachedLandability(const std::filesystem::path& scene_ply, const TruthParams& params,
                              const std::filesystem::path& cache_dir, const std::string& key = std::string());

}  // namespace autoland::eval
