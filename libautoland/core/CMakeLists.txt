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
)
target_include_directories(autoland_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
# sqrt without errno, and selects between floats without the assumption that arithmetic may trap, let the
# compiler vectorise the per-pixel loops. Neither changes a value: nothing here reads errno or FP exceptions.
target_compile_options(autoland_core PRIVATE -fno-math-errno -fno-trapping-math)
target_link_libraries(autoland_core
  PUBLIC autoland::base Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE nanoflann::nanoflann)
