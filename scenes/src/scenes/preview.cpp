// Pictures of a scene for people: a top-down class map and a shaded oblique overview.
#include <autoland/scenes/scene.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <numeric>

namespace autoland::scenes {

namespace {

// Painter's algorithm: triangles far from the viewer first. view maps world to (x right, y down, depth).
cv::Mat paint(const Scene& scene, const Eigen::Matrix3f& view, int size_px, bool shaded) {
  const auto& verts = scene.vertices();
  const auto& tris = scene.triangles();
  std::vector<Eigen::Vector3f> p(verts.size());
  Eigen::AlignedBox2f box;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    p[i] = view * verts[i];
    box.extend(p[i].head<2>());
  }
  const float span = std::max(box.sizes().x(), box.sizes().y());
  const float scale = span > 0 ? (size_px - 20) / span : 1.0f;
  const Eigen::Vector2f offset = box.min();
  std::vector<std::uint32_t> order(tris.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<float> depth(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) {
    depth[t] = std::max({p[tris[t][0]].z(), p[tris[t][1]].z(), p[tris[t][2]].z()});
  }
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return depth[a] > depth[b]; });
  cv::Mat img(size_px, size_px, CV_8UC3, cv::Scalar(235, 190, 135));  // sky (BGR)
  const Eigen::Vector3f sun = Eigen::Vector3f(0.4f, 0.3f, 0.87f).normalized();
  for (std::uint32_t t : order) {
    const auto& tri = tris[t];
    cv::Point pts[3];
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector2f q = (p[tri[c]].head<2>() - offset) * scale + Eigen::Vector2f(10, 10);
      pts[c] = cv::Point(static_cast<int>(q.x()), static_cast<int>(q.y()));
    }
    const std::uint8_t cls = scene.semantic()[t];
    const auto& colour = kClasses[cls < kClasses.size() ? cls : 0].color;
    Eigen::Vector3f n = (verts[tri[1]] - verts[tri[0]]).cross(verts[tri[2]] - verts[tri[0]]);
    const float len = n.norm();
    float shade = 1.0f;
    if (len > 0) {
      n /= len;
      shade = shaded ? 0.3f + 0.7f * std::max(0.0f, n.dot(sun)) : 0.75f + 0.25f * std::fabs(n.z());
    }
    cv::fillConvexPoly(img, pts, 3,
                       cv::Scalar(colour[2] * shade, colour[1] * shade, colour[0] * shade), cv::LINE_8);
  }
  return img;
}

}  // namespace

cv::Mat previewScene(const Scene& scene, int tile_px) {
  // Top-down: x east to the right, y north up; depth = -z (highest drawn last).
  Eigen::Matrix3f top;
  top << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  // Oblique: looking north-west and down 40 degrees, from the south-east.
  const float yaw = 3.14159265f * 0.75f, pitch = 3.14159265f * (40.0f / 180.0f);
  const Eigen::Vector3f fwd(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
  const Eigen::Vector3f right = fwd.cross(Eigen::Vector3f::UnitZ()).normalized();
  const Eigen::Vector3f down = fwd.cross(right);
  Eigen::Matrix3f oblique;
  oblique.row(0) = right;
  oblique.row(1) = down;
  oblique.row(2) = fwd;  // distance along the view: larger is farther, drawn first
  cv::Mat a = paint(scene, top, tile_px, false), b = paint(scene, oblique, tile_px, true);
  cv::Mat out;
  cv::hconcat(a, b, out);
  return out;
}

}  // namespace autoland::scenes
