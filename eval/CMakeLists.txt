# eval/: ground truth from the scenes' exact geometry (autoland::eval). Metrics, reports and the CI
# regression build on it (to come).
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
autoland_add_library(eval SOURCES src/eval/truth.cpp)
target_link_libraries(autoland_eval PUBLIC autoland::scenes PRIVATE autoland::datasets TBB::tbb nlohmann_json::nlohmann_json)
if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME eval_test SOURCES test/truth_test.cpp LIBS autoland::eval autoland::datasets)
endif()
