// `autoland tune`: a grid search over a detector's main parameters (its registry entry's tuning grid),
// judged with the evaluation's own judgement of a site (docs/eval.md): so that a method is tuned
// against the same criterion it is scored against.
#pragma once

#include <autoland/core/detector.hpp>
#include <autoland/eval/truth.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace autoland::jobs {

struct TuneResult {
  std::map<std::string, double> best;  // the overrides with the best safe-site rate
  double best_rate = 0.0;
  std::vector<std::pair<std::map<std::string, double>, double>> tried;  // every grid point and its rate
  std::size_t frames = 0;
};

// Whether a site of one scene of a dataset is safe by eval::judgeSite: against the landability map of the
// mesh that autoland render keeps beside the scene's scene.json (computed once), or, for an analytic
// world (autoland dataset analytic), against the landability of its exact geometry around the site (a
// 2 m square on the world's 5 cm lattice: every cell's judgement depends only on cells within the
// footprint and ring, so it is the one a map of the whole world would give). Throws IoError when the
// scene has neither.
using SiteJudge = std::function<bool(const Eigen::Vector3d& p_W)>;
SiteJudge siteJudgeOf(const std::filesystem::path& dataset, const std::string& scene_id, const eval::TruthParams& params,
                      double surface_tolerance_m);

// Every point of the method's tuning grid on the tuning split (frames at even positions); a frame counts
// when its top-1 candidate is safe by eval::judgeSite. Writes PARAMS.json (io/params_file.hpp) with the
// best point, its rate, the split and every point tried.
TuneResult tuneDetector(const std::string& method, const DetectorConfig& base, const std::filesystem::path& dataset,
                        const std::filesystem::path& out_json, const eval::TruthParams& truth = eval::TruthParams(),
                        double surface_tolerance_m = 0.10);

}  // namespace autoland::jobs
