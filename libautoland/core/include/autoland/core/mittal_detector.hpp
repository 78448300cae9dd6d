// The paper's landing-site detector (Mittal et al.): four costmaps, a weighted decision map, a
// threshold, the UAV-size filter and a bounded set of dense candidates per frame.
//
// Dense-candidate rule (bounds the output of a frame): a pixel is a candidate when it is valid, its
// decision score J >= threshold, its slope theta <= max_slope_rad, and its flatness distance in pixels
// is at least the UAV radius projected at its depth, fx * uav_radius_m / D. Among candidates:
//   1. per nms_cell_px x nms_cell_px cell of the image only the best-scoring pixel is kept;
//   2. the cell winners are taken best first and a winner is dropped when its world point lies within
//      nms_radius_m (default: the UAV's radius) of one already taken, so no candidate lies inside
//      another's footprint, while neighbours stay close enough (< 0.5 m) to be clustered;
//   3. at most max_candidates are returned, best first.
// Not thread-safe: a detector reuses its buffers between frames; use one detector per thread.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/camera.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/core/depth.hpp>
#include <autoland/core/site_list.hpp>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>
#include <utility>
#include <vector>

namespace autoland {

struct MittalParams {
  double c1 = 0.05;  // weight of depth accuracy J_DE
  double c2 = 0.40;  // weight of flatness J_FL
  double c3 = 0.40;  // weight of steepness J_N
  double c4 = 0.15;  // weight of energy J_EC
  double threshold = 0.72;  // a pixel with J below this is no candidate
  double uav_radius_m = 0.26;  // UAV footprint radius for the size filter (paper: frame size 0.26 m)
  double theta_th_rad = 0.2617993877991494;  // 15 deg: J_N's width, the steepest slope to perch on
  double max_slope_rad = 0.2617993877991494;  // hard slope limit for candidates (our choice: theta_th)
  DepthRange range;               // valid depth interval
  double canny_low_m = 0.08;      // Canny hysteresis, lower threshold: depth step in metres
  double canny_high_m = 0.16;     // Canny hysteresis, upper threshold: depth step in metres
  bool border_is_edge = false;    // count the image border as an edge in J_FL (paper: no)
  int normal_window_px = 5;       // averaging window of the average-3D-gradient normals
  // Detection that knows its sensor (docs/detector.md); each 0 = off, the paper's fixed equations (sim, real,
  // emergency). They act only on a frame that comes with a depth sigma map.
  double edge_noise_k = 0.0;      // Canny's thresholds raised locally to at least k sigmas of a depth step
  double normal_slope_sigma_rad = 0.0;  // the normal window grows until the slope's noise is at most this
  int normal_window_max_px = 31;  // ... up to this window (odd)
  int prefilter_median_px = 0;    // median of the depth (3 or 5 px) before every costmap
  bool steep_is_hazard = false;   // J_FL's distance also to surfaces steeper than max_slope_rad (a wall's crease)
  int nms_cell_px = 8;            // dense-candidate rule, step 1
  double nms_radius_m = 0.26;     // dense-candidate rule, step 2 (= uav_radius_m)
  int max_candidates = 256;       // dense-candidate rule, step 3
  SiteListParams sites;           // global list and clustering

  // The paper's presets. sim: (0.05, 0.4, 0.4, 0.15), threshold 0.72, clusters 0.5 m / 0.01 m.
  static MittalParams sim();
  // real: (0.15, 0.35, 0.4, 0.1), threshold 0.7, clusters 0.5 m / 0.05 m.
  static MittalParams real();
  // emergency (low battery): (0.1, 0.1, 0.1, 0.7), threshold 0.7, clusters as sim.
  static MittalParams emergency();
  // stereo: sim's weights and threshold with the noise-aware stages on (edge_noise_k 2, normal slope noise
  // 0.05 rad up to a 31 px window, a 5 px median, steep surfaces as hazards), clusters 0.5 m / 0.05 m.
  static MittalParams stereo();
  // By name: "sim", "real", "emergency" or "stereo"; throws std::invalid_argument on any other name.
  static MittalParams preset(const std::string& name);

  void setUavRadius(double radius_m);  // also moves nms_radius_m to the new radius

  // Every member by name, type, unit, range and doc (the nested site-list parameters included).
  static const ParamTable<MittalParams>& table();
  // Every member by name, for sites.json and for overrides.
  ParamList list() const;
  // Sets one member by its table name (uav_radius_m also moves nms_radius_m); throws
  // std::invalid_argument on an unknown name or a value of the wrong type.
  void set(const std::string& name, double value);

  // Throws std::invalid_argument naming the member and value (weights outside [0, 1] or not summing to
  // 1, a non-positive radius, ...).
  void validate() const;
};

// Every map of one frame, in the camera's pixel grid. Normalised maps are in [0, 1] with 1 best.
struct MittalMaps {
  cv::Mat valid;       // CV_8UC1, 255 = valid depth
  cv::Mat clean_m;     // CV_32FC1 depth, 0 where invalid
  cv::Mat edges;       // CV_8UC1, Canny edges of the depth
  cv::Mat flatness_px;  // CV_32FC1, J_FL before normalisation (pixels to the nearest edge)
  cv::Mat normals_W;   // CV_32FC3 unit normals in W
  cv::Mat normal_valid;  // CV_8UC1
  cv::Mat J_DE;        // normalised depth accuracy
  cv::Mat J_FL;        // normalised flatness
  cv::Mat J_N;         // steepness score
  cv::Mat J_EC;        // normalised energy score (1 = least energy)
  cv::Mat J;           // decision map
  cv::Mat raw;         // scratch for the unnormalised maps
};

struct MittalResult {
  const MittalMaps* maps = nullptr;     // valid until the next detect() on the same detector
  std::vector<Candidate> candidates;    // best first, bounded by the dense-candidate rule
  int valid_pixels = 0;
  int above_threshold = 0;              // pixels with J >= threshold
  int passed_filters = 0;               // of those, pixels that also pass slope and size
  // Wall time of each stage of detect() in milliseconds: valid, depth accuracy, flatness, steepness,
  // energy, final, dense.
  std::vector<std::pair<std::string, double>> stage_ms;
};

class MittalDetector {
 public:
  explicit MittalDetector(const MittalParams& params = MittalParams::sim());

  const MittalParams& params() const { return params_; }

  // Runs every stage on one depth frame. depth_m must be CV_32FC1 of the camera's size (else
  // std::invalid_argument); bad pixel values are invalid pixels, never an error. depth_sigma_m, when given,
  // is the sigma of each depth pixel (CV_32FC1 of the same size, else std::invalid_argument): the noise-aware
  // stages use it, and the candidates carry it (attachDepthSigma with canny_low_m as the tolerance and
  // edge_noise_k, or kResolveSigmas when it is 0, as the sigmas).
  MittalResult detect(const cv::Mat& depth_m, const PinholeCamera& camera,
                      const Eigen::Isometry3d& T_W_C, const cv::Mat& depth_sigma_m = cv::Mat());
  // The same into result, whose vectors are reused: once a frame of the size has been seen, a call
  // allocates nothing (with OpenCV on one thread; its pool may allocate when it runs bands on two or more),
  // with the paper's stages.
  void detect(const cv::Mat& depth_m, const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
              MittalResult& result, const cv::Mat& depth_sigma_m = cv::Mat());

  // The stages one by one, for benchmarks and tests; detect() calls them in this order.
  // The noise-aware stages read the sigma map set here (empty: none); detect() sets it.
  void setDepthSigma(const cv::Mat& depth_sigma_m) { sigma_ = depth_sigma_m; }
  // The normal window of this frame: normal_window_px, or with normal_slope_sigma_rad and a sigma map the
  // smallest odd window up to normal_window_max_px whose slope noise (sigma_z / z) f / w^1.5 at the frame's
  // median sigma_z / z is at most normal_slope_sigma_rad.
  int normalWindowPx(const PinholeCamera& camera);
  void stageValid(const cv::Mat& depth_m);
  void stageDepthAccuracy();
  void stageFlatness();
  void stageSteepness(const PinholeCamera& camera, const Eigen::Matrix3d& R_W_C);
  // With steep_is_hazard: pixels steeper than max_slope_rad join the edges, and J_FL is computed again.
  void stageSteepHazards();
  void stageEnergy(const PinholeCamera& camera);
  void stageFinal();
  std::vector<Candidate> stageDense(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C,
                                    MittalResult* counts = nullptr) const;
  // The same into out (reused).
  void stageDense(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C, std::vector<Candidate>& out,
                  MittalResult* counts = nullptr) const;

  const MittalMaps& maps() const { return maps_; }

 private:
  MittalParams params_;
  MittalMaps maps_;
  cv::Mat sigma_;  // the frame's depth sigma (a view), or empty
  cv::Mat dx_, dy_, filtered_;  // scratch of the noise-aware stages
  std::vector<float> ratios_;
  int window_px_ = 5;  // the normal window of the frame
  int valid_pixels_ = 0;
  // Scratch of stageDense, reused between frames.
  mutable std::vector<int> best_, winners_;
  mutable std::vector<float> best_score_;
  mutable std::vector<Candidate> ordered_;
};

}  // namespace autoland
