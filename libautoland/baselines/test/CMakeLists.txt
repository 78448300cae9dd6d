autoland_add_test(NAME baselines_test SOURCES park_test.cpp forster_test.cpp hinzmann_test.cpp px4slp_test.cpp
  LIBS autoland::baselines autoland::sim autoland::testing)
# Hostile depth is what the sanitizers must see (label sanitize); the 10,000-frame sweep is a slow test.
autoland_add_test(NAME hostile_depth_test SOURCES hostile_depth_test.cpp LIBS autoland::baselines autoland::detectors autoland::sim
  autoland::testing SLOW "HostileDepth.Sweep*" LABELS sanitize)
