// `autoland render`: the views of a sweep over a scene, rendered and written as a dataset in the
// conventions' format; resumable, shardable, deterministic.
#pragma once

#include <autoland/core/camera.hpp>
#include <autoland/io/shard.hpp>
#include <autoland/sensor/pose_drift.hpp>
#include <autoland/sensor/stereo.hpp>

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace autoland::scenes {
class Scene;
}

namespace autoland::datasets {

class EmbreeRenderer;

// The paper's sweep: tilt 0..55 step 5, pan 0..315 step 45, height 10..30 step 5 (480 views a position).
// quick: tilt {0, 30}, pan {0, 90}, height {15, 25} (8 views a position), for demos and CI.
struct Sweep {
  std::string name;
  std::vector<double> heights_m;
  std::vector<double> tilts_deg;
  std::vector<double> pans_deg;
  static Sweep paper();
  static Sweep quick();
  static Sweep byName(const std::string& name);  // throws std::invalid_argument
  std::size_t viewsPerPosition() const { return heights_m.size() * tilts_deg.size() * pans_deg.size(); }
};

using io::ShardSpec;  // --shard K/N (autoland/io/shard.hpp)

struct ViewPlan {
  int position = 0;
  double x_m = 0.0, y_m = 0.0, height_m = 0.0, tilt_deg = 0.0, pan_deg = 0.0;
  std::string frame_id;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
};

struct Placement {
  std::vector<ViewPlan> views;  // in frame_id order
  int positions_moved = 0;      // positions resampled to keep the clearance
  int views_dropped = 0;        // views left out because no position kept the clearance
  std::vector<std::string> notes;
};

// Positions sampled uniformly over the scene's ground (margin_m inside its edge) from the seed; a view's
// camera sits height_m above the bare terrain under it. A position where a camera would be closer than
// clearance_m to any geometry is resampled (up to 20 times), then its remaining bad views are dropped.
Placement planViews(const EmbreeRenderer& renderer, const scenes::Scene& scene, const Sweep& sweep,
                    int positions, std::uint64_t seed, double clearance_m = 2.0, double margin_m = 10.0);

struct RenderJob {
  std::filesystem::path scene_dir;
  std::filesystem::path out;
  std::string scene_id;          // default: the scene directory's name
  std::string sweep = "quick";
  int positions = 2;
  std::uint64_t seed = 1;
  ShardSpec shard;
  std::string backend = "embree";  // embree or egl
  std::string isa = "auto";
  PinholeCamera camera = PinholeCamera::defaultCamera();
  int batch = 8;                 // views rendered and encoded together (in parallel)
  // The stereo camera (docs/stereo.md): "sgbm" (OpenCV's matcher on the rendered pair), "model" (the
  // analytic model of it), "none" (no right camera), or "auto" (sgbm on embree, none on egl, which has
  // no texture to match).
  std::string stereo = "auto";
  sensor::StereoRig rig;
  double clearance_m = 2.0;      // nearest range a camera keeps to geometry (and the SGBM disparity range)
  bool sgbm_wls = false;         // ximgproc's WLS filter after SGBM
  bool force = false;            // go on with a rig under 1 px of disparity at the sweep's largest height
  bool pose_estimates = true;    // T_W_C_est along the camera path
  sensor::VioDriftModel drift;
  std::function<void(const std::string&)> warn;  // one line per warning (stderr in the CLI)
};

struct RenderSummary {
  std::string scene_id;
  std::size_t planned = 0;   // views of this shard
  std::size_t skipped = 0;   // already complete (resume)
  std::size_t rendered = 0;
  int positions_moved = 0;
  int views_dropped = 0;
  double seconds = 0.0;
  std::string stereo;            // the method used: sgbm, model, none
  std::vector<std::string> warnings;
};

// The one stereo method a job uses ("auto" resolved); std::invalid_argument on a bad name or pairing.
std::string stereoMethod(const RenderJob& job);

using RenderProgress = std::function<void(std::size_t done, std::size_t total, double seconds)>;

// Throws IoError (files, a full disk) or std::invalid_argument (parameters); what was written before
// stays valid: a frame is listed only when all of its files are complete.
RenderSummary runRenderJob(const RenderJob& job, const RenderProgress& progress = {});


}  // namespace autoland::datasets
