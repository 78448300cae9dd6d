// Small triangle meshes for the scene generator: one object's triangles, built from primitives or by
// CGAL (convex hulls, booleans), then placed and appended to a Scene. Triangles are counter-clockwise
// seen from outside (outward normals). Plain value type.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace autoland::scenes {

struct TriMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  // Texture coordinates per vertex (OpenGL's convention: (0, 0) the image's lower-left corner, v up), or empty.
  std::vector<Eigen::Vector2d> uv;

  void append(const TriMesh& other);
  TriMesh transformed(const Eigen::Isometry3d& T) const;
  bool empty() const { return triangles.empty(); }
};

// Axis-aligned box of the given size centred at the origin (12 triangles, closed).
TriMesh makeBox(const Eigen::Vector3d& size_m);
// Box from min to max corner.
TriMesh makeBoxMinMax(const Eigen::Vector3d& min_m, const Eigen::Vector3d& max_m);
// Closed vertical cylinder (a prism of `sides` sides) from z = 0 to z = height_m.
TriMesh makeCylinder(double radius_m, double height_m, int sides);
// Closed cone from z = 0 (base radius) to the apex at z = height_m.
TriMesh makeCone(double radius_m, double height_m, int sides);
// Closed gable roof over [-lx/2, lx/2] x [-ly/2, ly/2] from z = 0 to the ridge (along x) at z = height_m.
TriMesh makeGableRoof(double lx_m, double ly_m, double height_m);
// Closed wedge over [0, length] x [-width/2, width/2]: its top rises along +x at angle_rad from z = 0.
TriMesh makeRamp(double length_m, double width_m, double angle_rad);
// An open height field over [x0, x0 + nx*cell] x [y0, y0 + ny*cell], z = height(x, y), facing up.
template <class HeightFn>
TriMesh makeHeightField(double x0, double y0, int nx, int ny, double cell_m, HeightFn height) {
  TriMesh m;
  m.vertices.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + i * cell_m, y = y0 + j * cell_m;
      m.vertices.emplace_back(x, y, height(x, y));
    }
  }
  m.triangles.reserve(static_cast<std::size_t>(nx) * ny * 2);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  }
  return m;
}

// CGAL: the convex hull of the points as a closed triangle mesh (empty for degenerate input).
TriMesh convexHull(const std::vector<Eigen::Vector3d>& points);
// CGAL Polygon Mesh Processing: a minus b by corefinement. Both must be closed and not self-intersecting.
// Returns false (and leaves out empty) when CGAL cannot compute it.
bool booleanDifference(const TriMesh& a, const TriMesh& b, TriMesh& out);

// Checks used by the tests (CGAL): closed, no self-intersection, outward oriented.
struct MeshValidity {
  bool closed = false;
  bool self_intersects = false;
  bool outward_oriented = false;
  int degenerate_faces = 0;
};
MeshValidity checkMesh(const TriMesh& mesh);

}  // namespace autoland::scenes
