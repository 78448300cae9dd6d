// A shard's records (docs/conventions.md, "Sharded evaluation"), written by runEvalShard and read by
// mergeEval: the lines of records.jsonl (a frame line per frame the shard owns, an entry line per frame and
// entry it owns), stereo.json (the stereo statistics of its frames), and the repair of a records file that
// a killed shard left behind. Internal to autoland::eval.
#pragma once

#include <autoland/base/params.hpp>
#include <autoland/core/candidate.hpp>
#include <autoland/eval/evaluate.hpp>
#include <autoland/sensor/stereo_error.hpp>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace autoland::eval {

// [[u, v, x, y, z, score]], best first; a candidate with a sigma or a terrain map's state has four more entries:
// sigma_height_m, sigma_flatness_m, resolved, state (its name).
nlohmann::json candidatesToJson(const std::vector<Candidate>& candidates);
// IoError naming `where` when it is not a list of such lists.
std::vector<Candidate> candidatesFromJson(const nlohmann::json& a, const std::string& where);

// An entry line: frame index i, the frame's metrics for one entry (null where a value is NaN), its
// stage times, its candidates, the sites it refused (a terrain map's resolved-unsafe ones, when there are any) and,
// when it has a decision map, its score histogram.
nlohmann::json entryLineToJson(std::size_t i, const FrameMetrics& f, const std::vector<Candidate>& candidates,
                               const std::vector<Candidate>& refused = {});
// The metrics of an entry line (not its condition, preset or candidates, which the line does not carry or
// candidatesFromJson reads; `candidates` stays 0): NaN where the line has null. IoError naming `where`
// when it is malformed.
FrameMetrics entryLineFromJson(const nlohmann::json& j, const std::string& where);

// The detector's parameters after a sequence, on a scene's last entry line ("params": [[name, value]],
// null where a value is not finite).
nlohmann::json reportedParamsToJson(const ParamList& params);
ParamList reportedParamsFromJson(const nlohmann::json& a);

// A frame line; the report's example frames carry where the camera was.
struct FrameLine {
  std::size_t i = 0;
  std::string scene, frame_id;
  bool example = false;
  double height_m = 0, tilt_deg = 0;                            // on example frames
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();    // on example frames
};
nlohmann::json frameLineToJson(const FrameLine& line);
FrameLine frameLineFromJson(const nlohmann::json& j, const std::string& where);
bool isFrameLine(const nlohmann::json& j);

// A line's frame index; false when it has none.
bool hasFrameIndex(const nlohmann::json& j);

// stereo.json (format "autoland-eval-stereo", version 1): every count of the statistics.
nlohmann::json stereoStatsToJson(const sensor::StereoErrorStats& stats);
// The statistics read back (format and version checked); IoError naming `where` when they are malformed or
// their range bins are not StereoErrorStats's.
sensor::StereoErrorStats stereoStatsFromJson(const nlohmann::json& j, const std::string& where);

// The frames whose records are complete: `expected(i)` is the number of lines the shard owes frame i. A torn
// last line is cut off (it was never flushed whole), and so is a last frame with fewer lines than expected
// (killed between lines of one append). IoError, suggesting --restart, on a line that is not a record, a
// record without its frame index, records out of order, or an earlier frame short of lines.
std::set<std::size_t> repairRecords(const std::filesystem::path& path, const std::function<std::size_t(std::size_t)>& expected);

}  // namespace autoland::eval
