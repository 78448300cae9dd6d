// The footprint check of descend-and-confirm (docs/mission.md): whether one depth image, taken low over a site,
// shows the UAV's footprint there as one level plane within the noise of the depth, with no obstacle around it.
// It reads the footprint as a whole where the detector reads each pixel: the median height of each small cell
// and a least-squares plane through them, tested against thresholds that grow with the depth's sigma_z. The
// truth it answers to is eval's (a plane within the footprint, its slope and its largest deviation, an
// obstacle ring around it); docs/results.md measures how the two agree.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/core/depth_noise.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace autoland {

struct FootprintCheckParams {
  double radius_m = 0.4;                           // the footprint (the planner's UAV radius with its margin)
  double cell_m = 0.05;                            // the cells whose median heights the plane is fitted to
  int min_points_per_cell = 3;                     // a cell with fewer depth points is not measured
  double min_coverage = 0.9;                       // share of the footprint's cells that must be measured
  double min_ring_coverage = 0.75;                 // and of the ring's (an unseen obstacle is no absent one)
  double max_slope_deg = 15.0;                     // the steepest plane to land on (eval's truth)
  double step_tolerance_m = kFlatnessToleranceM;   // a step this high across the footprint is not flat
  double max_offset_m = 0.5;                       // the plane's height at the site against the site's
  double ring_m = 0.3;                             // the ring around the footprint checked for obstacles
  double clearance_m = 0.5;                        // an obstacle rises more than this above the plane
  double sigmas = 3.0;                             // the noise a cell's median may carry, in sigma_z
  double resolved_fraction = 0.8;                  // resolved within this share of resolvedRange (the margin
                                                   // of confirmationHeight)
  void validate() const;                           // throws std::invalid_argument naming the member
};

struct FootprintCheck {
  const char* failed = "not checked";  // why the footprint is not confirmed; nullptr when it is
  double radius_m = 0.0, cell_m = 0.0; // the footprint's and its cells' (the parameters')
  double depth_m = 0.0;                // the site's depth along the optical axis
  double sigma_z_m = 0.0;              // the noise at that depth
  bool resolved = false;               // depth_m within resolved_fraction of the rig's resolvedRange
  int cells = 0;                       // of the footprint
  int cells_measured = 0;
  int ring_cells = 0;
  int ring_cells_measured = 0;
  bool has_plane = false;              // the rest is set only with a plane (3 measured cells at least)
  double slope_deg = 0.0;
  double offset_m = 0.0;               // the plane's height at the site minus the site's
  double max_residual_m = 0.0;         // largest distance (in z) of a footprint cell's median from the plane
  double rms_residual_m = 0.0;
  double ring_max_rise_m = 0.0;        // highest rise of a ring cell's median above the plane (0 without one)
  double max_residual_allowed_m = 0.0; // step_tolerance / 2 + sigmas sigma_z
  double rms_allowed_m = 0.0;          // sqrt((step_tolerance / 4)^2 + sigma_z^2)
  double rise_allowed_m = 0.0;         // clearance + sigmas sigma_z
  // One level plane within the noise, at any range: what a descent may follow.
  bool flat() const { return failed == nullptr; }
  // Flat where the rig resolves the footprint: what may confirm a landing.
  bool confirms() const { return flat() && resolved; }
};

// depth_m (CV_32FC1, metres along the optical axis; NaN, 0 and negative depths are holes) seen by camera at
// T_W_C; site_W the point to land on; noise the depth's model (exact: sigma_z 0). Cells and the ring are
// horizontal in the world. Flat (failed == nullptr) when:
//  - the site lies in front of the camera, at least min_coverage of the footprint's cells and min_ring_coverage
//    of the ring's are measured;
//  - the plane's slope is at most max_slope_deg and its height at the site within max_offset_m of the site's;
//  - no cell lies farther than max_residual_allowed_m from the plane, and the cells' RMS is at most
//    rms_allowed_m. The plane tilts to absorb a step: on the 0.4 m disk a step of step_tolerance across the
//    middle leaves an RMS of 0.26 step_tolerance (2.1 cm for 8 cm) and a largest residual of 0.45 of it, so
//    on exact depth a step of the tolerance fails the RMS; sigma_z widens both, and the RMS allowance grows
//    in quadrature, as the cells' noise adds to a step's;
//  - no cell of the ring rises more than rise_allowed_m above the plane.
// An empty image is no depth: not flat. Throws std::invalid_argument on bad parameters or a depth of another
// type.
FootprintCheck checkFootprint(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                              const Eigen::Vector3d& site_W, const DepthNoise& noise, const FootprintCheckParams& p = {});

}  // namespace autoland
