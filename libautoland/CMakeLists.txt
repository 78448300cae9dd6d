# libautoland: the library that also flies, bottom to top (docs/architecture.md). Each part is a folder of its own
# with its headers (<part>/include/autoland/<part>/), its sources (src/) and its tests (test/): a part that includes
# the headers of another must link it, or it does not compile.
#   autoland::base       errors, crash-safe files, the seeded RNG, range checks, typed parameter tables
#   autoland::json       reading JSON files with format and version checks (nlohmann-json); not onboard
#   autoland::core       detector, costmaps, site list, selection (OpenCV core+imgproc, Eigen, nanoflann)
#   autoland::sim        analytic worlds ray cast exactly, for tests and small reproducible sequences
#   autoland::sensor     the stereo camera (SGBM and its analytic model) and drifting pose estimates
#   autoland::baselines  Park, Forster, Hinzmann behind the detector interface
#   autoland::detectors  the process-wide registry with every detector of this build
#   autoland::plan       OctoMap occupancy, RRT* (OMPL), minimum-snap trajectories (NLopt)
#   autoland::testing    what the tests of every part share (cameras, frames, reference implementations); tests only

add_subdirectory(base)
if(AUTOLAND_NEED_JSON)
  add_subdirectory(json)
endif()
add_subdirectory(core)
add_subdirectory(sim)
if(AUTOLAND_BUILD_DATASETS)
  add_subdirectory(sensor)
endif()
if(AUTOLAND_BUILD_BASELINES)
  add_subdirectory(baselines)
endif()
add_subdirectory(detectors)
if(AUTOLAND_BUILD_PLAN)
  add_subdirectory(plan)
endif()

autoland_install_component(core TARGETS autoland_base autoland_core autoland_sim)

if(AUTOLAND_BUILD_TESTS OR AUTOLAND_BUILD_BENCHMARKS)
  add_subdirectory(testing)
endif()
# The tests of each part, after the parts and the shared test support they link.
if(AUTOLAND_BUILD_TESTS)
  add_subdirectory(core/test)
  if(AUTOLAND_BUILD_DATASETS)
    add_subdirectory(sensor/test)
  endif()
  if(AUTOLAND_BUILD_BASELINES)
    add_subdirectory(baselines/test)
  endif()
  add_subdirectory(detectors/test)
  if(AUTOLAND_BUILD_PLAN)
    add_subdirectory(plan/test)
  endif()
endif()
if(AUTOLAND_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
