// How the evaluation judges a method's sites, the same in a shard (each frame's candidates) and in the
// merge (each sequence's clusters). Internal to autoland::eval.
#pragma once

#include <autoland/eval/evaluate.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/eval/truth.hpp>

#include <cstddef>
#include <utility>
#include <vector>

namespace autoland::eval {

// How far off the top surface a site of a source may be. On exact depth and pose, the surface tolerance
// (a site at the foot of a wall is not on the roof). On the sensor, a site's height carries the stereo or
// GPS error (metres at 20 m); the UAV descends onto its x, y until touchdown, so it is judged by the top
// surface under its x, y, and its z error is reported beside it.
double surfaceTolerance(const EvalJob& job, std::size_t source);

// A best-first list of sites judged against the truth: each site, and the top-1, top-5 and top-10 safe
// rates (NaN for an empty list).
struct RankedJudgement {
  std::vector<SiteTruth> sites;
  double top1 = kNaN, top5 = kNaN, top10 = kNaN;
};
// The rates of sites already judged, best first.
RankedJudgement rankJudged(std::vector<SiteTruth> sites);
// Each of `sites` (anything with a world point p_W: candidates, clusters) judged with judgeSite.
template <class Site>
RankedJudgement judgeRanked(const LandabilityMap& truth, const std::vector<Site>& sites, double surface_tolerance_m) {
  std::vector<SiteTruth> judged;
  judged.reserve(sites.size());
  for (const Site& s : sites) judged.push_back(judgeSite(truth, s.p_W, surface_tolerance_m));
  return rankJudged(std::move(judged));
}

}  // namespace autoland::eval
