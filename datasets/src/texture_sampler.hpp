// Image textures of imported sites, sampled for the Embree renderer: a mipmap pyramid per texture (OpenCV's
// pyrDown) and trilinear filtering to the pixel's footprint, in linear light, so that a textured surface is
// band-limited as the procedural looks are (no aliasing between a stereo pair's views).
#pragma once

#include <autoland/scenes/scene.hpp>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace autoland::datasets {

class TextureSampler {
 public:
  TextureSampler() = default;
  // The scene's textures and, per triangle, its texture (from its object) and texel density; empty when the scene
  // has no textured object.
  explicit TextureSampler(const scenes::Scene& scene);
  bool empty() const { return textures_.empty(); }
  // The triangle's texture, or -1 (then the class's procedural look applies).
  int textureOf(std::uint32_t triangle) const { return triangle_texture_.empty() ? -1 : triangle_texture_[triangle]; }
  // Linear RGB at the hit (barycentric b1, b2 as Embree's u, v) filtered to footprint_m (the pixel's side on the
  // surface). Only for a triangle whose textureOf() >= 0.
  Eigen::Vector3f linearRgb(std::uint32_t triangle, float b1, float b2, float footprint_m) const;
  // Whether the triangle's texture takes the class's grain below its texel (SceneTexture::detail), and the texel's side
  // on the surface (metres).
  bool detail(std::uint32_t triangle) const { return detail_[static_cast<std::size_t>(triangle_texture_[triangle])] != 0; }
  float texelM(std::uint32_t triangle) const { return texels_per_m_[triangle] > 0.0f ? 1.0f / texels_per_m_[triangle] : 0.0f; }

 private:
  struct Pyramid {
    std::vector<cv::Mat> levels;  // CV_8UC3 BGR (sRGB), level 0 the image
  };
  Eigen::Vector3f bilinear(const cv::Mat& level, float u, float v) const;
  std::vector<Pyramid> textures_;
  std::vector<unsigned char> detail_;
  std::vector<int> triangle_texture_;
  std::vector<std::array<Eigen::Vector2f, 3>> triangle_uv_;
  std::vector<float> texels_per_m_;  // at level 0: sqrt(texel area / surface area)
  std::array<float, 256> to_linear_{};
};

}  // namespace autoland::datasets
