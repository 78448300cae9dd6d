// A shard's records and their repair (records.hpp).
#include "records.hpp"

#include <autoland/base/errors.hpp>
#include <autoland/base/files.hpp>
#include <autoland/json/json_file.hpp>

#include <array>
#include <cstdint>

namespace autoland::eval {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

double numberOrNaN(const json& j) { return j.is_number() ? j.get<double>() : kNaN; }

template <class H>
json histogramBinsToJson(const H& h) {
  json a = json::array();
  for (auto c : h.bins()) a.push_back(c);
  return a;
}

template <class H>
void addHistogramBinsFromJson(H& h, const json& a, const std::string& where) {
  typename H::Bins b{};
  if (!a.is_array() || a.size() != b.size()) throw IoError(where + ": a histogram of the wrong size");
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = a[i].get<std::uint64_t>();
  h.addBins(b);
}

template <std::size_t N>
void addCountsFromJson(std::array<std::uint64_t, N>& a, const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != N) throw IoError(where + ": a count list of the wrong size");
  for (std::size_t i = 0; i < N; ++i) a[i] += j[i].get<std::uint64_t>();
}

void scoreHistogramFromJson(const json& h, const std::string& where, ScoreHistogram& out) {
  if (!h.is_array() || h.size() != 2 || h[0].size() != ScoreHistogram::kBins || h[1].size() != ScoreHistogram::kBins) {
    throw IoError(where + ": histogram must be two lists of " + std::to_string(ScoreHistogram::kBins) + " counts");
  }
  for (int b = 0; b < ScoreHistogram::kBins; ++b) {
    out.positive[b] = h[0][b].get<std::uint64_t>();
    out.negative[b] = h[1][b].get<std::uint64_t>();
  }
}

}  // namespace

// ---------------------------------------------------------------- record lines

json candidatesToJson(const std::vector<Candidate>& cands) {
  json a = json::array();
  for (const Candidate& c : cands) {
    json k = {c.u, c.v, c.p_W.x(), c.p_W.y(), c.p_W.z(), c.score};
    // What the sensor could tell and the map's verdict, where the candidate has them (the site list reads both).
    if (c.sigma_height_m > 0.0 || c.sigma_flatness_m > 0.0 || !c.resolved || c.state != SiteState::kFrame) {
      for (const json& v : {json(c.sigma_height_m), json(c.sigma_flatness_m), json(c.resolved), json(siteStateName(c.state))}) {
        k.push_back(v);
      }
    }
    a.push_back(std::move(k));
  }
  return a;
}

std::vector<Candidate> candidatesFromJson(const json& a, const std::string& where) {
  std::vector<Candidate> out;
  if (!a.is_array()) throw IoError(where + ": candidates must be a list");
  for (const json& c : a) {
    const bool plain = c.is_array() && c.size() == 6;
    const bool full = c.is_array() && c.size() == 10 && c[6].is_number() && c[7].is_number() && c[8].is_boolean() && c[9].is_string();
    if (!plain && !full) {
      throw IoError(where + ": a candidate must be [u, v, x, y, z, score] or [u, v, x, y, z, score, sigma_height_m, "
                            "sigma_flatness_m, resolved, state]");
    }
    for (std::size_t k = 0; k < 6; ++k) {
      if (!c[k].is_number()) throw IoError(where + ": a candidate's first six entries must be numbers");
    }
    Candidate k;
    k.u = c[0].get<int>();
    k.v = c[1].get<int>();
    k.p_W = Eigen::Vector3d(c[2].get<double>(), c[3].get<double>(), c[4].get<double>());
    k.score = c[5].get<double>();
    if (full) {
      k.sigma_height_m = c[6].get<double>();
      k.sigma_flatness_m = c[7].get<double>();
      k.resolved = c[8].get<bool>();
      try {
        k.state = siteStateFromName(c[9].get<std::string>());
      } catch (const std::invalid_argument& e) {
        throw IoError(where + ": " + e.what());
      }
    }
    out.push_back(k);
  }
  return out;
}

json entryLineToJson(std::size_t i, const FrameMetrics& f, const std::vector<Candidate>& cands, const std::vector<Candidate>& refused) {
  json j = {{"i", i},
            {"scene", f.scene},
            {"frame", f.frame_id},
            {"entry", f.method},
            {"height_m", f.height_m},
            {"tilt_deg", f.tilt_deg},
            {"pan_deg", f.pan_deg},
            {"top1", numberOrNull(f.top1)},
            {"top5", numberOrNull(f.top5)},
            {"top10", numberOrNull(f.top10)},
            {"top1_debris", numberOrNull(f.top1_debris)},
            {"top1_safe_debris", numberOrNull(f.top1_safe_debris)},
            {"top1_z_error_m", numberOrNull(f.top1_z_error_m)},
            {"top1_distance_m", numberOrNull(f.top1_distance_m)},
            {"ap", numberOrNull(f.ap)},
            {"truth_share", numberOrNull(f.truth_share)},
            {"ms", f.ms},
            {"candidates", candidatesToJson(cands)}};
  json st = json::array();
  for (const auto& [name, ms] : f.stage_ms) st.push_back({name, ms});
  j["stages"] = st;
  if (!refused.empty()) j["refused"] = candidatesToJson(refused);
  if (f.has_map) j["histogram"] = {f.histogram.positive, f.histogram.negative};
  return j;
}

FrameMetrics entryLineFromJson(const json& j, const std::string& where) {
  FrameMetrics f;
  try {
    f.scene = j.at("scene").get<std::string>();
    f.frame_id = j.at("frame").get<std::string>();
    f.method = j.at("entry").get<std::string>();
    f.height_m = j.at("height_m").get<double>();
    f.tilt_deg = j.at("tilt_deg").get<double>();
    f.pan_deg = j.at("pan_deg").get<double>();
    f.top1 = numberOrNaN(j.at("top1"));
    f.top5 = numberOrNaN(j.at("top5"));
    f.top10 = numberOrNaN(j.at("top10"));
    f.top1_debris = numberOrNaN(j.at("top1_debris"));
    f.top1_safe_debris = numberOrNaN(j.at("top1_safe_debris"));
    f.top1_z_error_m = numberOrNaN(j.at("top1_z_error_m"));
    f.top1_distance_m = numberOrNaN(j.at("top1_distance_m"));
    f.ap = numberOrNaN(j.at("ap"));
    f.truth_share = numberOrNaN(j.at("truth_share"));
    f.ms = j.at("ms").get<double>();
    for (const json& s : j.at("stages")) f.stage_ms.emplace_back(s.at(0).get<std::string>(), s.at(1).get<double>());
    if (j.contains("histogram")) {
      scoreHistogramFromJson(j.at("histogram"), where, f.histogram);
      f.has_map = true;
    }
  } catch (const json::exception& e) {
    throw IoError(where + ": a malformed record (" + e.what() + ")");
  }
  return f;
}

json reportedParamsToJson(const ParamList& params) {
  json p = json::array();
  for (const auto& [name, v] : params) p.push_back({name, numberOrNull(v)});
  return p;
}

ParamList reportedParamsFromJson(const json& a) {
  ParamList p;
  for (const json& kv : a) p.emplace_back(kv.at(0).get<std::string>(), numberOrNaN(kv.at(1)));
  return p;
}

json frameLineToJson(const FrameLine& line) {
  json fl = {{"i", line.i}, {"scene", line.scene}, {"frame", line.frame_id}, {"frame_line", true}};
  if (line.example) {
    json pose = json::array();
    const Eigen::Matrix4d T = line.T_W_C.matrix();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) pose.push_back(T(r, c));
    }
    fl["example"] = {{"height_m", line.height_m}, {"tilt_deg", line.tilt_deg}, {"T_W_C", pose}};
  }
  return fl;
}

FrameLine frameLineFromJson(const json& j, const std::string& where) {
  FrameLine line;
  try {
    line.i = j.at("i").get<std::size_t>();
    line.scene = j.at("scene").get<std::string>();
    line.frame_id = j.at("frame").get<std::string>();
    line.example = j.contains("example");
    if (!line.example) return line;
    const json& ex = j.at("example");
    line.height_m = ex.at("height_m").get<double>();
    line.tilt_deg = ex.at("tilt_deg").get<double>();
    const json& tj = ex.at("T_W_C");
    Eigen::Matrix4d T;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) T(r, c) = tj.at(static_cast<std::size_t>(r * 4 + c)).get<double>();
    }
    line.T_W_C.matrix() = T;
  } catch (const json::exception& e) {
    throw IoError(where + ": a malformed frame line (" + e.what() + ")");
  }
  return line;
}

bool isFrameLine(const json& j) { return j.contains("frame_line"); }

bool hasFrameIndex(const json& j) { return j.contains("i") && j.at("i").is_number_unsigned(); }

// ---------------------------------------------------------------- stereo statistics on disk

json stereoStatsToJson(const sensor::StereoErrorStats& s) {
  json bins = json::array();
  for (const sensor::RangeBin& b : s.bins) {
    bins.push_back({{"lo_m", b.lo_m}, {"truth", b.truth}, {"measured", b.measured}, {"abs_dz", histogramBinsToJson(b.abs_dz)},
                    {"dd", histogramBinsToJson(b.dd)}});
  }
  json cdd = json::array(), tdd = json::array();
  for (const auto& h : s.class_dd) cdd.push_back(histogramBinsToJson(h));
  for (const auto& h : s.texture_dd) tdd.push_back(histogramBinsToJson(h));
  return {{"format", "autoland-eval-stereo"}, {"version", 1},
          {"frames", s.frames},
          {"range_bins", bins},
          {"class_truth", s.class_truth},
          {"class_measured", s.class_measured},
          {"class_dd", cdd},
          {"texture_truth", s.texture_truth},
          {"texture_measured", s.texture_measured},
          {"texture_off", s.texture_off},
          {"texture_judged", s.texture_judged},
          {"texture_dd", tdd},
          {"dd_all", histogramBinsToJson(s.dd_all)}};
}

sensor::StereoErrorStats stereoStatsFromJson(const json& j, const std::string& where) {
  checkFormat(j, where, "autoland-eval-stereo", 1);
  sensor::StereoErrorStats s;
  try {
    const json& bins = j.at("range_bins");
    if (bins.size() != s.bins.size()) throw IoError(where + ": range bins differ");
    for (std::size_t i = 0; i < s.bins.size(); ++i) {
      if (bins[i].at("lo_m").get<double>() != s.bins[i].lo_m) throw IoError(where + ": range bins differ");
      s.bins[i].truth += bins[i].at("truth").get<std::uint64_t>();
      s.bins[i].measured += bins[i].at("measured").get<std::uint64_t>();
      addHistogramBinsFromJson(s.bins[i].abs_dz, bins[i].at("abs_dz"), where);
      addHistogramBinsFromJson(s.bins[i].dd, bins[i].at("dd"), where);
    }
    addCountsFromJson(s.class_truth, j.at("class_truth"), where);
    addCountsFromJson(s.class_measured, j.at("class_measured"), where);
    addCountsFromJson(s.texture_truth, j.at("texture_truth"), where);
    addCountsFromJson(s.texture_measured, j.at("texture_measured"), where);
    addCountsFromJson(s.texture_off, j.at("texture_off"), where);
    addCountsFromJson(s.texture_judged, j.at("texture_judged"), where);
    if (j.at("class_dd").size() != s.class_dd.size() || j.at("texture_dd").size() != s.texture_dd.size()) {
      throw IoError(where + ": histogram lists of the wrong size");
    }
    for (std::size_t i = 0; i < s.class_dd.size(); ++i) addHistogramBinsFromJson(s.class_dd[i], j.at("class_dd")[i], where);
    for (std::size_t i = 0; i < s.texture_dd.size(); ++i) addHistogramBinsFromJson(s.texture_dd[i], j.at("texture_dd")[i], where);
    addHistogramBinsFromJson(s.dd_all, j.at("dd_all"), where);
    s.frames += j.at("frames").get<std::uint64_t>();
  } catch (const json::exception& e) {
    throw IoError(where + ": malformed stereo statistics (" + e.what() + ")");
  }
  return s;
}

// ---------------------------------------------------------------- records file

std::set<std::size_t> repairRecords(const fs::path& path, const std::function<std::size_t(std::size_t)>& expected) {
  std::set<std::size_t> done;
  if (!fs::exists(path)) return done;
  const std::string text = readTextFile(path);
  const std::size_t last_newline = text.rfind('\n');
  std::size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;  // a torn last line goes
  std::size_t start = 0, group_start = 0, group_lines = 0;
  long long group = -1;
  // A group (one frame's lines) is complete when it has the lines the shard owes the frame.
  const auto closeGroup = [&] {
    if (group < 0) return;
    const std::size_t owed = expected(static_cast<std::size_t>(group));
    if (group_lines != owed) {
      throw IoError(path.string() + ": frame " + std::to_string(group) + " has " + std::to_string(group_lines) + " records, not the shard's " +
                    std::to_string(owed) + " (--restart starts the shard over)");
    }
    done.insert(static_cast<std::size_t>(group));
  };
  while (start < keep) {
    const std::size_t end = text.find('\n', start);
    const std::size_t line_start = start;
    json j;
    try {
      j = json::parse(text.begin() + static_cast<long>(start), text.begin() + static_cast<long>(end));
    } catch (const json::exception&) {
      throw IoError(path.string() + ": a line is not a record (--restart starts the shard over)");
    }
    start = end + 1;
    if (!hasFrameIndex(j)) throw IoError(path.string() + ": a record without its frame index");
    const std::size_t i = j.at("i").get<std::size_t>();
    if (static_cast<long long>(i) != group) {
      closeGroup();
      if (static_cast<long long>(i) < group) throw IoError(path.string() + ": records out of order (--restart starts the shard over)");
      group = static_cast<long long>(i);
      group_start = line_start;
      group_lines = 0;
    }
    ++group_lines;
  }
  if (group >= 0) {
    if (group_lines == expected(static_cast<std::size_t>(group))) {
      done.insert(static_cast<std::size_t>(group));
    } else {
      keep = group_start;  // the last frame's lines were cut short: redo it
    }
  }
  if (keep != text.size()) fs::resize_file(path, keep);
  return done;
}

}  // namespace autoland::eval
