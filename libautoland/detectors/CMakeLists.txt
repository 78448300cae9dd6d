# autoland::detectors: the process-wide registry with every detector of this build.
autoland_add_library(detectors SOURCES src/all.cpp)
target_link_libraries(autoland_detectors PUBLIC autoland::core)
if(AUTOLAND_BUILD_BASELINES)
  target_link_libraries(autoland_detectors PRIVATE autoland::baselines)
endif()
