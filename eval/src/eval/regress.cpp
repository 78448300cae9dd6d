#include <autoland/base/check.hpp>
#include <autoland/eval/regress.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>
#include <autoland/io/sites_json.hpp>


#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace autoland::eval {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

ScoredSite siteFromJson(const nlohmann::json& c) {
  ScoredSite s;
  const auto& p = c.at("p_W");
  if (!p.is_array() || p.size() != 3) throw std::invalid_argument("p_W is not [x, y, z]");
  s.p_W = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  s.score = c.at("score").get<double>();
  if (c.contains("members")) s.members = c.at("members").is_array() ? static_cast<int>(c.at("members").size()) : c.at("members").get<int>();
  if (!s.p_W.allFinite() || !std::isfinite(s.score)) throw std::invalid_argument("a site is not finite");
  return s;
}

SiteSet siteSetFromJson(const nlohmann::json& j) {
  SiteSet s;
  s.method = j.at("method").get<std::string>();
  s.scene = j.at("scene").get<std::string>();
  if (j.contains("threshold")) s.threshold = j.at("threshold").get<double>();
  if (j.contains("params") && j.at("params").contains("threshold")) s.threshold = j.at("params").at("threshold").get<double>();
  for (const auto& c : j.at("clusters")) s.sites.push_back(siteFromJson(c));
  return s;
}

std::string pt(const Eigen::Vector3d& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return b;
}

std::string fixed3(double v, const char* f = "%.3f") {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

SiteSet readSitesJson(const fs::path& path) {
  const io::SitesFile f = io::readSitesFile(path);
  SiteSet s;
  s.method = f.method;
  s.scene = f.scene;
  // The method's own minimum safe score; files written before sites.json carried it: the threshold
  // parameter (0 when the params have none).
  if (f.min_safe_score) {
    s.threshold = *f.min_safe_score;
  } else {
    for (const auto& [name, value] : f.params) {
      if (name == "threshold") s.threshold = value;
    }
  }
  for (const auto& c : f.clusters) s.sites.push_back({c.p_W, c.score, c.members});
  return s;
}

Golden readGolden(const fs::path& path) {
  const nlohmann::json j = readJsonFile(path);
  checkFormat(j, path.string(), "autoland-golden-sites", 1);
  Golden g;
  try {
    const auto& t = j.at("tolerance");
    g.tolerance.position_m = t.at("position_m").get<double>();
    g.tolerance.score = t.at("score").get<double>();
    g.tolerance.match_m = t.at("match_m").get<double>();
    checkPositive("tolerance", "position_m", g.tolerance.position_m);
    checkRange("tolerance", "score", g.tolerance.score, 0, std::numeric_limits<double>::infinity());
    checkPositive("tolerance", "match_m", g.tolerance.match_m);
    for (const auto& s : j.at("sets")) g.sets.push_back(siteSetFromJson(s));
  } catch (const std::exception& e) {
    throw IoError(path.string() + ": " + e.what());
  }
  return g;
}

void writeGolden(const Golden& g, const fs::path& path) {
  ojson j;
  j["format"] = "autoland-golden-sites";
  j["version"] = 1;
  j["tolerance"] = {{"position_m", g.tolerance.position_m}, {"score", g.tolerance.score}, {"match_m", g.tolerance.match_m}};
  ojson sets = ojson::array();
  for (const SiteSet& s : g.sets) {
    ojson clusters = ojson::array();
    for (const ScoredSite& c : s.sites) {
      // Rounded to what the tolerances can see, so that the file diffs readably.
      // Divided by an exact power of ten, so that each prints short (0.2724, not 0.27240000000000003).
      const auto r = [](double v, double scale) { return std::round(v * scale) / scale; };
      clusters.push_back({{"p_W", {r(c.p_W.x(), 1e4), r(c.p_W.y(), 1e4), r(c.p_W.z(), 1e4)}},
                          {"score", r(c.score, 1e5)}, {"members", c.members}});
    }
    sets.push_back({{"method", s.method}, {"scene", s.scene}, {"threshold", s.threshold}, {"clusters", clusters}});
  }
  j["sets"] = sets;
  writeFileAtomic(path, j.dump(1) + "\n");
}

RegressReport compareSites(const std::vector<SiteSet>& golden, const std::vector<SiteSet>& current,
                           const RegressTolerance& tol) {
  const auto checkUnique = [](const std::vector<SiteSet>& sets, const char* side) {
    std::map<std::pair<std::string, std::string>, int> n;
    for (const SiteSet& s : sets) {
      if (++n[{s.method, s.scene}] == 2) {
        throw std::invalid_argument("two site sets of " + s.method + " / " + s.scene + " in " + side);
      }
    }
  };
  checkUnique(golden, "the golden file");
  checkUnique(current, "the given sites");
  RegressReport rep;
  std::map<std::pair<std::string, std::string>, const SiteSet*> cur;
  for (const SiteSet& s : current) cur[{s.method, s.scene}] = &s;
  std::map<std::pair<std::string, std::string>, bool> seen;
  for (const SiteSet& g : golden) {
    const auto key = std::make_pair(g.method, g.scene);
    seen[key] = true;
    const auto it = cur.find(key);
    if (it == cur.end()) {
      ++rep.differences;
      rep.lines.push_back(g.method + " / " + g.scene + ": in the golden file, no current sites given for it");
      continue;
    }
    const SiteSet& c = *it->second;
    std::vector<std::string> lines;
    int diffs = 0;
    std::vector<bool> used(c.sites.size(), false);
    // A site that scores within the tolerance of the threshold may come and go between machines.
    const auto marginal = [&](double score) { return score <= g.threshold + tol.score; };
    for (std::size_t i = 0; i < g.sites.size(); ++i) {
      const ScoredSite& gs = g.sites[i];
      std::size_t best = c.sites.size();
      double best_d = tol.match_m;
      for (std::size_t k = 0; k < c.sites.size(); ++k) {
        const double d = (c.sites[k].p_W - gs.p_W).norm();
        if (!used[k] && d <= best_d) {
          best = k;
          best_d = d;
        }
      }
      const std::string name = "#" + std::to_string(i + 1);
      if (best == c.sites.size()) {
        if (marginal(gs.score)) {
          lines.push_back("  note        " + name + " at " + pt(gs.p_W) + " score " + fixed3(gs.score) +
                          " is gone (within the score tolerance of the threshold " + fixed3(g.threshold) + ")");
        } else {
          ++diffs;
          lines.push_back("  disappeared " + name + " at " + pt(gs.p_W) + " score " + fixed3(gs.score));
        }
        continue;
      }
      used[best] = true;
      const ScoredSite& cs = c.sites[best];
      if (best_d > tol.position_m) {
        ++diffs;
        lines.push_back("  moved       " + name + " " + pt(gs.p_W) + " -> " + pt(cs.p_W) + ": " + fixed3(best_d) + " m > " +
                        fixed3(tol.position_m) + " m");
      }
      if (std::fabs(cs.score - gs.score) > tol.score) {
        ++diffs;
        lines.push_back("  rescored    " + name + " at " + pt(gs.p_W) + ": " + fixed3(gs.score) + " -> " + fixed3(cs.score) + " (" +
                        fixed3(cs.score - gs.score, "%+.3f") + ", tolerance " + fixed3(tol.score) + ")");
      }
    }
    for (std::size_t k = 0; k < c.sites.size(); ++k) {
      if (used[k]) continue;
      if (marginal(c.sites[k].score)) {
        lines.push_back("  note        new site at " + pt(c.sites[k].p_W) + " score " + fixed3(c.sites[k].score) +
                        " (within the score tolerance of the threshold)");
      } else {
        ++diffs;
        lines.push_back("  appeared    at " + pt(c.sites[k].p_W) + " score " + fixed3(c.sites[k].score));
      }
    }
    rep.lines.push_back(g.method + " / " + g.scene + ": " + (diffs ? std::to_string(diffs) + " difference(s)" : std::string("ok")) +
                        " (golden " + std::to_string(g.sites.size()) + " sites, current " + std::to_string(c.sites.size()) + ")");
    rep.lines.insert(rep.lines.end(), lines.begin(), lines.end());
    rep.differences += diffs;
  }
  for (const SiteSet& s : current) {
    if (!seen.count({s.method, s.scene})) {
      ++rep.differences;
      rep.lines.push_back(s.method + " / " + s.scene + ": current sites given, none in the golden file (use --update to add)");
    }
  }
  return rep;
}

}  // namespace autoland::eval
