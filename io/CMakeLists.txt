# autoland::io: the dataset's files (manifests, frames, pictures, shards, sites.json, params files), read where they are
# written (docs/conventions.md).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(OpenSSL REQUIRED)

autoland_add_library(io READER SOURCES
  src/dataset.cpp
  src/hash.cpp
  src/json_codecs.cpp
  src/params_file.cpp
  src/pictures.cpp
  src/sensor_description.cpp
  src/sensor_json.cpp
  src/shard.cpp
  src/sites_json.cpp
  src/verify.cpp
)
target_link_libraries(autoland_io
  PUBLIC autoland::core opencv_imgcodecs
  PRIVATE autoland::json OpenSSL::Crypto)

autoland_install_component(io TARGETS autoland_io autoland_json)

if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME io_test SOURCES test/dataset_test.cpp test/sensor_json_test.cpp LIBS autoland::io autoland::json autoland::testing)
endif()
