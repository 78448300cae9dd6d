#include <autoland/config.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/datasets/render_job.hpp>
#include <autoland/datasets/renderer.hpp>
#include <autoland/io/dataset.hpp>
#include <autoland/base/files.hpp>
#include <autoland/scenes/scene.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

ShardSpec ShardSpec::parse(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&]() { return std::invalid_argument("--shard wants K/N with 1 <= K <= N, got '" + text + "'"); };
  if (slash == std::string::npos) throw bad();
  ShardSpec s;
  try {
    std::size_t used_k = 0, used_n = 0;
    const std::string ks = text.substr(0, slash), ns = text.substr(slash + 1);
    s.k = std::stoi(ks, &used_k);
    s.n = std::stoi(ns, &used_n);
    if (used_k != ks.size() || used_n != ns.size()) throw bad();
  } catch (const std::invalid_argument&) {
    throw bad();
  } catch (const std::out_of_range&) {
    throw bad();
  }
  if (s.n < 1 || s.n > 1000000 || s.k < 1 || s.k > s.n) throw bad();
  return s;
}

Placement planViews(const EmbreeRenderer& renderer, const scenes::Scene& scene, const Sweep& sweep, int positions,
                    std::uint64_t seed, double clearance_m, double margin_m) {
  if (positions < 1 || positions > 100000) throw std::invalid_argument("positions must be 1 to 100000");
  Eigen::AlignedBox3f ground;
  for (const auto& o : scene.objects()) {
    if (o.class_id != static_cast<std::uint8_t>(SemanticClass::kTerrain)) continue;
    for (std::size_t t = o.first_triangle; t < o.first_triangle + o.triangle_count; ++t) {
      for (int c = 0; c < 3; ++c) ground.extend(scene.vertices()[scene.triangles()[t][c]]);
    }
  }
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
      const double h0 = renderer.terrainHeight(x, y);
      if (!std::isfinite(h0)) continue;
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
  const fs::path ply = job.scene_dir / "scene.ply", recipe = job.scene_dir / "scene.json";
  if (!fs::exists(ply) || !fs::exists(recipe)) {
    throw IoError(job.scene_dir.string() + " is not a scene directory (scene.ply and scene.json are needed)");
  }
  const scenes::Scene scene = scenes::readScenePly(ply);
  const std::string scene_json = readTextFile(recipe);
  const scenes::SceneRecipe recipe_read = scenes::readSceneRecipe(recipe);
  // Materials from the recipe's object kinds.
  std::vector<Material> materials(scene.objects().size() + 1, Material::kSoil);
  for (const auto& o : recipe_read.objects) {
    if (o.instance > 0 && static_cast<std::size_t>(o.instance) < materials.size()) materials[o.instance] = materialFor(o.class_id, o.kind);
  }
  LightSettings light;
  const EmbreeRenderer embree(scene, materials, light, job.isa);
  std::unique_ptr<EglRenderer> egl;
  if (job.backend == "egl") egl = std::make_unique<EglRenderer>(scene, light);
  const FrameRenderer& renderer = egl ? static_cast<const FrameRenderer&>(*egl) : embree;

  const Placement placement = planViews(embree, scene, sweep, job.positions, job.seed);
  if (placement.views.empty()) throw std::invalid_argument("the sweep leaves no valid view (every camera is too close to geometry)");

  ojson extra;
  extra["git_revision"] = AUTOLAND_GIT_REVISION;
  extra["seed"] = job.seed;
  extra["sweep"] = {{"name", sweep.name}, {"heights_m", sweep.heights_m}, {"tilts_deg", sweep.tilts_deg},
                    {"pans_deg", sweep.pans_deg}, {"positions", job.positions}, {"clearance_m", 2.0}};
  extra["renderer"] = {{"backend", job.backend}, {"embree_isa", embree.isa()}, {"embree_build_quality", embree.buildQuality()},
                       {"embree_version", embree.embreeVersion()},
                       {"sun_azimuth_deg", light.sun_azimuth_deg}, {"sun_elevation_deg", light.sun_elevation_deg},
                       {"shadows", job.backend == "embree" && light.shadows}};
  extra["placement"] = {{"views", placement.views.size()}, {"positions_moved", placement.positions_moved},
                        {"views_dropped", placement.views_dropped}, {"notes", placement.notes}};
  io::DatasetWriter writer(job.out, job.camera, std::string("autoland ") + AUTOLAND_VERSION_STRING, extra.dump());
  const std::string scene_id = job.scene_id.empty() ? fs::absolute(job.scene_dir).lexically_normal().filename().string() : job.scene_id;
  const std::vector<std::string> done_ids =
      writer.beginScene(scene_id, scene_json, true, job.shard.whole() ? std::string() : job.shard.tag());
  const std::set<std::string> done(done_ids.begin(), done_ids.end());
  // The scene's mesh travels with the dataset, so that evaluation finds its ground truth there.
  const fs::path mesh_copy = job.out / scene_id / "scene.ply";
  if (!fs::exists(mesh_copy) || fs::file_size(mesh_copy) != fs::file_size(ply)) {
    writeFileAtomic(mesh_copy, readTextFile(ply));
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
      FrameImages frame;
      renderer.render(job.camera, v.T_W_C, frame);
      const io::FrameRecord rec = io::viewRecord(v.position, v.x_m, v.y_m, v.height_m, v.tilt_deg, v.pan_deg, v.T_W_C);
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
  return summary;
}

}  // namespace autoland::datasets
