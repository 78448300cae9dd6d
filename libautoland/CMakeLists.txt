# libautoland: the library that also flies, bottom to top (docs/architecture.md).
#   autoland::base       errors, crash-safe files, the seeded RNG, range checks, typed parameter tables
#   autoland::json       reading JSON files with format and version checks (nlohmann-json); not onboard
#   autoland::core       detector, costmaps, site list, selection (OpenCV core+imgproc, Eigen, nanoflann)
#   autoland::sim        analytic worlds ray cast exactly, for tests and small reproducible sequences
#   autoland::sensor     the stereo camera (SGBM and its analytic model) and drifting pose estimates
#   autoland::baselines  Park, Forster, Hinzmann behind the detector interface
#   autoland::plan       OctoMap occupancy, RRT* (OMPL), minimum-snap trajectories (NLopt)
#   autoland::detectors  the process-wide registry with every detector of this build

autoland_add_library(base READER SOURCES src/base/files.cpp src/base/one_line.cpp src/base/params.cpp src/base/rng.cpp
  ${PROJECT_BINARY_DIR}/generated/revision.cpp)
# The revision changes with every commit: compiled on its own, so that a commit recompiles no unity batch.
set_source_files_properties(${PROJECT_BINARY_DIR}/generated/revision.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_features(autoland_base PUBLIC cxx_std_17)

if(AUTOLAND_NEED_JSON)
  find_package(nlohmann_json 3 REQUIRED)
  autoland_add_library(json READER SOURCES src/base/json_file.cpp)
  target_link_libraries(autoland_json PUBLIC autoland::base nlohmann_json::nlohmann_json)
endif()

autoland_add_library(core SOURCES
  src/core/camera.cpp
  src/core/costmaps.cpp
  src/core/depth.cpp
  src/core/depth_noise.cpp
  src/core/footprint_check.cpp
  src/core/detector.cpp
  src/core/mittal_detector.cpp
  src/core/nms.cpp
  src/core/pose.cpp
  src/core/selection.cpp
  src/core/site_list.cpp
  src/core/stream.cpp
)
target_include_directories(autoland_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
# sqrt without errno, and selects between floats without the assumption that arithmetic may trap, let the
# compiler vectorise the per-pixel loops. Neither changes a value: nothing here reads errno or FP exceptions.
target_compile_options(autoland_core PRIVATE -fno-math-errno -fno-trapping-math)
target_link_libraries(autoland_core
  PUBLIC autoland::base Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE nanoflann::nanoflann)

autoland_add_library(sim SOURCES src/sim/analytic_world.cpp)
target_link_libraries(autoland_sim PUBLIC autoland_core)

# autoland::sensor: the UAV's sensors as the datasets simulate them (OpenCV calib3d, ximgproc).
if(AUTOLAND_BUILD_DATASETS)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d ximgproc)
  autoland_add_library(sensor SOURCES src/sensor/stereo.cpp src/sensor/stereo_error.cpp src/sensor/pose_drift.cpp)
  target_link_libraries(autoland_sensor PUBLIC autoland_core PRIVATE opencv_calib3d opencv_ximgproc)
endif()

# autoland::baselines: Park, Forster, Hinzmann behind the detector interface (OpenCV ml for the forest).
if(AUTOLAND_BUILD_BASELINES)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc ml)
  autoland_add_library(baselines SOURCES
    src/baselines/common.cpp
    src/baselines/forster.cpp
    src/baselines/hinzmann.cpp
    src/baselines/hinzmann_classifier.cpp
    src/baselines/park.cpp
    src/baselines/px4slp.cpp
  )
  target_link_libraries(autoland_baselines PUBLIC autoland_core PRIVATE opencv_ml opencv_imgproc)
  autoland_reader_sources(src/baselines/hinzmann_classifier.cpp)  # hinzmann's model file
endif()

autoland_add_library(detectors SOURCES src/detectors/all.cpp)
target_link_libraries(autoland_detectors PUBLIC autoland::core)
if(AUTOLAND_BUILD_BASELINES)
  target_link_libraries(autoland_detectors PRIVATE autoland::baselines)
endif()

# autoland::plan: OctoMap occupancy, RRT* (OMPL), minimum-snap trajectories with NLopt time allocation.
if(AUTOLAND_BUILD_PLAN)
  find_package(octomap REQUIRED)
  find_package(ompl REQUIRED)
  find_package(NLopt REQUIRED)
  autoland_add_library(plan SOURCES src/plan/min_snap.cpp src/plan/occupancy.cpp src/plan/planner.cpp src/plan/exploration.cpp)
  target_include_directories(autoland_plan SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
  target_link_libraries(autoland_plan PUBLIC autoland_core PRIVATE ${OCTOMAP_LIBRARIES} ${OMPL_LIBRARIES} ${NLOPT_LIBRARIES})
endif()

autoland_install_component(core TARGETS autoland_base autoland_core autoland_sim)

if(AUTOLAND_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(AUTOLAND_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
