# eval/: ground truth from the scenes' exact geometry, metrics, the batch evaluation with its report, and
# the regression check on scored sites (autoland::eval).
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED)
autoland_add_library(eval SOURCES src/eval/truth.cpp src/eval/metrics.cpp src/eval/evaluate.cpp src/eval/report.cpp
                     src/eval/regress.cpp)
target_link_libraries(autoland_eval PUBLIC autoland::scenes autoland::io
                      PRIVATE autoland::datasets TBB::tbb nlohmann_json::nlohmann_json OpenSSL::Crypto)
if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME eval_test SOURCES test/truth_test.cpp test/metrics_test.cpp test/evaluate_test.cpp
                    LIBS autoland::eval autoland::datasets autoland::baselines nlohmann_json::nlohmann_json)
endif()
