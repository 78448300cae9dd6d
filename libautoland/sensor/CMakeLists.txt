# autoland::sensor: the UAV's sensors as the datasets simulate them (OpenCV calib3d, ximgproc).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d ximgproc)
autoland_add_library(sensor SOURCES src/stereo.cpp src/stereo_error.cpp src/pose_drift.cpp)
target_link_libraries(autoland_sensor PUBLIC autoland_core PRIVATE opencv_calib3d opencv_ximgproc)
