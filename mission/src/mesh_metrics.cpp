// Accuracy and completeness of the mission mesh against the exact scene: point-to-triangle distances by
// CGAL's AABB tree (exact closest points, not nearest vertices). Kept in its own file: CGAL's templates
// are heavy to compile.
#include "mesh.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <tbb/parallel_reduce.h>
#include <tbb/blocked_range.h>

#include <vector>

namespace autoland::mission {

namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 pt(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

// Shares of the points (every stride-th, at most max of them) within 0.1 and 0.2 m of the triangles.
std::pair<double, double> sharesWithin(const std::vector<Triangle>& tris, const std::vector<Eigen::Vector3f>& points,
                                       std::size_t max_queries, std::size_t* checked) {
  *checked = 0;
  if (tris.empty() || points.empty()) return {-1.0, -1.0};
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  const std::size_t stride = std::max<std::size_t>(1, (points.size() + max_queries - 1) / max_queries);
  const std::size_t n = (points.size() + stride - 1) / stride;
  struct Counts {
    std::size_t a = 0, b = 0;
  };
  const Counts c = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n), Counts(),
      [&](const tbb::blocked_range<std::size_t>& r, Counts acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const double d2 = tree.squared_distance(pt(points[i * stride]));
          acc.a += d2 <= 0.01;
          acc.b += d2 <= 0.04;
        }
        return acc;
      },
      [](Counts x, const Counts& y) {
        x.a += y.a;
        x.b += y.b;
        return x;
      });
  *checked = n;
  return {static_cast<double>(c.a) / n, static_cast<double>(c.b) / n};
}

std::vector<Triangle> triangles(const std::vector<Eigen::Vector3f>& v, const std::vector<std::array<std::uint32_t, 3>>& t) {
  std::vector<Triangle> out;
  out.reserve(t.size());
  for (const auto& f : t) {
    const Triangle tri(pt(v[f[0]]), pt(v[f[1]]), pt(v[f[2]]));
    if (!tri.is_degenerate()) out.push_back(tri);
  }
  return out;
}

}  // namespace

MeshQuality measureMesh(const ColouredMesh& mesh, const std::vector<Eigen::Vector3f>& truth_vertices,
                        const std::vector<std::array<std::uint32_t, 3>>& truth_triangles, const std::vector<Eigen::Vector3f>& seen,
                        std::size_t max_queries) {
  MeshQuality q;
  const std::vector<Triangle> truth = triangles(truth_vertices, truth_triangles);
  std::tie(q.accuracy_10, q.accuracy_20) = sharesWithin(truth, mesh.vertices, max_queries, &q.vertices_checked);
  std::vector<std::array<std::uint32_t, 3>> mt;
  mt.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    mt.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]), static_cast<std::uint32_t>(t[2])});
  }
  std::tie(q.completeness_10, q.completeness_20) = sharesWithin(triangles(mesh.vertices, mt), seen, max_queries, &q.samples_checked);
  return q;
}

}  // namespace autoland::mission
