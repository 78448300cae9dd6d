# autoland::core: the part that flies: detector, costmaps, site list, selection (OpenCV core+imgproc, Eigen, nanoflann).
autoland_add_library(core SOURCES
  src/camera.cpp
  src/costmaps.cpp
  src/depth.cpp
  src/depth_noise.cpp
  src/footprint_check.cpp
  src/map_detector.cpp
  src/detector.cpp
  src/mittal_detector.cpp
  src/nms.cpp
  src/pose.cpp
  src/selection.cpp
  src/site_list.cpp
  src/stream.cpp
  src/terrain_map.cpp
  src/terrain_sites.cpp
  src/terrain_sites_kernels.cpp
)
target_include_directories(autoland_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
# sqrt without errno, and selects between floats without the assumption that arithmetic may trap, let the
# compiler vectorise the per-pixel loops. Neither changes a value: nothing here reads errno or FP exceptions.
target_compile_options(autoland_core PRIVATE -fno-math-errno -fno-trapping-math)
# The terrain-site kernels' inputs are finite by construction (unknown cells are masked, not NaN): finite math lets the
# compiler vectorise their max reductions. Outside the unity build, so that the flags reach only that file.
set_source_files_properties(src/terrain_sites_kernels.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_OPTIONS "-ffinite-math-only;-fno-signed-zeros")
target_link_libraries(autoland_core
  PUBLIC autoland::base Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE nanoflann::nanoflann)
