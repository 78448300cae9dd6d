# datasets/: two parts (docs/architecture.md).
#   autoland::io        the file formats: the dataset's reader and writer, verify and merge, sites.json,
#                       PARAMS.json, pictures, hashes
#   autoland::datasets  the renderers (Embree, EGL), the sweep and the resumable, shardable render job
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(OpenSSL REQUIRED)

autoland_add_library(io READER SOURCES
  src/io/dataset.cpp
  src/io/hash.cpp
  src/io/params_file.cpp
  src/io/pictures.cpp
  src/io/shard.cpp
  src/io/sites_json.cpp
  src/io/verify.cpp
)
target_link_libraries(autoland_io
  PUBLIC autoland::core opencv_imgcodecs
  PRIVATE autoland::json OpenSSL::Crypto)

autoland_install_component(io TARGETS autoland_io autoland_json)

# The renderer needs the scenes it renders.
if(AUTOLAND_BUILD_SCENES)
  find_package(embree 3 REQUIRED)
  find_package(TBB REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS EGL)
  find_library(AUTOLAND_GLESV2_LIBRARY GLESv2 REQUIRED)
  autoland_add_library(datasets SOURCES
    src/datasets/egl_renderer.cpp
    src/datasets/embree_renderer.cpp
    src/datasets/render_job.cpp
  )
  target_link_libraries(autoland_datasets
    PUBLIC autoland::io autoland::scenes autoland::sensor
    PRIVATE embree TBB::tbb OpenGL::EGL ${AUTOLAND_GLESV2_LIBRARY} autoland::json)
  if(AUTOLAND_BUILD_TESTS)
    autoland_add_test(NAME render_test SOURCES test/render_test.cpp
      LIBS autoland::datasets autoland::json)
    autoland_add_test(NAME stereo_test SOURCES test/stereo_test.cpp LIBS autoland::datasets autoland::sensor)
  endif()
  if(AUTOLAND_BUILD_BENCHMARKS)
    autoland_add_benchmark(NAME render_bench SOURCES bench/render_bench.cpp LIBS autoland::datasets TBB::tbb)
  endif()
endif()

if(AUTOLAND_BUILD_TESTS AND AUTOLAND_BUILD_TOOLS)
  # The reader is tested on datasets that the analytic and detect jobs (tools/jobs) write.
  autoland_add_test(NAME io_test SOURCES test/dataset_test.cpp
    LIBS autoland::io autoland::jobs autoland::sim autoland::json)
endif()
