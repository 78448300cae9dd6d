# autoland::plan: OctoMap occupancy, RRT* (OMPL), minimum-snap trajectories with NLopt time allocation.
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)
find_package(NLopt REQUIRED)
autoland_add_library(plan SOURCES src/min_snap.cpp src/occupancy.cpp src/planner.cpp src/exploration.cpp src/frontier.cpp)
target_include_directories(autoland_plan SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(autoland_plan PUBLIC autoland_core PRIVATE ${OCTOMAP_LIBRARIES} ${OMPL_LIBRARIES} ${NLOPT_LIBRARIES})
