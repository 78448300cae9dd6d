# autoland::baselines: Park, Forster, Hinzmann and PX4's safe landing planner behind the detector interface (OpenCV ml
# for the forest).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc ml)
autoland_add_library(baselines SOURCES
  src/common.cpp
  src/forster.cpp
  src/hinzmann.cpp
  src/hinzmann_classifier.cpp
  src/park.cpp
  src/px4slp.cpp
)
target_link_libraries(autoland_baselines PUBLIC autoland_core PRIVATE opencv_ml opencv_imgproc)
autoland_reader_sources(src/hinzmann_classifier.cpp)  # hinzmann's model file
