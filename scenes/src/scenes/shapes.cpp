// The scene generator's shapes and draws (shapes.hpp).
#include "shapes.hpp"

#include <cmath>
#include <cstring>

namespace autoland::scenes::gen {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

Isometry3d pose(const Vector3d& t, double yaw, double roll, double pitch) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

Vector3d draw3(Rng& rng, Range x, Range y, Range z) {
  const double vz = rng.uniform(z.lo, z.hi), vy = rng.uniform(y.lo, y.hi), vx = rng.uniform(x.lo, x.hi);
  return {vx, vy, vz};
}
Vector2d draw2(Rng& rng, Range x, Range y, DrawOrder order) {
  if (order == DrawOrder::kInOrder) {
    const double vx = rng.uniform(x.lo, x.hi), vy = rng.uniform(y.lo, y.hi);
    return {vx, vy};
  }
  const double vy = rng.uniform(y.lo, y.hi), vx = rng.uniform(x.lo, x.hi);
  return {vx, vy};
}

double rockSize(Rng& rng, double lo, double hi) {
  const double a = 1.0 - 2.5;
  const double u = rng.uniform(0.0, 1.0);
  return std::pow(std::pow(lo, a) + u * (std::pow(hi, a) - std::pow(lo, a)), 1.0 / a);
}

TriMesh rockChunk(Rng& rng, double size, int points) {
  const double az = rng.uniform(0.3, 0.8), ay = rng.uniform(0.5, 1.0), ax = rng.uniform(0.7, 1.0);  // as draw3
  const Vector3d axes(0.5 * size * ax, 0.5 * size * ay, 0.5 * size * az);
  std::vector<Vector3d> pts;
  for (int i = 0; i < points; ++i) {
    Vector3d d = draw3(rng, {-1, 1}, {-1, 1}, {-1, 1});
    if (d.norm() < 1e-3) d = Vector3d::UnitX();
    d.normalize();
    pts.push_back(d.cwiseProduct(axes) * rng.uniform(0.75, 1.0));
  }
  return convexHull(pts);
}

std::uint64_t seedFrom(std::initializer_list<double> values) {
  std::uint64_t h = 0x243F6A8885A308D3ull;
  for (const double v : values) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    h = Rng(h ^ bits).next();
  }
  return h;
}

TriMesh foliage(const TriMesh& hull, std::uint64_t seed, double spacing_m) {
  Rng rng(seed);
  TriMesh out;
  for (const auto& t : hull.triangles) {
    const Vector3d a = hull.vertices[t[0]], b = hull.vertices[t[1]], c = hull.vertices[t[2]];
    const Vector3d n = (b - a).cross(c - a);
    const double area = 0.5 * n.norm();
    if (area < 1e-9 || n.z() < 0.3 * n.norm()) continue;  // sides steeper than 72 deg and the underside
    const double expected = area / (spacing_m * spacing_m);
    const int k = static_cast<int>(expected) + (rng.uniform(0, 1) < expected - std::floor(expected) ? 1 : 0);
    for (int i = 0; i < k; ++i) {
      double u = rng.uniform(0, 1), v = rng.uniform(0, 1);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const double r = rng.uniform(0.2, 0.4);
      const Vector3d at = a + u * (b - a) + v * (c - a) + n.normalized() * r * rng.uniform(0.0, 0.7);
      const double yaw = rng.uniform(0, 2 * M_PI), roll = rng.uniform(0, 2 * M_PI), pitch = rng.uniform(0, 2 * M_PI);
      out.append(rockChunk(rng, 2 * r, 10).transformed(pose(at, yaw, roll, pitch)));
    }
  }
  return out;
}

}  // namespace autoland::scenes::gen
