// One shard of `autoland eval` (--shard K/N): the detection pass over this shard's part of the frames,
// written as records that `eval merge` (merge.hpp) joins into the evaluation's files.
#pragma once

#include <autoland/eval/evaluate.hpp>

#include <cstddef>
#include <filesystem>

namespace autoland::eval {

// One shard's detection pass: per-frame records in <out>/shards/shard-K-of-N/records.jsonl, one line per
// frame and entry (and one per frame of its own with the frame's share of the stereo statistics), a
// frame's lines appended together and flushed once complete; its example pictures beside them; shard.json
// describes the evaluation and says when the shard is complete. A re-run resumes: frames whose records
// are complete are skipped, a torn or incomplete last group is cut off and redone. Records of another
// evaluation (other methods, parameters, truth or dataset) are refused, naming what differs; job.restart
// discards them. The ground truth comes from the shared cache (cachedLandability).
struct ShardSummary {
  std::filesystem::path dir;
  std::size_t frames = 0;     // frames this shard has work on
  std::size_t skipped = 0;    // of them, complete before this run
  std::size_t records = 0;    // record lines written by this run
  int truth_computed = 0;     // scenes whose ground truth this run computed (the others came from the cache)
};
ShardSummary runEvalShard(const EvalJob& job, const EvalProgress& progress = {});

}  // namespace autoland::eval
