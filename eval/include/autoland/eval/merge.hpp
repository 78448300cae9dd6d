// `autoland eval merge`: the shards of an evaluation (shard.hpp) joined into its result and files, and
// the one-process evaluation, which is shard 1/1 merged.
#pragma once

#include <autoland/eval/evaluate.hpp>

#include <filesystem>
#include <vector>

namespace autoland::eval {

// `eval merge`: joins the complete shards under <out>/shards (or the ones listed) into the result and its
// files, exactly as a one-process evaluation of the same frames writes them (the same metrics, the same
// bootstrap from the same seed). Records are read as a stream, scene by scene: what stays in memory is
// one row of metrics per frame and entry (EvalResult::frames), and one scene's candidates at a time. IoError with one line on a
// missing or incomplete shard, shards of different evaluations (naming what differs), a record in two
// shards or a record missing.
struct MergeOptions {
  std::vector<std::filesystem::path> shards;  // empty: every shard directory under <out>/shards
};
EvalResult mergeEval(const std::filesystem::path& out, const MergeOptions& options = {}, const EvalProgress& progress = {});

// The one-process evaluation: runEvalShard as shard 1/1, then mergeEval of it; a killed run resumes.
// Throws IoError (files) or std::invalid_argument (methods, parameters) with a one-line message; every
// detector is built and every scene's mesh found before anything is written.
EvalResult runEval(const EvalJob& job, const EvalProgress& progress = {});

}  // namespace autoland::eval
