# mission/: a whole flight over a scene (autoland::mission): exploration by next-best-view or lawn-mower,
# the OctoMap and the TSDF mesh (Open3D), detection on the way, the landing and its judgement.
find_package(Open3D REQUIRED)
set_target_properties(Open3D::Open3D PROPERTIES IMPORTED_GLOBAL TRUE)  # the program links it through this static library
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
autoland_add_library(mission SOURCES
  src/campaign.cpp
  src/campaign_merge.cpp
  src/flight.cpp
  src/frame_recorder.cpp
  src/landing.cpp
  src/mesh.cpp
  src/mesh_metrics.cpp
  src/mission.cpp
  src/mission_json.cpp
  src/page.cpp
  src/sensors.cpp
  src/world.cpp
)
target_link_libraries(autoland_mission PUBLIC autoland::plan autoland::sensor
                      PRIVATE autoland::eval autoland::datasets autoland::scenes autoland::io autoland::detectors autoland::json
                              Open3D::Open3D CGAL::CGAL TBB::tbb)
target_include_directories(autoland_mission PRIVATE ${CMAKE_BINARY_DIR}/generated)
if(AUTOLAND_BUILD_BENCHMARKS)
  autoland_add_benchmark(NAME mission_bench SOURCES bench/mission_bench.cpp
                         LIBS autoland::mission autoland::datasets autoland::scenes Open3D::Open3D)
endif()
if(AUTOLAND_BUILD_TESTS)
  # The mission's parts on the smallest inputs that show them: a world of a few triangles, hand-made site lists,
  # analytic frames; each test's suite is named Mission*. They include the internal headers of src/.
  autoland_add_test(NAME mission_test LABELS mission
                    SOURCES test/campaign_test.cpp test/flight_test.cpp test/frame_recorder_test.cpp test/landing_test.cpp test/world_test.cpp
                    LIBS autoland::mission autoland::datasets autoland::scenes autoland::io autoland::json autoland::sim
                         autoland::testing)
  target_include_directories(mission_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
