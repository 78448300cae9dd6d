// The CGAL parts of the generator, kept in one translation unit because CGAL's templates are heavy.
#include <autoland/scenes/trimesh.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Random.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace autoland::scenes {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

Mesh toCgal(const TriMesh& t) {
  Mesh m;
  std::vector<Mesh::Vertex_index> vi;
  vi.reserve(t.vertices.size());
  for (const auto& v : t.vertices) vi.push_back(m.add_vertex(Point(v.x(), v.y(), v.z())));
  for (const auto& f : t.triangles) m.add_face(vi[f[0]], vi[f[1]], vi[f[2]]);
  return m;
}

// CGAL's output order can follow memory addresses (containers of handles), so the same input may come
// out in another order within one process. Canonical order: vertices sorted by coordinates, each
// triangle rotated to start at its smallest index (orientation kept), triangles sorted.
TriMesh canonical(TriMesh t) {
  std::vector<int> order(t.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& p = t.vertices[a];
    const auto& q = t.vertices[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  });
  std::vector<int> rank(order.size());
  TriMesh out;
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = static_cast<int>(i);
    out.vertices.push_back(t.vertices[order[i]]);
  }
  for (const auto& f : t.triangles) {
    std::array<int, 3> r = {rank[f[0]], rank[f[1]], rank[f[2]]};
    const int m = static_cast<int>(std::min_element(r.begin(), r.end()) - r.begin());
    std::rotate(r.begin(), r.begin() + m, r.end());
    out.triangles.push_back(r);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

TriMesh fromCgal(const Mesh& m) {
  TriMesh t;
  std::map<Mesh::Vertex_index, int> index;
  for (Mesh::Vertex_index v : m.vertices()) {
    index[v] = static_cast<int>(t.vertices.size());
    const Point& p = m.point(v);
    t.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (Mesh::Face_index f : m.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k < 3) tri[k] = index[v];
      ++k;
    }
    if (k == 3) t.triangles.push_back(tri);
  }
  return canonical(std::move(t));
}

// CGAL draws from a process-wide default random generator inside some algorithms; reseeding it before
// each call makes every result depend on its input only, not on what ran before in the process.
void reseedCgal() { CGAL::get_default_random() = CGAL::Random(0); }

}  // namespace

TriMesh convexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return {};
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.x(), p.y(), p.z());
  Mesh hull;
  reseedCgal();
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  if (!CGAL::is_closed(hull) || hull.number_of_faces() < 4) return {};
  return fromCgal(hull);
}

bool booleanDifference(const TriMesh& a, const TriMesh& b, TriMesh& out) {
  Mesh ma = toCgal(a), mb = toCgal(b), result;
  bool ok = false;
  reseedCgal();
  try {
    ok = PMP::corefine_and_compute_difference(ma, mb, result);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) {
    out = TriMesh();
    return false;
  }
  out = fromCgal(result);
  return true;
}

MeshValidity checkMesh(const TriMesh& mesh) {
  MeshValidity v;
  const Mesh m = toCgal(mesh);
  v.closed = CGAL::is_closed(m);
  v.self_intersects = PMP::does_self_intersect(m);
  v.outward_oriented = v.closed && PMP::is_outward_oriented(m);
  for (Mesh::Face_index f : m.faces()) v.degenerate_faces += PMP::is_degenerate_triangle_face(f, m) ? 1 : 0;
  return v;
}

}  // namespace autoland::scenes
