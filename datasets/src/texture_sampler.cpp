#include "texture_sampler.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace autoland::datasets {

TextureSampler::TextureSampler(const scenes::Scene& scene) {
  if (scene.textures().empty() || scene.uv().empty()) return;
  for (std::size_t i = 0; i < to_linear_.size(); ++i) {
    const double c = static_cast<double>(i) / 255.0;
    to_linear_[i] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  for (const scenes::SceneTexture& t : scene.textures()) {
    Pyramid p;
    p.levels.push_back(t.image);
    while (p.levels.back().cols > 1 || p.levels.back().rows > 1) {
      cv::Mat next;
      cv::pyrDown(p.levels.back(), next, cv::Size((p.levels.back().cols + 1) / 2, (p.levels.back().rows + 1) / 2), cv::BORDER_REFLECT101);
      p.levels.push_back(next);
    }
    textures_.push_back(std::move(p));
    detail_.push_back(t.detail ? 1 : 0);
  }
  const std::size_t n = scene.triangleCount();
  triangle_texture_.assign(n, -1);
  triangle_uv_.resize(n);
  texels_per_m_.assign(n, 0.0f);
  const auto& verts = scene.vertices();
  const auto& uv = scene.uv();
  for (const scenes::SceneObject& o : scene.objects()) {
    if (o.texture < 0) continue;
    const cv::Mat& image = textures_[static_cast<std::size_t>(o.texture)].levels[0];
    for (std::size_t t = o.first_triangle; t < o.first_triangle + o.triangle_count; ++t) {
      const auto& tri = scene.triangles()[t];
      triangle_texture_[t] = o.texture;
      for (int c = 0; c < 3; ++c) triangle_uv_[t][c] = uv[tri[c]];
      const Eigen::Vector3f e1 = verts[tri[1]] - verts[tri[0]], e2 = verts[tri[2]] - verts[tri[0]];
      const Eigen::Vector2f d1 = (uv[tri[1]] - uv[tri[0]]).cwiseProduct(Eigen::Vector2f(image.cols, image.rows));
      const Eigen::Vector2f d2 = (uv[tri[2]] - uv[tri[0]]).cwiseProduct(Eigen::Vector2f(image.cols, image.rows));
      const float area_m2 = 0.5f * e1.cross(e2).norm(), area_texels = 0.5f * std::fabs(d1.x() * d2.y() - d1.y() * d2.x());
      texels_per_m_[t] = area_m2 > 0.0f ? std::sqrt(area_texels / area_m2) : 0.0f;
    }
  }
}

Eigen::Vector3f TextureSampler::bilinear(const cv::Mat& level, float u, float v) const {
  // OpenGL's convention: v up from the image's lower edge; texel centres at half-integers; the texture repeats.
  const float x = u * static_cast<float>(level.cols) - 0.5f, y = (1.0f - v) * static_cast<float>(level.rows) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  const auto wrap = [](long i, int n) { return static_cast<int>(((i % n) + n) % n); };
  const int x0 = wrap(static_cast<long>(fx), level.cols), x1 = wrap(static_cast<long>(fx) + 1, level.cols);
  const int y0 = wrap(static_cast<long>(fy), level.rows), y1 = wrap(static_cast<long>(fy) + 1, level.rows);
  const auto texel = [&](int r, int c) {
    const cv::Vec3b& p = level.at<cv::Vec3b>(r, c);
    return Eigen::Vector3f(to_linear_[p[2]], to_linear_[p[1]], to_linear_[p[0]]);
  };
  const Eigen::Vector3f top = (1.0f - tx) * texel(y0, x0) + tx * texel(y0, x1);
  const Eigen::Vector3f bottom = (1.0f - tx) * texel(y1, x0) + tx * texel(y1, x1);
  return (1.0f - ty) * top + ty * bottom;
}

Eigen::Vector3f TextureSampler::linearRgb(std::uint32_t triangle, float b1, float b2, float footprint_m) const {
  const Pyramid& p = textures_[static_cast<std::size_t>(triangle_texture_[triangle])];
  const auto& uv = triangle_uv_[triangle];
  Eigen::Vector2f at = (1.0f - b1 - b2) * uv[0] + b1 * uv[1] + b2 * uv[2];
  // Far outside [0, 1] float loses the texel: wrap first (the texture repeats).
  at = at - at.array().floor().matrix();
  // The level whose texel is the footprint's size; a blend of the two around it.
  const float texels = std::max(1.0f, footprint_m * texels_per_m_[triangle]);
  const float lambda = std::min(static_cast<float>(p.levels.size() - 1), std::log2(texels));
  const int l0 = static_cast<int>(std::floor(lambda));
  const float f = lambda - static_cast<float>(l0);
  const Eigen::Vector3f c0 = bilinear(p.levels[static_cast<std::size_t>(l0)], at.x(), at.y());
  if (f <= 0.0f || l0 + 1 >= static_cast<int>(p.levels.size())) return c0;
  return (1.0f - f) * c0 + f * bilinear(p.levels[static_cast<std::size_t>(l0) + 1], at.x(), at.y());
}

}  // namespace autoland::datasets
