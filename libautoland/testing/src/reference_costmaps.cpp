// The detector's costmap stages as they were first written, on OpenCV alone: Sobel and cv::Canny for the
// edges, cv::distanceTransform (DIST_MASK_PRECISE, Felzenszwalb-Huttenlocher) for flatness, cv::boxFilter for
// the normals' window means. Kept as the reference that the fused, allocation-free stages in
// src/core/costmaps.cpp are tested against (costmaps_fast_test.cpp) and timed against (detector_bench).
#include <autoland/testing/reference_costmaps.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace autoland::testing {

void depthEdges(const cv::Mat& clean_m, double canny_low_m, double canny_high_m, cv::Mat& edges) {
  // Sobel's 3x3 response to a step of h between two pixels is 4h; scale to millimetres of step.
  constexpr double kMillimetresPerStep = 1000.0 / 4.0;
  cv::Mat gx, gy, dx, dy;
  cv::Sobel(clean_m, gx, CV_32F, 1, 0, 3, kMillimetresPerStep, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(clean_m, gy, CV_32F, 0, 1, 3, kMillimetresPerStep, 0.0, cv::BORDER_REPLICATE);
  gx.convertTo(dx, CV_16S);  // saturates at +-32.767 m, far above any threshold
  gy.convertTo(dy, CV_16S);
  cv::Canny(dx, dy, edges, canny_low_m * 1000.0, canny_high_m * 1000.0, true);
}

void flatnessRaw(const cv::Mat& edges, const cv::Mat& valid, bool border_is_edge,
                 cv::Mat& J_FL_px) {
  const float diagonal = std::hypot(static_cast<float>(edges.cols), static_cast<float>(edges.rows));
  cv::Mat free_px(edges.size(), CV_8UC1);
  int free_count = 0;
  for (int v = 0; v < edges.rows; ++v) {
    const unsigned char* e = edges.ptr<unsigned char>(v);
    const unsigned char* m = valid.ptr<unsigned char>(v);
    unsigned char* f = free_px.ptr<unsigned char>(v);
    for (int u = 0; u < edges.cols; ++u) {
      f[u] = (m[u] && !e[u]) ? 255 : 0;
      free_count += f[u] != 0;
    }
  }
  if (free_count == static_cast<int>(edges.total()) && !border_is_edge) {
    // No edge and no hole anywhere: every pixel is as far from a hazard as the image can tell.
    J_FL_px.create(edges.size(), CV_32FC1);
    J_FL_px.setTo(diagonal);
    return;
  }
  if (border_is_edge) {
    cv::Mat padded, dist;
    cv::copyMakeBorder(free_px, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    dist(cv::Rect(1, 1, edges.cols, edges.rows)).copyTo(J_FL_px);
  } else {
    cv::distanceTransform(free_px, J_FL_px, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  }
  cv::min(J_FL_px, diagonal, J_FL_px);
}

void surfaceNormalsWorld(const cv::Mat& clean_m, const cv::Mat& valid, const PinholeCamera& camera,
                         const Eigen::Matrix3d& R_W_C, int window_px, cv::Mat& normals_W,
                         cv::Mat& normal_valid) {
  const int rows = clean_m.rows, cols = clean_m.cols;
  std::vector<float> xbar(cols), ybar(rows);
  for (int u = 0; u < cols; ++u) xbar[u] = static_cast<float>((u - camera.cx) / camera.fx);
  for (int v = 0; v < rows; ++v) ybar[v] = static_cast<float>((v - camera.cy) / camera.fy);
  const Eigen::Matrix3f R = R_W_C.cast<float>();

  // Rotated points with a validity weight in the fourth channel.
  cv::Mat points(rows, cols, CV_32FC4);
  for (int v = 0; v < rows; ++v) {
    const float* d = clean_m.ptr<float>(v);
    const unsigned char* m = valid.ptr<unsigned char>(v);
    cv::Vec4f* p = points.ptr<cv::Vec4f>(v);
    for (int u = 0; u < cols; ++u) {
      if (!m[u]) {
        p[u] = cv::Vec4f(0, 0, 0, 0);
        continue;
      }
      const float z = d[u], x = xbar[u] * z, y = ybar[v] * z;
      p[u] = cv::Vec4f(R(0, 0) * x + R(0, 1) * y + R(0, 2) * z, R(1, 0) * x + R(1, 1) * y + R(1, 2) * z,
                       R(2, 0) * x + R(2, 1) * y + R(2, 2) * z, 1.0f);
    }
  }
  cv::Mat sums;
  cv::boxFilter(points, sums, -1, cv::Size(window_px, window_px), cv::Point(-1, -1), false,
                cv::BORDER_CONSTANT);

  // Masked means of the points; NaN where the window holds no valid point, so that every normal that
  // uses such a mean comes out NaN and is rejected by one comparison below.
  cv::Mat means(rows, cols, CV_32FC3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < rows; ++v) {
    const cv::Vec4f* s = sums.ptr<cv::Vec4f>(v);
    cv::Vec3f* m = means.ptr<cv::Vec3f>(v);
    for (int u = 0; u < cols; ++u) {
      const float inv = s[u][3] > 0.5f ? 1.0f / s[u][3] : nan;
      m[u] = cv::Vec3f(s[u][0] * inv, s[u][1] * inv, s[u][2] * inv);
    }
  }

  normals_W.create(rows, cols, CV_32FC3);
  normal_valid.create(rows, cols, CV_8UC1);
  normals_W.row(0).setTo(cv::Scalar::all(0));
  normals_W.row(rows - 1).setTo(cv::Scalar::all(0));
  normal_valid.row(0).setTo(cv::Scalar(0));
  normal_valid.row(rows - 1).setTo(cv::Scalar(0));
  for (int v = 1; v + 1 < rows; ++v) {
    const unsigned char* valid_row = valid.ptr<unsigned char>(v);
    const cv::Vec3f* up = means.ptr<cv::Vec3f>(v - 1);
    const cv::Vec3f* mid = means.ptr<cv::Vec3f>(v);
    const cv::Vec3f* dn = means.ptr<cv::Vec3f>(v + 1);
    cv::Vec3f* n_out = normals_W.ptr<cv::Vec3f>(v);
    unsigned char* nv = normal_valid.ptr<unsigned char>(v);
    n_out[0] = n_out[cols - 1] = cv::Vec3f(0, 0, 0);
    nv[0] = nv[cols - 1] = 0;
    for (int u = 1; u + 1 < cols; ++u) {
      // Image x is to the right and image y down, so (down - up) x (right - left) faces the camera.
      const float ax = dn[u][0] - up[u][0], ay = dn[u][1] - up[u][1], az = dn[u][2] - up[u][2];
      const float bx = mid[u + 1][0] - mid[u - 1][0], by = mid[u + 1][1] - mid[u - 1][1],
                  bz = mid[u + 1][2] - mid[u - 1][2];
      const float nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
      const float len2 = nx * nx + ny * ny + nz * nz;
      const bool ok = valid_row[u] && len2 > 1e-30f;  // false for NaN as well
      const float inv = 1.0f / std::sqrt(len2);
      n_out[u] = ok ? cv::Vec3f(nx * inv, ny * inv, nz * inv) : cv::Vec3f(0, 0, 0);
      nv[u] = ok ? 255 : 0;
    }
  }
}

}  // namespace autoland::testing
