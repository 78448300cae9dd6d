// Rendering one view of a scene: RGB, planar depth, camera-frame normals, classes and instances.
// Two backends behind one interface: Embree ray tracing (the reference, with shadows and textures) and
// OpenGL rasterisation through EGL (headless; Mesa's llvmpipe without a GPU).
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/frame_images.hpp>
#include <autoland/scenes/scene.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace autoland::datasets {

// Surface look per instance: the class's albedo and a procedural multi-scale texture, filtered to the
// pixel's footprint (no aliasing, so that a stereo pair matches as on a real camera). Rubble, rock and
// soil are strongly textured; asphalt, paint, metal and intact flat or pitched roofs weakly (docs/stereo.md).
// An object with an image texture (Scene::textures: an imported site's photographs or survey colours) shows its
// texture instead, filtered to the footprint too (mipmaps, trilinear), its colour scaled so that a sunlit horizontal
// surface shows the image's own colour (Embree only; the EGL backend shades by class).
enum class Material : std::uint8_t { kSoil, kGrass, kAsphalt, kConcrete, kRock, kFoliage, kBark, kMetal, kPaint, kRoof, kRubble };
Material materialFor(std::uint8_t class_id, const std::string& kind);
// One material per instance id of a scene, from its recipe's object kinds (soil where none is listed).
std::vector<Material> sceneMaterials(const scenes::Scene& scene, const scenes::SceneRecipe& recipe);

struct LightSettings {
  double sun_azimuth_deg = 135.0;   // from +x toward +y
  double sun_elevation_deg = 55.0;  // above the horizon
  bool shadows = true;              // hard shadows by shadow rays (Embree)
  // > 0: the shadows looked up in a map along the sun with cells of this size (m) instead of traced: the same away from
  // shadow edges, within a cell of them either side (Embree; docs/performance.md has what it saves). 0: traced.
  double shadow_map_cell_m = 0.0;
};

class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  virtual std::string backend() const = 0;
  // Thread-safe: several views may render at once.
  virtual void render(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, FrameImages& out) const = 0;
};

// Embree 3. The scene is built once; settings are pinned (ISA, build quality) so that the same machine
// gives the same pixels. Thread-safe render().
class EmbreeRenderer final : public FrameRenderer {
 public:
  // isa: "auto" (the widest of avx512, avx2 and sse4.2 that the CPU has, chosen once and recorded) or an Embree ISA
  // name. materials: one per instance id (index = instance), or empty for class defaults.
  EmbreeRenderer(const scenes::Scene& scene, std::vector<Material> materials, const LightSettings& light,
                 const std::string& isa = "auto");
  ~EmbreeRenderer() override;
  EmbreeRenderer(const EmbreeRenderer&) = delete;
  EmbreeRenderer& operator=(const EmbreeRenderer&) = delete;

  std::string backend() const override { return "embree"; }
  void render(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, FrameImages& out) const override;

  std::string isa() const { return isa_; }
  std::string buildQuality() const { return "high"; }
  std::string embreeVersion() const;

  // Height of the bare terrain (class Terrain only) under (x, y); NaN where there is none.
  double terrainHeight(double x, double y) const;
  // The highest surface under (x, y) (any class): its height and unit normal, its class and instance; false where there
  // is none.
  bool surfaceBelow(double x, double y, double* z_m, Eigen::Vector3d* normal_W, std::uint8_t* class_id = nullptr,
                    std::int32_t* instance = nullptr) const;
  // Stereo occlusion, exactly: CV_8UC1, 255 where the surface point that the view's depth shows is seen
  // from centre_W (the right camera's centre) with nothing in between, 0 where it is hidden or where
  // there is no depth.
  cv::Mat visibleFrom(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, const cv::Mat& depth_m,
                      const Eigen::Vector3d& centre_W) const;

  // True when no geometry lies within radius_m of p (checked along 26 directions).
  bool clearOfGeometry(const Eigen::Vector3d& p_W, double radius_m) const;

  // The planar depth that render() gives (the same rays, the same hits), alone: no shading, shadows, normals or
  // classes. For views that only a map sees (the mission's descent), at a fraction of render()'s cost.
  void renderDepth(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, cv::Mat& depth) const;

  // Primary-ray kernels for the benchmark: depth only, packets of 8 (renderDepth) or one ray at a time.
  std::size_t castPrimaryPackets(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, cv::Mat& depth) const;
  std::size_t castPrimarySingle(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, cv::Mat& depth) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string isa_;
};

// OpenGL ES 3 through EGL, headless: depth, normals, classes and a simply shaded RGB (no shadows, no
// texture). One GL context per renderer, driven by one thread of its own; render() may be called from
// any thread and serialises on it.
class EglRenderer final : public FrameRenderer {
 public:
  explicit EglRenderer(const scenes::Scene& scene, const LightSettings& light);
  ~EglRenderer() override;
  EglRenderer(const EglRenderer&) = delete;
  EglRenderer& operator=(const EglRenderer&) = delete;
  std::string backend() const override { return "egl"; }
  void render(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, FrameImages& out) const override;
  std::string glRenderer() const;

 private:
  void setUp(const scenes::Scene& scene, const LightSettings& light);
  void tearDown();
  void renderOnGlThread(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, FrameImages& out) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autoland::datasets
