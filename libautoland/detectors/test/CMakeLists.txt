# The registry's cross-checks name the baselines: built where they are.
if(AUTOLAND_BUILD_BASELINES)
  autoland_add_test(NAME detectors_test SOURCES all_detectors_test.cpp LIBS autoland::detectors autoland::sim autoland::testing)
endif()
