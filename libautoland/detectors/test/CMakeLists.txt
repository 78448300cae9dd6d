# The registry in every build (mittal alone in the onboard build).
autoland_add_test(NAME detectors_test SOURCES registry_test.cpp LIBS autoland::detectors autoland::testing)
# Every detector of the build through the registry: the cross-checks name the baselines, and hostile depth is what the
# sanitizers must see (label sanitize; the 10,000-frame sweep is a slow test). Built where the baselines are.
if(AUTOLAND_BUILD_BASELINES)
  autoland_add_test(NAME all_detectors_test SOURCES all_detectors_test.cpp LIBS autoland::detectors autoland::sim autoland::testing)
  autoland_add_test(NAME hostile_depth_test SOURCES hostile_depth_test.cpp LIBS autoland::detectors autoland::sim
    autoland::testing SLOW "HostileDepth.Sweep*" LABELS sanitize)
endif()
