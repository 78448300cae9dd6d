// The ground station's mesh: a TSDF at 0.1 m (Open3D's ScalableTSDFVolume, the voxel-hashed TSDF the
// paper's Voxblox also is), marching cubes with vertex colours, PLY and glb; and its accuracy and
// completeness against the scene's exact mesh (CGAL AABB trees). Internal to autoland::mission.
#pragma once

#include <autoland/core/camera.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace autoland::mission {

struct ColouredMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> colours;  // 0..1 RGB
  std::vector<Eigen::Vector3i> triangles;
};

class TsdfMesh {
 public:
  TsdfMesh(double voxel_m, double truncation_m, double max_depth_m);
  ~TsdfMesh();
  // rgb: CV_8UC3 RGB; depth: CV_32FC1 metres, 0 = none.
  void integrate(const cv::Mat& rgb, const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C);
  ColouredMesh extract() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Binary little-endian PLY with per-vertex uchar colours; glb (glTF 2.0, +Y up as the specification says:
// file (x, y, z) = autoland (x, z, -y)) with COLOR_0. Each written to a temporary name and renamed.
void writeMeshPly(const ColouredMesh& mesh, const std::filesystem::path& path);
void writeMeshGlb(const ColouredMesh& mesh, const std::filesystem::path& path);

struct MeshQuality {
  double accuracy_10 = -1, accuracy_20 = -1;          // share of mesh vertices within 0.1 / 0.2 m of the truth
  double completeness_10 = -1, completeness_20 = -1;  // share of seen truth samples within 0.1 / 0.2 m of the mesh
  std::size_t vertices_checked = 0, samples_checked = 0;
};
// truth: the scene's triangles; seen: points on the true surface that the flight's frames saw.
MeshQuality measureMesh(const ColouredMesh& mesh, const std::vector<Eigen::Vector3f>& truth_vertices,
                        const std::vector<std::array<std::uint32_t, 3>>& truth_triangles, const std::vector<Eigen::Vector3f>& seen,
                        std::size_t max_queries = 200000);

}  // namespace autoland::mission
