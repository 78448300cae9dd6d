autoland_add_test(NAME baselines_test SOURCES park_test.cpp forster_test.cpp hinzmann_test.cpp px4slp_test.cpp
  LIBS autoland::baselines autoland::sim autoland::testing)
