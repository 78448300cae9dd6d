// PCL's integral-image normal estimation (AVERAGE_3D_GRADIENT) on a depth frame, rotated into the world,
// as the reference for the steepness stage. Benchmarks and tests only: PCL never enters autoland::core.
#pragma once

#include <autoland/core/camera.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>

namespace autoland::testing {

struct PclNormalEstimator {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal> normals;
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;

  PclNormalEstimator() {
    ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
    ne.setMaxDepthChangeFactor(0.02f);
    ne.setNormalSmoothingSize(5.0f);
  }

  // Organised cloud from depth (NaN where invalid), then the normals.
  void compute(const cv::Mat& depth_m, const PinholeCamera& cam) {
    cloud->width = depth_m.cols;
    cloud->height = depth_m.rows;
    cloud->is_dense = false;
    cloud->points.resize(static_cast<std::size_t>(depth_m.cols) * depth_m.rows);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int v = 0; v < depth_m.rows; ++v) {
      const float* d = depth_m.ptr<float>(v);
      for (int u = 0; u < depth_m.cols; ++u) {
        pcl::PointXYZ& p = cloud->points[static_cast<std::size_t>(v) * depth_m.cols + u];
        const float z = d[u];
        if (!(z > 0.0f) || !std::isfinite(z)) {
          p.x = p.y = p.z = nan;
          continue;
        }
        p.x = static_cast<float>((u - cam.cx) / cam.fx) * z;
        p.y = static_cast<float>((v - cam.cy) / cam.fy) * z;
        p.z = z;
      }
    }
    ne.setInputCloud(cloud);
    ne.compute(normals);
  }

  // The normals rotated into W, with a validity mask, in the layout of surfaceNormalsWorld.
  void toWorld(const Eigen::Matrix3d& R_W_C, cv::Mat& normals_W, cv::Mat& valid) const {
    const int w = static_cast<int>(cloud->width), h = static_cast<int>(cloud->height);
    normals_W.create(h, w, CV_32FC3);
    valid.create(h, w, CV_8UC1);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const pcl::Normal& n = normals.points[static_cast<std::size_t>(v) * w + u];
        const bool ok = std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z);
        valid.at<unsigned char>(v, u) = ok ? 255 : 0;
        const Eigen::Vector3d nw = ok ? Eigen::Vector3d(R_W_C * Eigen::Vector3d(n.normal_x, n.normal_y, n.normal_z))
                                      : Eigen::Vector3d::Zero();
        normals_W.at<cv::Vec3f>(v, u) = cv::Vec3f(static_cast<float>(nw.x()), static_cast<float>(nw.y()),
                                                   static_cast<float>(nw.z()));
      }
    }
  }
};

}  // namespace autoland::testing
