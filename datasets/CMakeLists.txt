# datasets/: the dataset format's reader and writer, pictures, and the detect job (autoland::io).
# Later: the Embree renderer and the EGL backend.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED)

autoland_add_library(io SOURCES
  src/io/analytic_dataset.cpp
  src/io/dataset.cpp
  src/io/detect_job.cpp
  src/io/files.cpp
  src/io/pictures.cpp
  src/io/sites_json.cpp
)
target_link_libraries(autoland_io
  PUBLIC autoland::core autoland::sim opencv_imgcodecs
  PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto)

include(GNUInstallDirs)
install(TARGETS autoland_io EXPORT autoland_io
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/autoland DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT autoland_io NAMESPACE autoland:: FILE autoland_ioTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autoland)

# autoland::datasets: the renderers (Embree, EGL), the sweep, the render job and verify.
if(AUTOLAND_BUILD_SCENES)
  find_package(embree 3 REQUIRED)
  find_package(TBB REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS EGL)
  find_library(AUTOLAND_GLESV2_LIBRARY GLESv2 REQUIRED)
  autoland_add_library(datasets SOURCES
    src/datasets/baseline_jobs.cpp
    src/datasets/egl_renderer.cpp
    src/datasets/plan_job.cpp
    src/datasets/embree_renderer.cpp
    src/datasets/render_job.cpp
    src/datasets/verify.cpp
  )
  target_link_libraries(autoland_datasets
    PUBLIC autoland::io autoland::scenes autoland::baselines autoland::plan
    PRIVATE embree TBB::tbb OpenGL::EGL ${AUTOLAND_GLESV2_LIBRARY} nlohmann_json::nlohmann_json)
  if(AUTOLAND_BUILD_TESTS)
    autoland_add_test(NAME render_test SOURCES test/render_test.cpp
      LIBS autoland::datasets nlohmann_json::nlohmann_json)
  endif()
  if(AUTOLAND_BUILD_BENCHMARKS)
    autoland_add_benchmark(NAME render_bench SOURCES bench/render_bench.cpp LIBS autoland::datasets)
  endif()
endif()

if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME io_test SOURCES test/dataset_test.cpp
    LIBS autoland::io autoland::sim nlohmann_json::nlohmann_json)
endif()
