// Pieces of the evaluation's JSON files that metrics.json (evaluate.cpp) and the shards' descriptions
// (shard.cpp) share. Internal to autoland::eval.
#pragma once

#include <autoland/eval/evaluate.hpp>

#include <nlohmann/json.hpp>

namespace autoland::eval {

// The ground-truth parameters in TruthParams::table() order, then surface_tolerance_m.
nlohmann::ordered_json truthJson(const EvalJob& job);

}  // namespace autoland::eval
