autoland_add_test(NAME core_test
  SOURCES costmaps_test.cpp detector_test.cpp params_test.cpp site_list_test.cpp camera_test.cpp
  LIBS autoland::core autoland::sim autoland::detectors)
if(AUTOLAND_HAVE_PCL)
  autoland_add_test(NAME normals_pcl_test SOURCES normals_pcl_test.cpp
    LIBS autoland::core autoland::sim PCLNormals::PCLNormals)
endif()
if(AUTOLAND_BUILD_BASELINES)
  autoland_add_test(NAME baselines_test SOURCES baselines_test.cpp LIBS autoland::baselines autoland::detectors autoland::sim)
endif()
if(AUTOLAND_BUILD_PLAN)
  autoland_add_test(NAME plan_test SOURCES plan_test.cpp exploration_test.cpp LIBS autoland::plan autoland::sim)
endif()
