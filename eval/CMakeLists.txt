# eval/: ground truth from the scenes' exact geometry, metrics, the batch evaluation with its report, and
# the regression check on scored sites (autoland::eval).
find_package(TBB REQUIRED)
# The evaluation's parts: evaluate (the job, results, summaries, metrics files), identity (what makes a run
# the run it is), judge, records (a shard's records and their repair), examples (the report's pictures),
# shard (one shard's detection pass), merge (the shards joined; the one-process run), report.
autoland_add_library(eval SOURCES src/eval/truth.cpp src/eval/truth_cache.cpp src/eval/metrics.cpp src/eval/evaluate.cpp
                     src/eval/identity.cpp src/eval/judge.cpp src/eval/records.cpp src/eval/examples.cpp
                     src/eval/shard.cpp src/eval/merge.cpp src/eval/page.cpp src/eval/report.cpp
                     src/eval/regress.cpp)
autoland_reader_sources(src/eval/regress.cpp)  # golden files and sites.json
target_link_libraries(autoland_eval PUBLIC autoland::scenes autoland::io autoland::sensor
                      PRIVATE autoland::datasets autoland::detectors autoland::json TBB::tbb)
if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME eval_test SOURCES test/truth_test.cpp test/metrics_test.cpp test/evaluate_test.cpp
                    test/shard_test.cpp test/footprint_truth_test.cpp test/identity_test.cpp test/records_test.cpp
                    test/examples_test.cpp
                    LIBS autoland::eval autoland::datasets autoland::detectors autoland::json autoland::sim)
  # identity_test, records_test and examples_test check the evaluation's internal parts (src/eval/*.hpp).
  target_include_directories(eval_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/eval)
endif()
if(AUTOLAND_BUILD_BENCHMARKS)
  # Not a Google Benchmark: it writes the input whose merge docs/performance.md times (peak memory needs
  # a process of its own).
  add_executable(eval_synthetic_shards bench/synthetic_shards.cpp)
  target_link_libraries(eval_synthetic_shards PRIVATE autoland::eval autoland::json)
endif()
