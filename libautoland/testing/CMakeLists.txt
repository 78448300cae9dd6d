# autoland::testing: what the tests and benchmarks of every part share: the test cameras and frames (frames.hpp), the
# reference costmaps the fast ones are checked against, the reference frames of the benchmark and the PCL check, and
# OpenCV's thread count under an emulator. An object library, so that opencv_threads.cpp's static initialiser is in
# every test that links it.
add_library(autoland_testing OBJECT src/reference_costmaps.cpp src/opencv_threads.cpp)
add_library(autoland::testing ALIAS autoland_testing)
target_include_directories(autoland_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(autoland_testing PUBLIC autoland::core autoland::sim)
