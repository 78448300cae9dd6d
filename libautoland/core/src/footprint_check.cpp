#include <autoland/core/footprint_check.hpp>
#include <autoland/core/pose.hpp>

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace autoland {

void FootprintCheckParams::validate() const {
  auto need = [](bool ok, const char* member, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("FootprintCheckParams::") + member + " must be " + what);
  };
  need(radius_m > 0.0 && std::isfinite(radius_m), "radius_m", "> 0");
  need(cell_m > 0.0 && cell_m <= radius_m, "cell_m", "> 0 and at most radius_m");
  need(min_points_per_cell >= 1, "min_points_per_cell", ">= 1");
  need(min_coverage > 0.0 && min_coverage <= 1.0, "min_coverage", "in (0, 1]");
  need(min_ring_coverage >= 0.0 && min_ring_coverage <= 1.0, "min_ring_coverage", "in [0, 1]");
  need(resolved_fraction > 0.0 && resolved_fraction <= 1.0, "resolved_fraction", "in (0, 1]");
  need(max_slope_deg >= 0.0 && max_slope_deg < 90.0, "max_slope_deg", "in [0, 90)");
  need(step_tolerance_m > 0.0 && std::isfinite(step_tolerance_m), "step_tolerance_m", "> 0");
  need(max_offset_m > 0.0 && std::isfinite(max_offset_m), "max_offset_m", "> 0");
  need(ring_m >= 0.0 && std::isfinite(ring_m), "ring_m", ">= 0");
  need(clearance_m > 0.0 && std::isfinite(clearance_m), "clearance_m", "> 0");
  need(sigmas >= 0.0 && std::isfinite(sigmas), "sigmas", ">= 0");
  need((radius_m + ring_m) / cell_m <= 1000.0, "cell_m", "at least (radius_m + ring_m) / 1000");
}

FootprintCheck checkFootprint(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                              const Eigen::Vector3d& site_W, const DepthNoise& noise, const FootprintCheckParams& p) {
  p.validate();
  FootprintCheck out;
  out.radius_m = p.radius_m;
  out.cell_m = p.cell_m;
  if (depth_m.empty()) {
    out.failed = "no depth image";
    return out;
  }
  if (depth_m.type() != CV_32FC1) throw std::invalid_argument("checkFootprint: the depth must be CV_32FC1");
  const Eigen::Vector3d site_C = T_W_C.inverse() * site_W;
  out.depth_m = site_C.z();
  if (!(site_C.z() > 1e-3)) {
    out.failed = "the site is not in front of the camera";
    return out;
  }
  out.sigma_z_m = noise.sigmaAt(site_C.z());
  out.resolved = site_C.z() <= p.resolved_fraction * resolvedRange(noise) * (1.0 + 1e-3);
  out.max_residual_allowed_m = 0.5 * p.step_tolerance_m + p.sigmas * out.sigma_z_m;
  out.rms_allowed_m = std::hypot(0.25 * p.step_tolerance_m, out.sigma_z_m);
  out.rise_allowed_m = p.clearance_m + p.sigmas * out.sigma_z_m;

  // The cells of the square around the site, the footprint's (centre within radius) and the ring's.
  const double R = p.radius_m + p.ring_m;
  const int n = static_cast<int>(std::ceil(2.0 * R / p.cell_m));
  std::vector<std::vector<float>> heights(static_cast<std::size_t>(n) * n);
  // The pixels searched: the box around the site's pixel that holds the disk of radius R seen at the site's
  // depth, doubled for a tilted view, clamped to the image in doubles before any cast.
  const Eigen::Vector2d uv = camera.project(site_C);
  const double r_px = 2.0 * std::max(camera.fx, camera.fy) * R / site_C.z();
  const auto lo = [](double x, int size) { return static_cast<int>(std::clamp(std::floor(x), 0.0, size - 1.0)); };
  const int u0 = lo(uv.x() - r_px, depth_m.cols), u1 = lo(uv.x() + r_px, depth_m.cols);
  const int v0 = lo(uv.y() - r_px, depth_m.rows), v1 = lo(uv.y() + r_px, depth_m.rows);
  const bool inside = uv.x() + r_px >= 0.0 && uv.x() - r_px <= depth_m.cols - 1.0 && uv.y() + r_px >= 0.0 &&
                      uv.y() - r_px <= depth_m.rows - 1.0;
  for (int v = v0; inside && v <= v1; ++v) {
    const float* row = depth_m.ptr<float>(v);
    for (int u = u0; u <= u1; ++u) {
      const float z = row[u];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const Eigen::Vector3d q = T_W_C * camera.backProject(u, v, z);
      const Eigen::Vector2d d = (q - site_W).head<2>();
      if (d.norm() > R) continue;
      const int cx = std::min(n - 1, static_cast<int>((d.x() + R) / p.cell_m));
      const int cy = std::min(n - 1, static_cast<int>((d.y() + R) / p.cell_m));
      heights[static_cast<std::size_t>(cy) * n + cx].push_back(static_cast<float>(q.z() - site_W.z()));
    }
  }
  struct Cell {
    double x, y, z;
  };
  std::vector<Cell> foot, ring;
  for (int cy = 0; cy < n; ++cy) {
    for (int cx = 0; cx < n; ++cx) {
      const double x = -R + (cx + 0.5) * p.cell_m, y = -R + (cy + 0.5) * p.cell_m, d = std::hypot(x, y);
      if (d > R) continue;
      const bool in_foot = d <= p.radius_m;
      out.cells += in_foot;
      out.ring_cells += !in_foot;
      auto& h = heights[static_cast<std::size_t>(cy) * n + cx];
      if (static_cast<int>(h.size()) < p.min_points_per_cell) continue;
      std::nth_element(h.begin(), h.begin() + static_cast<long>(h.size() / 2), h.end());
      (in_foot ? foot : ring).push_back({x, y, h[h.size() / 2]});
    }
  }
  out.cells_measured = static_cast<int>(foot.size());
  out.ring_cells_measured = static_cast<int>(ring.size());
  if (foot.size() >= 3) {
    Eigen::MatrixXd A(static_cast<Eigen::Index>(foot.size()), 3);
    Eigen::VectorXd b(A.rows());
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      const Cell& c = foot[static_cast<std::size_t>(i)];
      A.row(i) << c.x, c.y, 1.0;
      b(i) = c.z;
    }
    const Eigen::Vector3d abc = A.colPivHouseholderQr().solve(b);
    const Eigen::VectorXd res = A * abc - b;
    out.has_plane = true;
    out.slope_deg = radToDeg(std::atan(std::hypot(abc.x(), abc.y())));
    out.offset_m = abc.z();
    out.max_residual_m = res.cwiseAbs().maxCoeff();
    out.rms_residual_m = std::sqrt(res.squaredNorm() / static_cast<double>(res.size()));
    for (const Cell& c : ring) out.ring_max_rise_m = std::max(out.ring_max_rise_m, c.z - (abc.x() * c.x + abc.y() * c.y + abc.z()));
  }
  if (out.cells_measured < p.min_coverage * out.cells || !out.has_plane) {
    out.failed = "too little of the footprint has a depth";
  } else if (out.ring_cells_measured < p.min_ring_coverage * out.ring_cells) {
    out.failed = "too little of the ring around the footprint has a depth";
  } else if (out.slope_deg > p.max_slope_deg) {
    out.failed = "the footprint's plane is too steep";
  } else if (std::fabs(out.offset_m) > p.max_offset_m) {
    out.failed = "the footprint's plane is not at the site's height";
  } else if (out.max_residual_m > out.max_residual_allowed_m || out.rms_residual_m > out.rms_allowed_m) {
    out.failed = "the footprint is not flat within the noise";
  } else if (out.ring_max_rise_m > out.rise_allowed_m) {
    out.failed = "an obstacle rises in the ring around the footprint";
  } else {
    out.failed = nullptr;
  }
  return out;
}

}  // namespace autoland
