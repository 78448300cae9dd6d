// autoland eval | eval truth | eval regress
#include "cli.hpp"

#include <autoland/base/check.hpp>
#include <autoland/base/files.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/eval/merge.hpp>
#include <autoland/eval/page.hpp>
#include <autoland/eval/regress.hpp>
#include <autoland/eval/shard.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/io/params_file.hpp>
#include <autoland/jobs/states.hpp>
#include <autoland/scenes/scene.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

namespace autoland::cli {

namespace {

struct EvalOptions {
  eval::EvalJob job;
  std::string dataset, out, scenes;
  std::string methods = "mittal,park,forster,hinzmann";
  std::vector<std::string> presets;  // METHOD=PRESET
  std::string model;
  std::vector<std::string> params;   // METHOD=PARAMS.json
  std::string depth = "truth", pose = "truth";
  double sigma_d_px = 0.0;
  std::string shard, truth_cache;
};

void printSummaries(const eval::EvalResult& r);

int runEval(EvalOptions& o) {
  if (o.dataset.empty() || o.out.empty()) throw std::invalid_argument("--dataset and --out are required (see --help)");
  eval::EvalJob& job = o.job;
  job.dataset = o.dataset;
  job.out = o.out;
  job.scenes_dir = o.scenes;
  job.methods = splitList(o.methods);
  for (const auto& m : job.methods) detectors::registry().info(eval::entryMethod(m));  // an unknown method is named with the known ones
  job.sources.clear();
  for (const std::string& d : splitList(o.depth)) {
    for (const std::string& p : splitList(o.pose)) {
      job.sources.push_back(io::FrameSource::parse(d, p));
      job.sources.back().sigma_d_px = o.sigma_d_px;
    }
  }
  const auto listed = [&](const std::string& m) {
    if (std::find(job.methods.begin(), job.methods.end(), m) == job.methods.end()) {
      throw std::invalid_argument("'" + m + "' is configured but not in --methods");
    }
  };
  for (const auto& p : o.presets) {
    const auto [m, v] = splitPair(p, "--preset", "METHOD=PRESET");
    listed(m);
    job.configs[m].preset = v;
  }
  for (const auto& p : o.params) {
    const auto [m, v] = splitPair(p, "--params", "METHOD=PARAMS.json");
    listed(m);
    job.configs[m].overrides = io::readParamsFile(v);
  }
  if (!o.model.empty()) {
    // The model goes to every listed method that reads one.
    bool used = false;
    for (const auto& m : job.methods) used |= setModelFile(eval::entryMethod(m), o.model, job.configs[m].files, true);
    if (!used) throw std::invalid_argument("--model: none of the methods reads a model file");
  }
  std::string last;
  auto progress = [&](const std::string& stage, int i, int n) {
    if (stage != last) endProgress();  // each stage keeps its own line
    last = stage;
    showProgress("[eval] %s %d/%d", stage.c_str(), i + 1, n);
  };
  job.truth_cache = o.truth_cache;
  if (!o.shard.empty()) {
    job.shard = io::ShardSpec::parse(o.shard);
    const auto s = eval::runEvalShard(job, progress);
    endProgress();
    std::cout << "shard " << job.shard.k << "/" << job.shard.n << ": " << s.frames << " frames (" << s.skipped << " recorded before), "
              << s.records << " records written, " << s.truth_computed << " ground truth(s) computed -> " << s.dir.string()
              << "\nwhen every shard is done: autoland eval merge " << job.out.string() << "\n";
    return 0;
  }
  const auto r = eval::runEval(job, progress);
  endProgress();
  printSummaries(r);
  return 0;
}

struct MergeCliOptions {
  std::string dir;
};

int runMerge(const MergeCliOptions& o) {
  std::string last;
  auto progress = [&](const std::string& stage, int i, int n) {
    if (stage != last) endProgress();
    last = stage;
    showProgress("[eval merge] %s %d/%d", stage.c_str(), i + 1, n);
  };
  const auto r = eval::mergeEval(o.dir, {}, progress);
  endProgress();
  printSummaries(r);
  return 0;
}

void printSummaries(const eval::EvalResult& r) {
  for (const auto& s : r.summaries) {
    std::printf("%-22s %4d frames  top-1 safe %.3f [%.3f, %.3f]  top-5 %.3f  top-1 cluster %.3f  AP %.3f  %.2f ms/frame\n",
                s.method.c_str(), s.frames, s.top1.value, s.top1.lo, s.top1.hi, s.top5.value, s.seq_top1.value, s.ap.value, s.ms_median);
  }
  std::cout << "report: " << r.report.string() << "\n";
}

struct RegressOptions {
  std::string golden;
  std::vector<std::string> sites;
  bool update = false;
  eval::RegressTolerance tol;
};

int runRegress(const RegressOptions& o, const CLI::App& cmd) {
  checkPositive("eval regress", "--position-tol", o.tol.position_m);
  checkRange("eval regress", "--score-tol", o.tol.score, 0, std::numeric_limits<double>::infinity());
  std::vector<eval::SiteSet> current;
  for (const auto& s : o.sites) current.push_back(eval::readSitesJson(s));
  const auto tolerance = [&](eval::RegressTolerance t) {
    if (cmd.count("--position-tol")) t.position_m = o.tol.position_m;
    if (cmd.count("--score-tol")) t.score = o.tol.score;
    return t;
  };
  if (o.update) {
    eval::compareSites(current, current, o.tol);  // refuses two sets of one method and scene
    eval::Golden g;
    if (std::filesystem::exists(o.golden)) g.tolerance = eval::readGolden(o.golden).tolerance;
    g.tolerance = tolerance(g.tolerance);
    g.sets = current;
    eval::writeGolden(g, o.golden);
    std::size_t n = 0;
    for (const auto& s : current) n += s.sites.size();
    std::cout << "golden " << o.golden << " rewritten: " << current.size() << " set(s), " << n << " sites\n";
    return 0;
  }
  const eval::Golden g = eval::readGolden(o.golden);
  const eval::RegressTolerance use = tolerance(g.tolerance);
  const auto rep = eval::compareSites(g.sets, current, use);
  for (const auto& l : rep.lines) std::cout << l << "\n";
  if (!rep.pass()) {
    return fail("eval regress", std::to_string(rep.differences) + " difference(s) against " + o.golden +
                                    " (listed on stdout; --update rewrites the golden file on purpose)");
  }
  std::cout << "sites match " << o.golden << " (position " << use.position_m << " m, score " << use.score << ")\n";
  return 0;
}

struct TruthOptions {
  eval::TruthParams params;
  std::string scene, out;
};

int runTruth(const TruthOptions& o) {
  o.params.validate();
  const std::filesystem::path ply = std::filesystem::path(o.scene) / "scene.ply";
  if (!std::filesystem::exists(ply)) throw IoError(ply.string() + ": no such file (is this a scene directory?)");
  const auto m = eval::computeLandability(scenes::readScenePly(ply), o.params);
  const std::filesystem::path out = o.out.empty() ? std::filesystem::path(o.scene) / "truth" : std::filesystem::path(o.out);
  eval::writeLandability(m, out);
  std::cout << "truth: " << m.landable.cols << "x" << m.landable.rows << " cells of " << o.params.cell_m << " m, "
            << cv::countNonZero(m.landable) << " landable, " << cv::countNonZero(m.mission) << " mission-relevant -> " << out.string()
            << "\n";
  return 0;
}

struct StatesOptions {
  jobs::StatesJob job;
  std::string dataset, json, methods = "mittal,mittal+map";
  std::string depth = "truth", pose = "truth";
  double sigma_d_px = 0.0;
  std::vector<std::string> presets;  // METHOD=PRESET
};

std::string shareText(const jobs::SafeCount& c) {
  if (c.n == 0) return "-";
  return std::to_string(c.safe) + "/" + std::to_string(c.n) + " = " + eval::formatFixed(c.share, 3) + " [" +
         eval::formatFixed(c.lo, 3) + ", " + eval::formatFixed(c.hi, 3) + "]";
}

int runStates(StatesOptions& o) {
  jobs::StatesJob& job = o.job;
  job.dataset = o.dataset;
  job.methods = splitList(o.methods);
  for (const auto& m : job.methods) detectors::registry().info(eval::entryMethod(m));
  job.source = io::FrameSource::parse(o.depth, o.pose);
  job.source.sigma_d_px = o.sigma_d_px;
  for (const auto& p : o.presets) {
    const auto [m, v] = splitPair(p, "--preset", "METHOD=PRESET");
    if (std::find(job.methods.begin(), job.methods.end(), m) == job.methods.end()) {
      throw std::invalid_argument("'" + m + "' is configured but not in --methods");
    }
    job.configs[m].preset = v;
  }
  auto progress = [](const std::string& scene, int i, int n) { showProgress("[eval states] %s: frame %d/%d", scene.c_str(), i + 1, n); };
  const auto rows = jobs::runStatesJob(job, progress);
  endProgress();
  std::cout << "sites by state, safe in the truth (" << job.source.label() << "; Wilson " << eval::formatFixed(100.0 * job.level, 0)
            << " % intervals):\n";
  for (const auto& r : rows) {
    std::cout << "  " << r.method << " " << r.group << ": " << r.frames << " frames, top-1 safe " << shareText(r.top1) << "\n";
    for (const auto& [state, c] : r.by_state) std::cout << "    " << state << ": " << shareText(c) << "\n";
    if (r.claimed_safe.n > 0) std::cout << "    called resolved-safe in a frame: " << shareText(r.claimed_safe) << "\n";
  }
  if (!o.json.empty()) {
    jobs::writeStatesJson(rows, job, o.json);
    std::cout << "states: " << o.json << "\n";
  }
  return 0;
}

}  // namespace

void addEval(CLI::App& app, Commands& out) {
  auto eo = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand("eval", "Evaluate detectors against the scenes' exact geometry (metrics, report.html)");
  eval->require_subcommand(0, 1);
  eval->add_option("--dataset", eo->dataset, "Rendered dataset (scene meshes in it, or --scenes)");
  eval->add_option("--methods", eo->methods, "Comma-separated detectors; METHOD:PRESET adds one under a preset (mittal,mittal:real)")
      ->capture_default_str();
  eval->add_option("--depth", eo->depth, "Depth the detectors see: truth, stereo, or truth,stereo (each in turn)")->capture_default_str();
  eval->add_option("--pose", eo->pose, "Pose the detectors see: truth, estimated, or truth,estimated")->capture_default_str();
  eval->add_option("--sigma-d", eo->sigma_d_px, "Stereo depth's disparity noise (px), where dataset.json has no stereo.model.sigma_d_px")
      ->check(CLI::Range(0.001, 50.0));
  eval->add_option("--out", eo->out, "Output directory (metrics.json, metrics.csv, frames.csv, report.html)");
  eval->add_option("--scenes", eo->scenes, "Directory of scene directories (<DIR>/<scene_id>/scene.ply)");
  eval->add_option("--preset", eo->presets, "METHOD=PRESET, e.g. mittal=sim (repeatable)");
  eval->add_option("--params", eo->params, "METHOD=PARAMS.json from autoland tune (repeatable)");
  eval->add_option("--model", eo->model, "Model file of the learned methods (hinzmann: from autoland train hinzmann)");
  eval->add_option("--max-frames", eo->job.max_frames, "Only the first N frames of each scene (0 = all)")->check(CLI::Range(0, 100000000));
  eval->add_option("--resamples", eo->job.resamples, "Bootstrap resamples")->check(CLI::Range(1, 1000000))->capture_default_str();
  eval->add_option("--seed", eo->job.seed, "Bootstrap seed")->capture_default_str();
  eval->add_option("--examples", eo->job.examples, "Example frames in the report")->check(CLI::Range(0, 20))->capture_default_str();
  eval->add_option("--surface-tolerance", eo->job.surface_tolerance_m, "A site further than this off the top surface is not safe (m)")
      ->capture_default_str();
  eval->add_option("--uav-radius", eo->job.truth.uav_radius_m, "UAV radius R of the ground truth")->capture_default_str();
  eval->add_option("--max-slope", eo->job.truth.max_slope_deg, "Steepest landable plane of the ground truth (deg)")->capture_default_str();
  eval->add_option("--roughness", eo->job.truth.roughness_m, "Roughness limit of the ground truth (m)")->capture_default_str();
  eval->add_option("--shard", eo->shard, "K/N: evaluate the frames i with i mod N = K-1 into OUT/shards (then: eval merge OUT)");
  eval->add_flag("--restart", eo->job.restart, "Discard the earlier records in OUT (of this shard) and start over");
  eval->add_option("--truth-cache", eo->truth_cache, "Ground-truth cache shared by shards and runs (default: OUT/truth-cache)");
  out.push_back({eval, "eval", [eo] { return runEval(*eo); }});

  auto mo = std::make_shared<MergeCliOptions>();
  CLI::App* merge = eval->add_subcommand("merge", "Join the shards of an evaluation (eval --shard K/N) into its metrics and report");
  merge->add_option("dir", mo->dir, "The --out of the shards")->required();
  out.push_back({merge, "eval merge", [mo] { return runMerge(*mo); }});

  auto ro = std::make_shared<RegressOptions>();
  CLI::App* regress = eval->add_subcommand("regress", "Compare sites.json files with a golden file of scored sites");
  regress->add_option("--golden", ro->golden, "Golden file (autoland-golden-sites)")->required();
  regress->add_option("--sites", ro->sites, "sites.json of detect or eval (repeatable)")->required();
  regress->add_flag("--update", ro->update, "Rewrite the golden file from these sites, on purpose");
  regress->add_option("--position-tol", ro->tol.position_m, "Largest move of a site (m; default: the golden file's)");
  regress->add_option("--score-tol", ro->tol.score, "Largest score change (default: the golden file's)");
  out.push_back({regress, "eval regress", [ro, regress] { return runRegress(*ro, *regress); }});

  auto to = std::make_shared<TruthOptions>();
  CLI::App* truth = eval->add_subcommand("truth", "Ground-truth landability map of a scene (images and truth.json)");
  truth->add_option("scene_dir", to->scene, "Scene directory (scene.ply)")->required();
  truth->add_option("--out", to->out, "Output directory (default: SCENE_DIR/truth)");
  truth->add_option("--cell", to->params.cell_m, "Grid spacing in metres")->capture_default_str();
  truth->add_option("--uav-radius", to->params.uav_radius_m, "UAV radius R in metres")->capture_default_str();
  truth->add_option("--margin", to->params.margin_m, "Added to R for the footprint")->capture_default_str();
  truth->add_option("--max-slope", to->params.max_slope_deg, "Steepest landable plane, degrees")->capture_default_str();
  truth->add_option("--roughness", to->params.roughness_m, "Largest deviation from the plane, metres")->capture_default_str();
  out.push_back({truth, "eval truth", [to] { return runTruth(*to); }});

  auto so = std::make_shared<StatesOptions>();
  CLI::App* states = eval->add_subcommand("states", "How often the states of the methods' sites (resolved-safe, unresolved, resolved-unsafe) are right");
  states->add_option("--dataset", so->dataset, "Dataset (a rendered one with its scene meshes, or an analytic one)")->required();
  states->add_option("--methods", so->methods, "Comma-separated detectors (METHOD:PRESET for a preset)")->capture_default_str();
  states->add_option("--preset", so->presets, "METHOD=PRESET (repeatable)");
  states->add_option("--depth", so->depth, "Depth the detectors see: truth or stereo")->check(CLI::IsMember({"truth", "stereo"}))->capture_default_str();
  states->add_option("--pose", so->pose, "Pose the detectors see: truth or estimated")->check(CLI::IsMember({"truth", "estimated"}))->capture_default_str();
  states->add_option("--sigma-d", so->sigma_d_px, "Stereo depth's disparity noise (px), where dataset.json has no stereo.model.sigma_d_px")
      ->check(CLI::Range(0.001, 50.0));
  states->add_option("--max-frames", so->job.max_frames, "Only the first N frames of each scene (0 = all)")->check(CLI::Range(0, 100000000));
  states->add_option("--level", so->job.level, "Level of the Wilson intervals")->check(CLI::Range(0.5, 0.9999))->capture_default_str();
  states->add_option("--surface-tolerance", so->job.surface_tolerance_m, "A site further than this off the top surface is not safe (m)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  states->add_option("--json", so->json, "Write the counts as states.json here");
  out.push_back({states, "eval states", [so] { return runStates(*so); }});
}

}  // namespace autoland::cli
