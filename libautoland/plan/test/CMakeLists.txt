autoland_add_test(NAME plan_test SOURCES plan_test.cpp exploration_test.cpp frontier_test.cpp LIBS autoland::plan autoland::sim autoland::testing)
