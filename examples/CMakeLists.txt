# Short programs against the installed library, built as a user builds them:
#   cmake --install build/dev --prefix PREFIX
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
# flat_plane needs the core alone (the onboard build installs it); stream_dataset the io component as well; and
# detect_depth_image OpenCV's imgcodecs. The test package.examples builds and runs them (cmake/TestPackageConsumer.cmake).
cmake_minimum_required(VERSION 3.22)
project(autoland_examples LANGUAGES CXX)

find_package(autoland 0.1 REQUIRED COMPONENTS core)
add_executable(flat_plane flat_plane.cpp)
target_link_libraries(flat_plane PRIVATE autoland::core)

# A cross build (arm64) finds OpenCV's core and imgproc by their files and has no imgcodecs to link.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(OpenCV 4 QUIET COMPONENTS core imgcodecs)
endif()
if(OpenCV_FOUND)
  add_executable(detect_depth_image detect_depth_image.cpp)
  target_link_libraries(detect_depth_image PRIVATE autoland::core opencv_imgcodecs)
endif()

find_package(autoland 0.1 QUIET COMPONENTS core io)
if(TARGET autoland::io)
  add_executable(stream_dataset stream_dataset.cpp)
  target_link_libraries(stream_dataset PRIVATE autoland::core autoland::io)
endif()
