# OpenCV's core and imgproc as imported targets (opencv_core, opencv_imgproc) found by their files, for the
# arm64 cross build: Debian's libopencv-dev:arm64, which holds OpenCVConfig.cmake, cannot be installed beside
# libopencv-dev:amd64 (docs/platform-notes), while libopencv-core-dev:arm64 and libopencv-imgproc-dev:arm64 can.
find_path(AUTOLAND_OPENCV_INCLUDE_DIR opencv2/core.hpp PATHS /usr/include/opencv4 NO_DEFAULT_PATH REQUIRED)
find_path(AUTOLAND_OPENCV_ARCH_INCLUDE_DIR opencv2/cvconfig.h
          PATHS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE}/opencv4 /usr/include/opencv4 NO_DEFAULT_PATH)
find_library(AUTOLAND_OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(AUTOLAND_OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
set(_dirs ${AUTOLAND_OPENCV_INCLUDE_DIR})
if(AUTOLAND_OPENCV_ARCH_INCLUDE_DIR)
  list(PREPEND _dirs ${AUTOLAND_OPENCV_ARCH_INCLUDE_DIR})
endif()
add_library(opencv_core SHARED IMPORTED)
set_target_properties(opencv_core PROPERTIES IMPORTED_LOCATION ${AUTOLAND_OPENCV_CORE_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES "${_dirs}")
add_library(opencv_imgproc SHARED IMPORTED)
set_target_properties(opencv_imgproc PROPERTIES IMPORTED_LOCATION ${AUTOLAND_OPENCV_IMGPROC_LIBRARY}
                      INTERFACE_LINK_LIBRARIES opencv_core)
message(STATUS "OpenCV core and imgproc by their files: ${AUTOLAND_OPENCV_CORE_LIBRARY}, ${AUTOLAND_OPENCV_IMGPROC_LIBRARY}")
