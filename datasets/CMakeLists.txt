# autoland::datasets: the renderers (Embree, EGL) and the render job that writes the dataset with the stereo camera.
if(AUTOLAND_BUILD_SCENES)
  find_package(embree 3 REQUIRED)
  find_package(TBB REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS EGL)
  find_library(AUTOLAND_GLESV2_LIBRARY GLESv2 REQUIRED)
  autoland_add_library(datasets SOURCES
    src/egl_renderer.cpp
    src/embree_renderer.cpp
    src/sun_shadow_map.cpp
    src/texture_sampler.cpp
    src/render_job.cpp
    src/sensor_description.cpp
  )
  target_link_libraries(autoland_datasets
    PUBLIC autoland::io autoland::scenes autoland::sensor
    PRIVATE embree TBB::tbb OpenGL::EGL ${AUTOLAND_GLESV2_LIBRARY} autoland::json)
  if(AUTOLAND_BUILD_TESTS)
    autoland_add_test(NAME render_test SOURCES test/render_test.cpp
      LIBS autoland::datasets autoland::json autoland::testing)
    autoland_add_test(NAME stereo_test SOURCES test/stereo_test.cpp LIBS autoland::datasets autoland::sensor)
  endif()
  if(AUTOLAND_BUILD_BENCHMARKS)
    autoland_add_benchmark(NAME render_bench SOURCES bench/render_bench.cpp LIBS autoland::datasets TBB::tbb)
  endif()
endif()

