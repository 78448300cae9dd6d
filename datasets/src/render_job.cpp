#include <autoland/config.hpp>
#include <autoland/base/revision.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/datasets/render_job.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/datasets/sensor_description.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/io/sensor_json.hpp>
#include <autoland/base/files.hpp>
#include <autoland/base/rng.hpp>
#include <autoland/scenes/scene.hpp>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace autoland::datasets {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

Sweep Sweep::paper() {
  Sweep s;
  s.name = "paper";
  for (int h = 10; h <= 30; h += 5) s.heights_m.push_back(h);
  for (int t = 0; t <= 55; t += 5) s.tilts_deg.push_back(t);
  for (int p = 0; p <= 315; p += 45) s.pans_deg.push_back(p);
  return s;
}

Sweep Sweep::quick() {
  Sweep s;
  s.name = "quick";
  s.heights_m = {15, 25};
  s.tilts_deg = {0, 30};
  s.pans_deg = {0, 90};
  return s;
}

Sweep Sweep::byName(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "quick") return quick();
  throw std::invalid_argument("unknown sweep '" + name + "' (expected paper or quick)");
}

Placement planViews(const EmbreeRenderer& renderer, const scenes::Scene& scene, const Sweep& sweep, int positions,
                    std::uint64_t seed, double clearance_m, double margin_m) {
  if (positions < 1 || positions > 100000) throw std::invalid_argument("positions must be 1 to 100000");
  const Eigen::AlignedBox3f ground = scene.bounds(SemanticClass::kTerrain);
  if (ground.isEmpty()) throw std::invalid_argument("the scene has no Terrain to place cameras over");
  const double x0 = ground.min().x() + margin_m, x1 = ground.max().x() - margin_m;
  const double y0 = ground.min().y() + margin_m, y1 = ground.max().y() - margin_m;
  if (!(x1 > x0 && y1 > y0)) throw std::invalid_argument("the scene is too small for the placement margin");
  SplitMix64 rng(seed * 0xD1B54A32D192ED03ull + 5);
  Placement out;
  for (int pos = 0; pos < positions; ++pos) {
    std::vector<bool> height_ok;
    int best_ok = -1, draws = 0;
    double bx = 0, by = 0, bh = 0;
    std::vector<bool> best_heights;
    for (int attempt = 0; attempt < 21; ++attempt) {
      ++draws;
      const double x = rng.uniform(x0, x1), y = rng.uniform(y0, y1);
      // Heights above the bare ground; where a survey shows none (canopy, roofs, unclassified returns), above the
      // surface seen from above.
      double h0 = renderer.terrainHeight(x, y);
      if (!std::isfinite(h0) && !renderer.surfaceBelow(x, y, &h0, nullptr)) continue;
      height_ok.clear();
      int ok = 0;
      for (double h : sweep.heights_m) {
        const bool clear = renderer.clearOfGeometry({x, y, h0 + h}, clearance_m);
        height_ok.push_back(clear);
        ok += clear;
      }
      if (ok > best_ok) {
        best_ok = ok;
        bx = x;
        by = y;
        bh = h0;
        best_heights = height_ok;
      }
      if (ok == static_cast<int>(sweep.heights_m.size())) break;
    }
    if (best_ok < 0) throw std::invalid_argument("no camera position found over terrain");
    if (draws > 1) {
      ++out.positions_moved;
      out.notes.push_back("position " + std::to_string(pos) + " moved (" + std::to_string(draws - 1) +
                          " draws too close to geometry)");
    }
    if (best_ok < static_cast<int>(sweep.heights_m.size())) {
      out.notes.push_back("position " + std::to_string(pos) + ": views at " +
                          std::to_string(sweep.heights_m.size() - best_ok) + " height(s) dropped for the clearance");
    }
    for (std::size_t hi = 0; hi < sweep.heights_m.size(); ++hi) {
      for (double tilt : sweep.tilts_deg) {
        for (double pan : sweep.pans_deg) {
          if (!best_heights[hi]) {
            ++out.views_dropped;
            continue;
          }
          ViewPlan v;
          v.position = pos;
          v.x_m = bx;
          v.y_m = by;
          v.height_m = sweep.heights_m[hi];
          v.tilt_deg = tilt;
          v.pan_deg = pan;
          v.frame_id = io::makeFrameId(pos, v.height_m, tilt, pan);
          v.T_W_C = cameraPoseFromMount({bx, by, bh + v.height_m}, degToRad(tilt), degToRad(pan));
          out.views.push_back(v);
        }
      }
    }
  }
  std::sort(out.views.begin(), out.views.end(), [](const ViewPlan& a, const ViewPlan& b) { return a.frame_id < b.frame_id; });
  return out;
}

Material materialFor(std::uint8_t class_id, const std::string& kind) {
  switch (static_cast<SemanticClass>(class_id)) {
    case SemanticClass::kTerrain: return kind == "grass" ? Material::kGrass : Material::kSoil;
    case SemanticClass::kTrees: return kind.find("tree") != std::string::npos ? Material::kFoliage : Material::kBark;
    case SemanticClass::kFlora: return Material::kGrass;
    case SemanticClass::kRoads: return kind == "sidewalk" ? Material::kConcrete : Material::kAsphalt;
    case SemanticClass::kRocks: return kind.find("rubble") != std::string::npos || kind.find("debris") != std::string::npos ? Material::kRubble : Material::kRock;
    case SemanticClass::kHouses:
      // Intact buildings have smooth roofs; collapsed ones, slabs and piles are rubble.
      if (kind == "house_flat" || kind == "house_pitched" || kind.rfind("roof", 0) == 0) return Material::kRoof;
      return kind.find("collapse") != std::string::npos || kind.find("rubble") != std::string::npos || kind == "slab" ||
                     kind.find("debris") != std::string::npos
                 ? Material::kRubble
                 : Material::kConcrete;
    case SemanticClass::kCars: return Material::kPaint;
    case SemanticClass::kOther: return Material::kMetal;
    default: return Material::kSoil;
  }
}

std::vector<Material> sceneMaterials(const scenes::Scene& scene, const scenes::SceneRecipe& recipe) {
  std::vector<Material> materials(scene.objects().size() + 1, Material::kSoil);
  for (const auto& o : recipe.objects) {
    if (o.instance > 0 && static_cast<std::size_t>(o.instance) < materials.size()) materials[o.instance] = materialFor(o.class_id, o.kind);
  }
  return materials;
}

std::string stereoMethod(const RenderJob& job) {
  if (job.stereo == "auto") return job.backend == "egl" ? "none" : "sgbm";
  if (job.stereo != "sgbm" && job.stereo != "model" && job.stereo != "none") {
    throw std::invalid_argument("--stereo must be sgbm, model, none or auto, got '" + job.stereo + "'");
  }
  if (job.stereo != "none" && job.backend == "egl") {
    throw std::invalid_argument("--stereo " + job.stereo + " needs --backend embree (the egl backend renders no texture to match)");
  }
  return job.stereo;
}

namespace {

// A frame's own seed: the job's seed and its frame_id (FNV-1a), the same whichever shard renders it.
std::uint64_t frameSeed(std::uint64_t seed, const std::string& frame_id) {
  std::uint64_t h = 1469598103934665603ull ^ (seed * 0x9E3779B97F4A7C15ull);
  for (unsigned char c : frame_id) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

namespace {

// The stereo camera of a job: how depth_stereo is made, and the matcher and its model for the rig. A rig whose
// disparity at the sweep's largest height is under 1 px is refused (with --force: a warning).
struct StereoSetup {
  std::string method;
  double top_m = 0.0;  // the sweep's largest height
  sensor::SgbmSettings sgbm;
  sensor::StereoModel model;
};

StereoSetup stereoSetup(const RenderJob& job, const Sweep& sweep, std::vector<std::string>& warnings) {
  StereoSetup st;
  st.method = stereoMethod(job);
  job.rig.validate();
  if (!(job.clearance_m >= 0.5 && job.clearance_m <= 100.0)) throw std::invalid_argument("--clearance must be 0.5 to 100 m");
  const double top = st.top_m = *std::max_element(sweep.heights_m.begin(), sweep.heights_m.end());
  if (st.method != "none") {
    const double d_top = job.rig.disparityPx(top, job.camera);
    if (d_top < 1.0) {
      char line[320];
      std::snprintf(line, sizeof(line),
                    "the rig's disparity at the sweep's largest height (%.0f m) is %.2f px, under 1 px: stereo depth there is "
                    "mostly noise (a longer --baseline-m than %.3g m, or --force)",
                    top, d_top, job.rig.baseline_m);
      if (!job.force) throw std::invalid_argument(line);
      warnings.emplace_back(line);
      if (job.warn) job.warn(line);
    }
    st.sgbm = sensor::SgbmSettings::forRig(job.rig, job.camera, job.clearance_m);
    st.sgbm.wls = job.sgbm_wls;
    st.model = sensor::StereoModel::forSettings(st.sgbm);
  }
  return st;
}

// dataset.json's sensor: the stereo camera as it ran, with the disparity at the sweep's largest height.
io::SensorDescription sensorOf(const RenderJob& job, const StereoSetup& st) {
  io::SensorDescription d = stereoSensorDescription(st.method, job.rig, job.camera, st.sgbm, st.model, job.clearance_m);
  if (d.hasStereo()) d.disparity_at_max_height_px = job.rig.disparityPx(st.top_m, job.camera);
  return d;
}

// The rest of dataset.json: the revision, the seed, the sweep, the renderer, the pose estimates' model, the warnings and
// the placement of the views.
ojson datasetExtra(const RenderJob& job, const Sweep& sweep, const EmbreeRenderer& embree, const LightSettings& light,
                   const Placement& placement, const std::vector<std::string>& warnings) {
  ojson extra;
  extra["git_revision"] = autoland::gitRevision();
  extra["seed"] = job.seed;
  extra["sweep"] = {{"name", sweep.name}, {"heights_m", sweep.heights_m}, {"tilts_deg", sweep.tilts_deg},
                    {"pans_deg", sweep.pans_deg}, {"positions", job.positions}, {"clearance_m", job.clearance_m}};
  extra["renderer"] = {{"backend", job.backend}, {"embree_isa", embree.isa()}, {"embree_build_quality", embree.buildQuality()},
                       {"embree_version", embree.embreeVersion()},
                       {"sun_azimuth_deg", light.sun_azimuth_deg}, {"sun_elevation_deg", light.sun_elevation_deg},
                       {"shadows", job.backend == "embree" && light.shadows}};
  if (job.pose_estimates) {
    const sensor::VioDriftModel& d = job.drift;
    extra["pose_estimates"] = {{"model", "VIO random walk per metre flown, GPS fixes fused per axis (Kalman)"},
                               {"position_rw_m_per_sqrt_m", d.position_rw_m_per_sqrt_m}, {"yaw_rw_deg_per_sqrt_m", d.yaw_rw_deg_per_sqrt_m},
                               {"gps", d.gps}, {"gps_sigma_m", d.gps_sigma_m}, {"gps_vertical_sigma_m", d.gps_vertical_sigma_m},
                               {"gps_period_s", d.gps_period_s}, {"speed_m_s", d.speed_m_s}, {"dwell_s", d.dwell_s},
                               {"path", "the views in frame_id order, from the first"}};
  }
  extra["warnings"] = warnings;
  extra["placement"] = {{"views", placement.views.size()}, {"positions_moved", placement.positions_moved},
                        {"views_dropped", placement.views_dropped}, {"notes", placement.notes}};
  return extra;
}

// A dataset keeps one sensor and one placement: resuming, sharding or adding a scene with other stereo,
// pose-estimate or clearance settings is refused (dataset.json would describe only the last run).
void refuseOtherSettings(const RenderJob& job, const ojson& extra, const io::SensorDescription& sensor_description) {
  if (fs::exists(job.out / "dataset.json")) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(readTextFile(job.out / "dataset.json"));
    } catch (const std::exception&) {
      old = nlohmann::json::object();  // unreadable: the writer rewrites it
    }
    if (old.is_object() && old.contains("scenes")) {
      nlohmann::json now = nlohmann::json::parse(extra.dump());
      now.update(nlohmann::json::parse(io::sensorToJson(sensor_description).dump()));
      const auto setting = [](const nlohmann::json& j, const char* key) {
        return j.contains(key) ? j.at(key) : nlohmann::json(key == std::string("stereo") ? nlohmann::json{{"method", "none"}} : nlohmann::json());
      };
      for (const char* key : {"stereo", "pose_estimates", "rig"}) {
        const nlohmann::json a = setting(old, key), b = setting(now, key);
        if (a == b) continue;
        // The keys that differ, by name (at most a few), not the whole objects.
        std::string which;
        const nlohmann::json patch = nlohmann::json::diff(a, b);
        for (std::size_t i = 0; i < patch.size() && i < 4; ++i) which += (i ? ", " : "") + patch[i].value("path", std::string("?"));
        if (patch.size() > 4) which += ", ...";
        throw std::invalid_argument((job.out / "dataset.json").string() + " was rendered with other " + key + " settings (" + which +
                                    " differ); render into it with the same ones, or into a new directory");
      }
      if (old.contains("sweep") && old["sweep"].contains("clearance_m") && old["sweep"]["clearance_m"] != now["sweep"]["clearance_m"]) {
        throw std::invalid_argument((job.out / "dataset.json").string() + " was rendered with --clearance " +
                                    old["sweep"]["clearance_m"].dump() + "; render into it with the same one, or into a new directory");
      }
    }
  }
}

// One view: its images, and with a stereo method the right camera's and the depth matched from the pair.
FrameImages renderView(const RenderJob& job, const FrameRenderer& renderer, const EmbreeRenderer& embree,
                       const StereoSetup& st, const ViewPlan& v) {
  FrameImages frame;
  renderer.render(job.camera, v.T_W_C, frame);
  if (st.method != "none") {
    const Eigen::Isometry3d T_W_R = job.rig.rightPose(v.T_W_C);
    FrameImages right;
    renderer.render(job.camera, T_W_R, right);
    frame.rgb_right = right.rgb;
    const std::uint64_t fseed = frameSeed(job.seed, v.frame_id);
    cv::Mat disparity;
    if (st.method == "sgbm") {
      disparity = sensor::matchSgbm(frame.rgb, frame.rgb_right, st.sgbm, fseed);
    } else {
      const cv::Mat visible = embree.visibleFrom(job.camera, v.T_W_C, frame.depth_m, T_W_R.translation());
      disparity = sensor::modelDisparity(frame.depth_m, frame.rgb, visible, job.rig, job.camera, st.model, fseed);
    }
    frame.depth_stereo_m = sensor::disparityToDepth(disparity, job.rig, job.camera);
  }
  return frame;
}

}  // namespace

RenderSummary runRenderJob(const RenderJob& job, const RenderProgress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  const Sweep sweep = Sweep::byName(job.sweep);
  if (job.positions < 1 || job.positions > 100000) {
    throw std::invalid_argument("--positions must be 1 to 100000, got " + std::to_string(job.positions));
  }
  if (job.backend != "embree" && job.backend != "egl") {
    throw std::invalid_argument("unknown backend '" + job.backend + "' (expected embree or egl)");
  }
  if (job.batch < 1 || job.batch > 1024) throw std::invalid_argument("batch must be 1 to 1024");
  job.camera.validate();
  std::vector<std::string> warnings;
  const StereoSetup st = stereoSetup(job, sweep, warnings);
  const std::string& stereo = st.method;
  if (job.pose_estimates) job.drift.validate();
  const fs::path ply = job.scene_dir / "scene.ply", recipe = job.scene_dir / "scene.json";
  if (!fs::exists(ply) || !fs::exists(recipe)) {
    throw IoError(job.scene_dir.string() + " is not a scene directory (scene.ply and scene.json are needed)");
  }
  scenes::Scene scene = scenes::readScenePly(ply);
  const std::string scene_json = readTextFile(recipe);
  const scenes::SceneRecipe recipe_read = scenes::readSceneRecipe(recipe);
  scenes::loadSceneTextures(scene, recipe_read, job.scene_dir);
  const std::vector<Material> materials = sceneMaterials(scene, recipe_read);
  LightSettings light;
  const EmbreeRenderer embree(scene, materials, light, job.isa);
  std::unique_ptr<EglRenderer> egl;
  if (job.backend == "egl") egl = std::make_unique<EglRenderer>(scene, light);
  const FrameRenderer& renderer = egl ? static_cast<const FrameRenderer&>(*egl) : embree;

  const Placement placement = planViews(embree, scene, sweep, job.positions, job.seed, job.clearance_m);
  if (placement.views.empty()) throw std::invalid_argument("the sweep leaves no valid view (every camera is too close to geometry)");

  const ojson extra = datasetExtra(job, sweep, embree, light, placement, warnings);
  const io::SensorDescription sensor_description = sensorOf(job, st);
  refuseOtherSettings(job, extra, sensor_description);
  io::DatasetWriter writer(job.out, job.camera, std::string("autoland ") + AUTOLAND_VERSION_STRING, sensor_description, extra.dump());
  const std::string scene_id = job.scene_id.empty() ? fs::absolute(job.scene_dir).lexically_normal().filename().string() : job.scene_id;
  const std::vector<std::string> done_ids =
      writer.beginScene(scene_id, scene_json, true, job.shard.whole() ? std::string() : job.shard.tag());
  const std::set<std::string> done(done_ids.begin(), done_ids.end());
  // The scene's mesh travels with the dataset, so that evaluation finds its ground truth there.
  const fs::path mesh_copy = job.out / scene_id / "scene.ply";
  if (!fs::exists(mesh_copy) || fs::file_size(mesh_copy) != fs::file_size(ply)) {
    writeFileAtomic(mesh_copy, readTextFile(ply));
  }

  // Estimates along the whole camera path, whichever shard renders a view.
  std::vector<sensor::PoseEstimate> estimates;
  if (job.pose_estimates) {
    std::vector<Eigen::Isometry3d> path;
    for (const ViewPlan& v : placement.views) path.push_back(v.T_W_C);
    estimates = sensor::estimatePoses(path, job.drift, job.seed);
  }

  std::vector<const ViewPlan*> todo;
  RenderSummary summary;
  summary.scene_id = scene_id;
  summary.views_dropped = placement.views_dropped;
  summary.positions_moved = placement.positions_moved;
  for (std::size_t i = 0; i < placement.views.size(); ++i) {
    if (!job.shard.owns(i)) continue;
    ++summary.planned;
    if (done.count(placement.views[i].frame_id)) {
      ++summary.skipped;
      continue;
    }
    todo.push_back(&placement.views[i]);
  }
  std::vector<io::EncodedFrame> batch;
  for (std::size_t start = 0; start < todo.size(); start += static_cast<std::size_t>(job.batch)) {
    const std::size_t end = std::min(todo.size(), start + static_cast<std::size_t>(job.batch));
    batch.assign(end - start, io::EncodedFrame());
    // Render, encode and write the files in parallel; list the frames in order, so the manifest is the
    // same as a one-thread run's. An exception in any view stops before its batch is listed.
    tbb::parallel_for(start, end, [&](std::size_t i) {
      const ViewPlan& v = *todo[i];
      const FrameImages frame = renderView(job, renderer, embree, st, v);
      io::FrameRecord rec = io::viewRecord(v.position, v.x_m, v.y_m, v.height_m, v.tilt_deg, v.pan_deg, v.T_W_C);
      if (!estimates.empty()) {
        const sensor::PoseEstimate& e = estimates[static_cast<std::size_t>(&v - placement.views.data())];  // its place on the path
        rec.has_estimate = true;
        rec.T_W_C_est = e.T_W_C_est;
        rec.time_s = e.time_s;
        rec.distance_m = e.distance_m;
      }
      batch[i - start] = io::encodeFrame(rec, frame);
      writer.writeFiles(batch[i - start]);
    });
    for (const io::EncodedFrame& f : batch) {
      writer.listFrame(f);
      ++summary.rendered;
    }
    if (progress) {
      progress(summary.skipped + summary.rendered, summary.planned,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
    }
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  summary.stereo = stereo;
  summary.warnings = warnings;
  return summary;
}

}  // namespace autoland::datasets
