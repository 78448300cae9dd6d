// `autoland eval states`: how often each state a method gives its sites is right in the truth (docs/eval.md,
// "Site states"). Every scene's frames are run in order through each method; every site a frame lists (and every
// one it refuses: the terrain map's resolved-unsafe sites) is judged with eval::judgeSite (jobs::siteJudgeOf: the
// scene's mesh, or an analytic world's exact geometry). A site counts once per scene, under its latest state, at
// its place on the map's lattice (a site called resolved-safe in any frame counts as a resolved-safe claim
// besides). Also each frame's top-1, so that a map's proposals compare with a per-frame detector's. Counts with
// Wilson intervals, overall and by the frames' height.
#pragma once

#include <autoland/core/detector.hpp>
#include <autoland/eval/truth.hpp>
#include <autoland/io/dataset.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace autoland::jobs {

struct StatesJob {
  std::filesystem::path dataset;
  std::vector<std::string> methods = {"mittal+map"};  // registered methods, METHOD:PRESET for a preset
  std::map<std::string, DetectorConfig> configs;       // per entry
  io::FrameSource source;
  eval::TruthParams truth;
  double surface_tolerance_m = 0.10;  // on truth depth and pose; off the truth, as eval: the top surface under x, y
  int max_frames = 0;        // per scene, 0 = all
  double level = 0.95;       // of the Wilson intervals
};

// n sites, `safe` of them safe in the truth, and the Wilson interval of the share.
struct SafeCount {
  int n = 0, safe = 0;
  double share = 0.0, lo = 0.0, hi = 0.0;  // NaN without sites
};

struct StatesRow {
  std::string method;  // the entry
  std::string group;   // "all" or "h<height>"
  int frames = 0, frames_with_sites = 0;
  SafeCount top1;                 // each frame's best site
  SafeCount claimed_safe;         // sites called resolved-safe in at least one frame
  std::map<std::string, SafeCount> by_state;  // by siteStateName: each site under its latest state
};

using StatesProgress = std::function<void(const std::string& stage, int done, int total)>;
std::vector<StatesRow> runStatesJob(const StatesJob& job, const StatesProgress& progress = {});

// states.json (format "autoland-states", version 1): the job's source and truth, and every row.
void writeStatesJson(const std::vector<StatesRow>& rows, const StatesJob& job, const std::filesystem::path& path);

}  // namespace autoland::jobs
