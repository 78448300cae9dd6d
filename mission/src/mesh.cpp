#include "mesh.hpp"

#include <autoland/base/files.hpp>

#include <nlohmann/json.hpp>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace autoland::mission {

namespace o3 = open3d;

struct TsdfMesh::Impl {
  Impl(double voxel, double trunc, double max_depth)
      : volume(voxel, trunc, o3::pipelines::integration::TSDFVolumeColorType::RGB8), max_depth(max_depth) {}
  o3::pipelines::integration::ScalableTSDFVolume volume;
  double max_depth;
};

TsdfMesh::TsdfMesh(double voxel, double trunc, double max_depth) : impl_(std::make_unique<Impl>(voxel, trunc, max_depth)) {}
TsdfMesh::~TsdfMesh() = default;

void TsdfMesh::integrate(const cv::Mat& rgb, const cv::Mat& depth, const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C) {
  if (rgb.type() != CV_8UC3 || depth.type() != CV_32FC1 || rgb.size() != depth.size()) {
    throw std::invalid_argument("TSDF: an RGB (CV_8UC3) and a depth (CV_32FC1) image of one size");
  }
  o3::geometry::Image colour, d;
  colour.Prepare(rgb.cols, rgb.rows, 3, 1);
  d.Prepare(depth.cols, depth.rows, 1, 4);
  for (int r = 0; r < rgb.rows; ++r) {
    std::memcpy(colour.data_.data() + static_cast<std::size_t>(r) * rgb.cols * 3, rgb.ptr(r), static_cast<std::size_t>(rgb.cols) * 3);
    std::memcpy(d.data_.data() + static_cast<std::size_t>(r) * depth.cols * 4, depth.ptr(r), static_cast<std::size_t>(depth.cols) * 4);
  }
  auto rgbd = o3::geometry::RGBDImage::CreateFromColorAndDepth(colour, d, 1.0, impl_->max_depth, false);
  const o3::camera::PinholeCameraIntrinsic intrinsic(cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy);
  impl_->volume.Integrate(*rgbd, intrinsic, T_W_C.inverse().matrix());  // Open3D takes world to camera
}

ColouredMesh TsdfMesh::extract() const {
  auto m = impl_->volume.ExtractTriangleMesh();
  ColouredMesh out;
  out.vertices.reserve(m->vertices_.size());
  for (const auto& v : m->vertices_) out.vertices.push_back(v.cast<float>());
  for (const auto& c : m->vertex_colors_) out.colours.push_back(c.cast<float>());
  out.colours.resize(out.vertices.size(), Eigen::Vector3f::Constant(0.7f));
  for (const auto& t : m->triangles_) out.triangles.push_back(t);
  return out;
}

namespace {

unsigned char byteOf(float c) { return static_cast<unsigned char>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f); }

template <class T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

}  // namespace

void writeMeshPly(const ColouredMesh& m, const std::filesystem::path& path) {
  std::string s = "ply\nformat binary_little_endian 1.0\ncomment autoland mission mesh (TSDF, marching cubes), z up, metres\n";
  s += "element vertex " + std::to_string(m.vertices.size()) +
       "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n";
  s += "element face " + std::to_string(m.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  s.reserve(s.size() + m.vertices.size() * 15 + m.triangles.size() * 13);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) put(s, m.vertices[i][k]);
    for (int k = 0; k < 3; ++k) put(s, byteOf(m.colours[i][k]));
  }
  for (const auto& t : m.triangles) {
    put(s, static_cast<unsigned char>(3));
    for (int k = 0; k < 3; ++k) put(s, static_cast<std::int32_t>(t[k]));
  }
  writeFileAtomic(path, s);
}

void writeMeshGlb(const ColouredMesh& m, const std::filesystem::path& path) {
  // Binary buffer: positions (float VEC3, +Y up), colours (normalised ubyte VEC4), indices (uint32).
  std::string bin;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& v : m.vertices) {
    const Eigen::Vector3f g(v.x(), v.z(), -v.y());
    lo = lo.cwiseMin(g);
    hi = hi.cwiseMax(g);
    for (int k = 0; k < 3; ++k) put(bin, g[k]);
  }
  const std::size_t colour_offset = bin.size();
  for (const auto& c : m.colours) {
    for (int k = 0; k < 3; ++k) put(bin, byteOf(c[k]));
    put(bin, static_cast<unsigned char>(255));
  }
  const std::size_t index_offset = bin.size();
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) put(bin, static_cast<std::uint32_t>(t[k]));
  }
  while (bin.size() % 4) bin.push_back('\0');
  using json = nlohmann::ordered_json;
  const std::size_t nv = m.vertices.size();
  json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "autoland mission (TSDF mesh)"}};
  j["scene"] = 0;
  j["scenes"] = json::array({json{{"nodes", json::array({0})}}});
  j["nodes"] = json::array({json{{"mesh", 0}, {"name", "tsdf-mesh"}}});
  j["meshes"] = json::array({json{{"primitives", json::array({json{{"attributes", {{"POSITION", 0}, {"COLOR_0", 1}}}, {"indices", 2}, {"mode", 4}}})}}});
  j["buffers"] = json::array({json{{"byteLength", bin.size()}}});
  j["bufferViews"] = json::array({json{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", colour_offset}, {"target", 34962}},
                                  json{{"buffer", 0}, {"byteOffset", colour_offset}, {"byteLength", index_offset - colour_offset}, {"target", 34962}},
                                  json{{"buffer", 0}, {"byteOffset", index_offset}, {"byteLength", m.triangles.size() * 12}, {"target", 34963}}});
  json pos = {{"bufferView", 0}, {"componentType", 5126}, {"count", nv}, {"type", "VEC3"}};
  if (nv > 0) {
    pos["min"] = json::array({lo.x(), lo.y(), lo.z()});
    pos["max"] = json::array({hi.x(), hi.y(), hi.z()});
  }
  j["accessors"] = json::array({pos, json{{"bufferView", 1}, {"componentType", 5121}, {"normalized", true}, {"count", nv}, {"type", "VEC4"}},
                                json{{"bufferView", 2}, {"componentType", 5125}, {"count", m.triangles.size() * 3}, {"type", "SCALAR"}}});
  std::string js = j.dump();
  while (js.size() % 4) js.push_back(' ');
  std::string glb;
  put(glb, static_cast<std::uint32_t>(0x46546C67));  // "glTF"
  put(glb, static_cast<std::uint32_t>(2));
  put(glb, static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + bin.size()));
  put(glb, static_cast<std::uint32_t>(js.size()));
  put(glb, static_cast<std::uint32_t>(0x4E4F534A));  // "JSON"
  glb += js;
  put(glb, static_cast<std::uint32_t>(bin.size()));
  put(glb, static_cast<std::uint32_t>(0x004E4942));  // "BIN\0"
  glb += bin;
  writeFileAtomic(path, glb);
}

}  // namespace autoland::mission
