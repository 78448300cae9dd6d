autoland_add_test(NAME core_test
  SOURCES costmaps_test.cpp costmaps_fast_test.cpp footprint_check_test.cpp detector_test.cpp stream_test.cpp params_test.cpp site_list_test.cpp camera_test.cpp
    terrain_map_test.cpp terrain_sites_test.cpp
  LIBS autoland::core autoland::sim autoland::testing)
# The noise-aware flat-roof tests are the longest of the core (minutes under qemu): started first.
autoland_add_test(NAME noise_aware_test SOURCES noise_aware_test.cpp
  LIBS autoland::core autoland::sim autoland::testing COST 500)
# Every malloc of the process counted (stream_alloc_test.cpp replaces them): not with the sanitizers, whose
# runtimes replace them as well. The 100,000 frames take about 180 s on one free core here, and over 300 s beside a
# loaded other core (the onboard stage's run of 2026-12-18 timed out at 300 s): 900 s.
if(NOT AUTOLAND_SANITIZE)
  autoland_add_test(NAME stream_alloc_test SOURCES stream_alloc_test.cpp LIBS autoland::core autoland::sim autoland::testing
    SLOW "StreamAllocations.HundredThousand*" COST 400 TIMEOUT 900)
else()
  message(STATUS "autoland: stream_alloc_test is not built with AUTOLAND_SANITIZE (the sanitizers replace malloc)")
endif()
# Not a test: its output, compared between x86-64 and aarch64 by scripts/test.sh arm64.
add_executable(detector_digest detector_digest.cpp)
target_link_libraries(detector_digest PRIVATE autoland::core autoland::sim autoland::testing)
if(AUTOLAND_HAVE_PCL)
  autoland_add_test(NAME normals_pcl_test SOURCES normals_pcl_test.cpp
    LIBS autoland::core autoland::sim autoland::testing PCLNormals::PCLNormals)
endif()
