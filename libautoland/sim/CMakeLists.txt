# autoland::sim: analytic worlds ray cast exactly, for tests and small reproducible sequences.
autoland_add_library(sim SOURCES src/analytic_world.cpp)
target_link_libraries(autoland_sim PUBLIC autoland_core)
