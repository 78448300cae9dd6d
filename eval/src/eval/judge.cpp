// How the evaluation judges a method's sites (judge.hpp).
#include "judge.hpp"

#include <limits>

namespace autoland::eval {

double surfaceTolerance(const EvalJob& job, std::size_t source) {
  return job.sources[source].truth() ? job.surface_tolerance_m : std::numeric_limits<double>::infinity();
}

RankedJudgement rankJudged(std::vector<SiteTruth> sites) {
  RankedJudgement r;
  std::vector<bool> safe;
  safe.reserve(sites.size());
  for (const SiteTruth& s : sites) safe.push_back(s.safe);
  r.top1 = topKRate(safe, 1);
  r.top5 = topKRate(safe, 5);
  r.top10 = topKRate(safe, 10);
  r.sites = std::move(sites);
  return r;
}

}  // namespace autoland::eval
