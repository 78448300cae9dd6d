// report.html of an evaluation: one self-contained page (inline CSS, inline SVG figures, pictures as data
// URIs, nothing fetched) that checks itself on load (eval/page.hpp).
#pragma once

#include <autoland/eval/evaluate.hpp>

#include <filesystem>

namespace autoland::eval {

// The page of a result: the safe-rate table and figures, what the sensor costs, the breakdowns by tilt,
// height and preset, the run times, the example frames and the sequences.
void writeReport(const EvalResult& result, const EvalJob& job, const std::filesystem::path& path);

}  // namespace autoland::eval
