// The three earlier landing-site detectors that the paper compares with, behind the Detector interface:
// Park et al. 2015 (stereo performance index), Forster et al. 2015 (probabilistic 2.5D elevation map) and
// Hinzmann et al. 2018 (Free LSD: texture classifier, then 3D hazards). docs/baselines.md gives every
// step; what is not public is our choice, a parameter below with its default.
// Detectors are not thread-safe: one instance per thread.
#pragma once

#include <autoland/core/detector.hpp>
#include <autoland/core/depth.hpp>

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace autoland::baselines {

// Each params struct has one typed table (autoland/base/params.hpp): names, units, ranges and docs for
// sites.json, overrides, tuning and --help. validate() checks the table's ranges and the ties between
// members.
struct CommonParams {
  double uav_radius_m = 0.26;  // R
  double margin = 0.2;         // R_eff = R (1 + m) (our choice)
  int max_sites = 10;          // K: sites per frame after greedy NMS at 2 R_eff (our choice)
  double min_range_m = 0.05;
  double max_range_m = 60.0;
  double min_safe_score = 0.5;  // a site scoring at least this is called safe (lost link; our choice)
  double reff() const { return uav_radius_m * (1.0 + margin); }
  DepthRange range() const { return DepthRange{min_range_m, max_range_m}; }
  static const ParamTable<CommonParams>& table();
  void validate(const std::string& who) const;
};

// ---------------------------------------------------------------- Park et al. 2015
struct ParkParams {
  CommonParams common;
  int stride_px = 8;              // candidate centres on this grid
  double max_invalid_fraction = 0.10;  // windows with more invalid pixels are rejected
  double sigma_f_m = 0.05;        // flatness normaliser (height std)
  double max_deviation_m = 0.10;  // reject when a height is this far from the window's median
  double z_ref_m = 40.0;          // depth normaliser
  double d_ref_m = 30.0;          // distance normaliser (energy)
  double w_d = 1.0 / 3.0;         // weight of the depth cost
  double w_f = 1.0 / 3.0;         // weight of the flatness cost
  double w_e = 1.0 / 3.0;         // weight of the energy cost
  static const ParamTable<ParkParams>& table();
  void validate() const;
};

class ParkDetector final : public Detector {
 public:
  explicit ParkDetector(const ParkParams& params = ParkParams());
  std::string name() const override { return "park"; }
  ParamList params() const override;
  DetectorOutput run(const DetectorFrame& frame) override;
  double uavRadius() const override { return params_.common.uav_radius_m; }
  double minSafeScore() const override { return params_.common.min_safe_score; }
  // Every scored window of the last frame before NMS (for tests), best first.
  const std::vector<Candidate>& scoredWindows() const { return scored_; }

 private:
  ParkParams params_;
  std::vector<Candidate> scored_;
  cv::Mat score_map_;
};

// ---------------------------------------------------------------- Forster et al. 2015
struct ForsterParams {
  CommonParams common;
  int grid_cells = 256;           // N: the map is N x N cells, centred on the UAV (our choice)
  double cell_m = 0.1;            // rho (our choice)
  double k_z = 1e-4;              // depth noise sigma_z = k_z z^2 (1/m): clean simulated depth
  double sigma0_m = 0.01;         // floor of a measurement's height sigma
  double q_m2 = 0.0;              // process noise added to observed cells each frame
  bool gate = false;              // outlier gate at 3 sigma (off: plain recursive fusion)
  double min_observed = 0.95;     // share of the footprint's cells that must be observed
  double tau_h_m = 0.05;          // largest height spread in the footprint
  double tau_sigma_m = 0.10;      // largest height sigma in the footprint
  static const ParamTable<ForsterParams>& table();
  void validate() const;
};

class ForsterDetector final : public Detector {
 public:
  explicit ForsterDetector(const ForsterParams& params = ForsterParams());
  std::string name() const override { return "forster"; }
  ParamList params() const override;
  DetectorOutput run(const DetectorFrame& frame) override;  // update() then query()
  void reset() override;
  bool keepsSequenceState() const override { return true; }  // the elevation map over the frames
  double uavRadius() const override { return params_.common.uav_radius_m; }
  double minSafeScore() const override { return params_.common.min_safe_score; }

  // Fuse one depth frame into the map (scrolling it to the UAV first).
  void update(const DetectorFrame& frame);
  // Sites from the current map; pixels are their projections into `frame` (clamped to the image).
  std::vector<Candidate> query(const DetectorFrame& frame);
  // The cell holding world (x, y): false when outside the map or never observed.
  bool cell(double x, double y, double* mean_m, double* variance_m2) const;
  const cv::Mat& landableMask() const { return landable_; }  // CV_8UC1 over the grid, row = y

 private:
  struct Grid;
  ForsterParams params_;
  std::shared_ptr<Grid> grid_;
  cv::Mat landable_, score_;
};

// ---------------------------------------------------------------- PX4-Avoidance's safe landing planner
// The open-source landing-site detector that PX4 users fly (PX4-Avoidance, safe_landing_planner and its
// waypoint generator), reimplemented from its published source and parameter files (docs/baselines-impl.md
// says where our choices differ). A square grid centred under the vehicle bins the world-frame point cloud;
// each cell keeps the count, mean and variance of z (temporal filter alpha); a cell is landable by its
// own spread and count, then by the landable and level cells of its neighbourhood; a per-cell hysteresis
// runs over the grids of a hover; the landing spot is the first circular patch that is landable
// throughout, tried at the centre and then outwards along 8 compass rays.
struct Px4SlpParams {
  CommonParams common;            // uav_radius_m (footprints in pictures), range, max_sites, min_safe_score
  double grid_size_m = 10.0;      // grid_size: side of the square grid under the vehicle
  double cell_size_m = 0.25;      // cell_size
  double alpha = 0.9;             // temporal filter of each cell's mean and variance over grids
  int n_points_threshold = 100;   // a cell needs at least this many points (.cfg 100; slpn.yaml 1)
  double std_dev_threshold = 0.2; // and a height spread of at most this
  int smoothing_size = 5;         // neighbourhood radius in cells ((2 s + 1)^2 window); <= 0: no smoothing
  int min_n_land_cells = 70;      // more than this many landable cells in the neighbourhood
  double mean_diff_thr = 0.1;     // a neighbour whose mean differs by more than this is not level
  int max_n_mean_diff_cells = 70; // at most this many such neighbours
  double beta = 0.9;              // hysteresis of each cell over the hover's grids
  double can_land_thr = 0.4;      // a cell whose hysteresis exceeds this can be landed on
  int smoothing_land_cell = 6;    // the landing patch: a disk of this radius in cells
  int hover_grids = 21;           // grids of one hover the hysteresis sees (its loiter: |seq - start| <= 20)
  static Px4SlpParams preset(const std::string& name);  // "px4-default" (.cfg), "px4-sim" (slpn.yaml)
  static const ParamTable<Px4SlpParams>& table();
  void validate() const;
};

// One grid of the planner, row = y, column = x (index 0 at the grid's minimum corner).
struct Px4SlpGrid {
  int cells = 0;                  // per side
  double cell_m = 0.25;
  Eigen::Vector2d min_W = Eigen::Vector2d::Zero();  // the grid's corner in the world (x, y)
  cv::Mat count, mean, variance;  // CV_32SC1, CV_64FC1, CV_64FC1 (population variance)
  cv::Mat land;                   // CV_8UC1, 1 = landable
};

// The planner's steps, each on its own (its unit tests drive them one by one).
// Bins the points whose x and y lie strictly inside the grid centred on (centre_x, centre_y) (Welford
// mean and variance of z per cell).
Px4SlpGrid binPointCloud(const std::vector<Eigen::Vector3d>& points_W, const Eigen::Vector2d& centre_W, double grid_size_m,
                         double cell_size_m);
// mean and variance <- alpha * previous + (1 - alpha) * current, cell by cell.
void combineGrids(Px4SlpGrid& current, const Px4SlpGrid& previous, double alpha);
// The landability of every cell (fills grid.land).
void landableCells(Px4SlpGrid& grid, const Px4SlpParams& params);
// The landing spot: the first patch centre (column, row) whose disk of radius smoothing_land_cell is
// landable throughout in `can_land` (CV_8UC1), in the waypoint generator's order; every such centre
// in that order when all is set.
std::vector<cv::Point> landingPatches(const cv::Mat& can_land, int radius_cells, bool all = false);

class Px4SlpDetector final : public Detector {
 public:
  explicit Px4SlpDetector(const Px4SlpParams& params = Px4SlpParams());
  std::string name() const override { return "px4slp"; }
  ParamList params() const override;
  // One hover over the frame's view: its cloud binned, hover_grids grids of it through the filter and
  // the hysteresis, then the patch search. Candidates: the chosen spot first, then the other landable
  // patches in search order (up to max_sites).
  DetectorOutput run(const DetectorFrame& frame) override;
  double uavRadius() const override { return params_.common.uav_radius_m; }
  double minSafeScore() const override { return params_.common.min_safe_score; }
  const Px4SlpGrid& lastGrid() const { return grid_; }
  const cv::Mat& hysteresis() const { return hysteresis_; }  // CV_64FC1 over the grid

 private:
  Px4SlpParams params_;
  Px4SlpGrid grid_;
  cv::Mat hysteresis_, map_;
};

// ---------------------------------------------------------------- Hinzmann et al. 2018
inline constexpr int kTextureFeatureCount = 22;
// 22 texture features of an RGB patch: HSV mean and std (6), Sobel magnitude mean and std (2), uniform
// LBP(8,1) histogram (10), GLCM (8 grey levels, 1 px, 0 and 90 deg averaged): contrast, homogeneity,
// energy, correlation (4).
std::vector<float> textureFeatures(const cv::Mat& rgb, const cv::Rect& patch);

// Binary random forest (OpenCV ml RTrees): p(landable) = share of trees voting landable.
class TextureClassifier {
 public:
  static constexpr int kModelVersion = 1;
  TextureClassifier();
  ~TextureClassifier();
  // samples: rows of kTextureFeatureCount floats; labels 1 landable, 0 not. Fixed seed.
  void train(const cv::Mat& samples, const std::vector<int>& labels, int trees = 50, int max_depth = 12);
  float probability(const std::vector<float>& features) const;
  bool trained() const;
  // Versioned model file (cv::FileStorage): IoError-like std::runtime_error naming the file on a bad
  // or foreign file.
  void save(const std::string& path) const;
  static TextureClassifier load(const std::string& path);

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

struct HinzmannParams {
  CommonParams common;
  int patch_px = 32;               // texture patches of this size (20 x 15 at 640 x 480)
  double p_min = 0.5;              // promising when p(landable) reaches this
  int stride_px = 8;               // candidate centres inside promising regions
  double theta_max_rad = 0.2617993877991494;  // 15 deg: h_s = theta / theta_max
  double r_max_m = 0.05;           // h_r = roughness / r_max
  double approach_height_m = 2.0;  // h_a: the approach point above the site
  double obstacle_above_m = 0.1;   // points this far above the site plane are obstacles
  double d_c_m = 1.0;              // clearance falloff
  double w_s = 0.4, w_r = 0.4, w_o = 0.2;  // hazard weights
  int obstacle_stride_px = 4;      // obstacle points sampled on this pixel grid
  static const ParamTable<HinzmannParams>& table();
  void validate() const;
};

class HinzmannDetector final : public Detector {
 public:
  // Without a trained classifier every patch counts as promising and outputs are flagged degraded.
  HinzmannDetector(const HinzmannParams& params, TextureClassifier classifier);
  std::string name() const override { return "hinzmann"; }
  ParamList params() const override;
  DetectorOutput run(const DetectorFrame& frame) override;
  double uavRadius() const override { return params_.common.uav_radius_m; }
  double minSafeScore() const override { return params_.common.min_safe_score; }
  bool degraded() const { return degraded_; }
  // Every centre of the last frame that passed slope, roughness and approach, before NMS.
  const std::vector<Candidate>& acceptedCentres() const { return accepted_; }

 private:
  HinzmannParams params_;
  TextureClassifier classifier_;
  bool degraded_ = false;
  cv::Mat p_land_, map_;
  std::vector<Candidate> accepted_;
};

// Training patches of one frame: features of its RGB patches, labelled by the semantic image (1: at
// least 80 % Terrain or Flora, 0: at least 80 % other classes; mixed patches and patches with Sky are
// dropped). Appends to samples (CV_32F rows) and labels.
void collectTrainingPatches(const cv::Mat& rgb, const cv::Mat& semantic, int patch_px, cv::Mat& samples,
                            std::vector<int>& labels);

// The registry entries (autoland/detectors/all.hpp registers them): each beside its method.
DetectorInfo parkDetectorInfo();
DetectorInfo forsterDetectorInfo();
DetectorInfo hinzmannDetectorInfo();  // config.files["model"]: the texture forest (degraded without)
DetectorInfo px4slpDetectorInfo();    // presets px4-default, px4-sim

}  // namespace autoland::baselines
