#include <autoland/base/files.hpp>
#include <autoland/detectors/all.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/eval/metrics.hpp>
#include <autoland/jobs/states.hpp>
#include <autoland/jobs/tune.hpp>
#include <autoland/json/json_file.hpp>

#include <nlohmann/json.hpp>

#include <limits>
#include <memory>
#include <utility>

namespace autoland::jobs {

namespace fs = std::filesystem;

namespace {

// Tallies of one entry in one group before the intervals.
struct Tally {
  int frames = 0, frames_with_sites = 0;
  int top1_n = 0, top1_safe = 0;
  int claimed_n = 0, claimed_safe = 0;
  std::map<std::string, std::pair<int, int>> by_state;  // n, safe
};


struct SeenSite {
  SiteState last = SiteState::kFrame;
  bool claimed_safe = false;
  bool safe = false;
  std::string group;  // the height group of the frame that last listed it
};


SafeCount counted(int n, int safe, double level) {
  SafeCount c;
  c.n = n;
  c.safe = safe;
  const eval::Interval i = eval::wilsonInterval(safe, n, level);
  c.share = i.value;
  c.lo = i.lo;
  c.hi = i.hi;
  return c;
}

}  // namespace

std::vector<StatesRow> runStatesJob(const StatesJob& job, const StatesProgress& progress) {
  job.truth.validate();
  if (job.methods.empty()) throw std::invalid_argument("eval states: no methods");
  std::vector<std::unique_ptr<Detector>> detectors;
  for (const std::string& m : job.methods) {
    const auto it = job.configs.find(m);
    DetectorConfig cfg = it == job.configs.end() ? DetectorConfig() : it->second;
    if (const auto colon = m.find(':'); colon != std::string::npos && cfg.preset.empty()) cfg.preset = m.substr(colon + 1);
    detectors.push_back(detectors::registry().create(eval::entryMethod(m), cfg));
  }
  const io::DatasetReader reader(job.dataset);
  reader.checkSource(job.source);
  std::vector<std::map<std::string, Tally>> tallies(job.methods.size());
  int done = 0, total = 0;
  for (const std::string& id : reader.info().scenes) {
    const int n = static_cast<int>(reader.frames(id).size());
    total += job.max_frames > 0 ? std::min(n, job.max_frames) : n;
  }
  for (const std::string& id : reader.info().scenes) {
    // As eval judges them: a site of the sensor carries its z error and is judged by the top surface under its x, y.
    const double tolerance = job.source.truth() ? job.surface_tolerance_m : std::numeric_limits<double>::infinity();
    const SiteJudge judge = siteJudgeOf(job.dataset, id, job.truth, tolerance);
    std::map<std::pair<long, long>, bool> safe_at;  // judged once per place
    const auto safe = [&](const Eigen::Vector3d& p) {
      const auto key = eval::siteLatticeKey(p);
      const auto it = safe_at.find(key);
      if (it != safe_at.end()) return it->second;
      return safe_at[key] = judge(p);
    };
    std::vector<std::map<std::pair<long, long>, SeenSite>> seen(job.methods.size());
    for (auto& d : detectors) d->reset();
    int f = 0;
    for (const io::FrameRecord& rec : reader.frames(id)) {
      if (job.max_frames > 0 && f >= job.max_frames) break;
      ++f;
      const DetectorFrame frame = reader.loadFrame(id, rec, job.source);
      const std::string group = eval::heightGroup(rec.height_m);
      for (std::size_t d = 0; d < detectors.size(); ++d) {
        const DetectorOutput out = detectors[d]->process(frame);
        for (const std::string& g : {std::string("all"), group}) {
          Tally& t = tallies[d][g];
          ++t.frames;
          if (!out.candidates.empty()) {
            ++t.frames_with_sites;
            ++t.top1_n;
            if (safe(out.candidates.front().p_W)) ++t.top1_safe;
          }
        }
        for (const std::vector<Candidate>* list : {&out.candidates, &out.refused}) {
          for (const Candidate& c : *list) {
            SeenSite& s = seen[d][eval::siteLatticeKey(c.p_W)];
            s.last = c.state;
            s.claimed_safe = s.claimed_safe || c.state == SiteState::kResolvedSafe;
            s.safe = safe(c.p_W);
            s.group = group;
          }
        }
      }
      if (progress) progress(id, done++, total);
    }
    for (std::size_t d = 0; d < detectors.size(); ++d) {
      for (const auto& [key, s] : seen[d]) {
        for (const std::string& g : {std::string("all"), s.group}) {
          Tally& t = tallies[d][g];
          auto& st = t.by_state[siteStateName(s.last)];
          ++st.first;
          st.second += s.safe ? 1 : 0;
          if (s.claimed_safe) {
            ++t.claimed_n;
            t.claimed_safe += s.safe ? 1 : 0;
          }
        }
      }
    }
  }
  std::vector<StatesRow> rows;
  for (std::size_t d = 0; d < detectors.size(); ++d) {
    for (const auto& [group, t] : tallies[d]) {
      StatesRow r;
      r.method = job.methods[d];
      r.group = group;
      r.frames = t.frames;
      r.frames_with_sites = t.frames_with_sites;
      r.top1 = counted(t.top1_n, t.top1_safe, job.level);
      r.claimed_safe = counted(t.claimed_n, t.claimed_safe, job.level);
      for (const auto& [state, ns] : t.by_state) r.by_state[state] = counted(ns.first, ns.second, job.level);
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

void writeStatesJson(const std::vector<StatesRow>& rows, const StatesJob& job, const fs::path& path) {
  using ojson = nlohmann::ordered_json;
  const auto count = [](const SafeCount& c) {
    return ojson{{"n", c.n}, {"safe", c.safe}, {"share", numberOrNull(c.share)}, {"lo", numberOrNull(c.lo)}, {"hi", numberOrNull(c.hi)}};
  };
  ojson j;
  j["format"] = "autoland-states";
  j["version"] = 1;
  j["dataset"] = fs::absolute(job.dataset).lexically_normal().string();
  j["source"] = {{"depth", job.source.depthName()}, {"pose", job.source.poseName()}};
  j["level"] = job.level;
  j["judgement"] = "eval::judgeSite against the scene's exact geometry (docs/eval.md)";
  ojson out = ojson::array();
  for (const StatesRow& r : rows) {
    ojson s = ojson::object();
    for (const auto& [state, c] : r.by_state) s[state] = count(c);
    out.push_back({{"method", r.method}, {"group", r.group}, {"frames", r.frames}, {"frames_with_sites", r.frames_with_sites},
                   {"top1", count(r.top1)}, {"claimed_safe", count(r.claimed_safe)}, {"by_state", s}});
  }
  j["rows"] = out;
  writeFileAtomic(path, j.dump(2) + "\n");
}

}  // namespace autoland::jobs
