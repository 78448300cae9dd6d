#include <autoland/scenes/trimesh.hpp>

#include <cmath>

namespace autoland::scenes {

void TriMesh::append(const TriMesh& other) {
  const int base = static_cast<int>(vertices.size());
  if (!uv.empty() || !other.uv.empty()) {  // a mesh without coordinates adds zeros
    uv.resize(vertices.size(), Eigen::Vector2d::Zero());
    if (other.uv.empty()) {
      uv.resize(vertices.size() + other.vertices.size(), Eigen::Vector2d::Zero());
    } else {
      uv.insert(uv.end(), other.uv.begin(), other.uv.end());
    }
  }
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriMesh TriMesh::transformed(const Eigen::Isometry3d& T) const {
  TriMesh out = *this;
  for (auto& v : out.vertices) v = T * v;
  // A rigid transform keeps the orientation; a reflection would flip it, so none is offered.
  return out;
}

TriMesh makeBoxMinMax(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  }
  // Quads as (a, b, c, d) counter-clockwise from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriMesh makeBox(const Eigen::Vector3d& size_m) { return makeBoxMinMax(-0.5 * size_m, 0.5 * size_m); }

namespace {

// A closed solid between a bottom ring at z0 and a top ring (or apex) at z1.
TriMesh makeRevolved(double r0, double r1, double height, int sides) {
  TriMesh m;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * M_PI * k / sides;
    m.vertices.emplace_back(r0 * std::cos(a), r0 * std::sin(a), 0.0);
  }
  const bool apex = r1 <= 0.0;
  if (apex) {
    m.vertices.emplace_back(0.0, 0.0, height);
  } else {
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * M_PI * k / sides;
      m.vertices.emplace_back(r1 * std::cos(a), r1 * std::sin(a), height);
    }
  }
  const int bottom_center = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, 0.0);
  for (int k = 0; k < sides; ++k) {
    const int k1 = (k + 1) % sides;
    m.triangles.push_back({bottom_center, k1, k});  // bottom faces down
    if (apex) {
      m.triangles.push_back({k, k1, sides});
    } else {
      m.triangles.push_back({k, k1, sides + k1});
      m.triangles.push_back({k, sides + k1, sides + k});
    }
  }
  if (!apex) {
    const int top_center = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0.0, 0.0, height);
    for (int k = 0; k < sides; ++k) m.triangles.push_back({top_center, sides + k, sides + (k + 1) % sides});
  }
  return m;
}

}  // namespace

TriMesh makeCylinder(double radius_m, double height_m, int sides) {
  return makeRevolved(radius_m, radius_m, height_m, sides);
}

TriMesh makeCone(double radius_m, double height_m, int sides) { return makeRevolved(radius_m, 0.0, height_m, sides); }

TriMesh makeGableRoof(double lx, double ly, double h) {
  TriMesh m;
  const double x = 0.5 * lx, y = 0.5 * ly;
  m.vertices = {{-x, -y, 0}, {x, -y, 0}, {x, y, 0}, {-x, y, 0}, {-x, 0, h}, {x, 0, h}};
  m.triangles = {{0, 2, 1}, {0, 3, 2},             // bottom
                 {0, 1, 5}, {0, 5, 4},             // south slope
                 {2, 3, 4}, {2, 4, 5},             // north slope
                 {0, 4, 3}, {1, 2, 5}};            // gables
  return m;
}

TriMesh makeRamp(double length, double width, double angle_rad) {
  TriMesh m;
  const double y = 0.5 * width, top = length * std::tan(angle_rad);
  m.vertices = {{0, -y, 0}, {length, -y, 0}, {length, y, 0}, {0, y, 0}, {length, -y, top}, {length, y, top}};
  m.triangles = {{0, 2, 1}, {0, 3, 2},  // bottom
                 {0, 4, 5}, {0, 5, 3},  // sloped top
                 {1, 2, 5}, {1, 5, 4},  // high end
                 {0, 1, 4}, {3, 5, 2}}; // sides
  return m;
}

}  // namespace autoland::scenes
