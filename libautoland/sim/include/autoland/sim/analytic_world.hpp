// Analytic worlds: a few exact primitives (ground plane, convex polytopes, vertical cylinders, spheres)
// ray cast per pixel, so that a depth map, its normals and its classes are known exactly. Used by the
// tests as ground truth and by `autoland dataset analytic` to make small depth sequences that anyone can
// reproduce. Deterministic: the same name and seed give the same world, bit for bit (own PRNG).
// Thread-safe for concurrent render() calls on a const world.
#pragma once

#include <autoland/base/rng.hpp>
#include <autoland/core/camera.hpp>
#include <autoland/core/classes.hpp>
#include <autoland/core/frame_images.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace autoland::sim {

struct Plane {
  Eigen::Vector3d n;  // outward unit normal
  double d;           // inside: n . x <= d
};

struct Primitive {
  enum class Kind { kGround, kPolytope, kCylinder, kSphere };
  Kind kind = Kind::kGround;
  std::vector<Plane> planes;  // kPolytope: the bounding half-spaces
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // kSphere centre; kCylinder axis foot (x, y, z0)
  double radius = 0.0;        // kSphere, kCylinder
  double height = 0.0;        // kCylinder: from center.z up; kGround: the plane's z
  std::uint8_t class_id = 0;
  int instance = 0;
  Eigen::Vector3d bound_center = Eigen::Vector3d::Zero();  // bounding sphere (not for kGround)
  double bound_radius = 0.0;
};

class AnalyticWorld {
 public:
  void addGround(double z_m, SemanticClass cls);
  // Axis-aligned box.
  void addBox(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W, SemanticClass cls);
  // A box of the given size centred at center_W and rotated by R_W_B.
  void addOrientedBox(const Eigen::Vector3d& center_W, const Eigen::Vector3d& size_m,
                      const Eigen::Matrix3d& R_W_B, SemanticClass cls);
  // A wedge whose top is a plane rising along +x at angle_rad from z = base_z_m at x = x0_m, over
  // [x0_m, x0_m + length_m] x [y0_m, y0_m + width_m]; its high end is a vertical face.
  void addRamp(double x0_m, double y0_m, double length_m, double width_m, double base_z_m,
               double angle_rad, SemanticClass cls);
  void addCylinder(const Eigen::Vector3d& foot_W, double radius_m, double height_m,
                   SemanticClass cls);
  void addSphere(const Eigen::Vector3d& center_W, double radius_m, SemanticClass cls);

  const std::vector<Primitive>& primitives() const { return primitives_; }

  // Nearest hit along the ray o + t d (t > 0); returns false on a miss.
  bool castRay(const Eigen::Vector3d& o_W, const Eigen::Vector3d& d_W, double* t,
               Eigen::Vector3d* n_W, const Primitive** hit) const;

  // Depth, normals, classes and instances (no RGB: shadeView() makes a picture of them).
  FrameImages render(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C) const;

  // Named worlds: "ground", "flat-roof" (a 10 m x 10 m roof 6 m high among rubble), "ramps" (10, 14, 16
  // and 25 degree ramps), "pole" (0.1 m radius, 8 m high), "mixed" (all of them). Throws
  // std::invalid_argument on an unknown name.
  static AnalyticWorld named(const std::string& name, std::uint64_t seed);
  static std::vector<std::string> names();

 private:
  void push(Primitive p);
  std::vector<Primitive> primitives_;
  int next_instance_ = 1;
};

// One view of an analytic sequence, in the conventions' sweep terms.
struct ViewSpec {
  int position = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double height_m = 10.0;  // camera height above the terrain (z = 0)
  double tilt_deg = 0.0;
  double pan_deg = 0.0;
};

// The flight of a named world's sequence: "mixed" flies a line over every object at 12 m with nadir
// and tilted views; the others look at their object from a few heights. Throws on an unknown name.
std::vector<ViewSpec> namedSequence(const std::string& world_name);

// Ramp geometry of the "ramps" world, for tests: angles and the centre of each ramp's top face.
struct RampInfo {
  double angle_deg;
  Eigen::Vector3d top_center_W;
};
std::vector<RampInfo> rampsOfRampsWorld();

// Shaded colour picture of a rendered view (class palette, sun shading, sky colour), RGB order.
cv::Mat shadeView(const FrameImages& view, const Eigen::Matrix3d& R_W_C);

}  // namespace autoland::sim
