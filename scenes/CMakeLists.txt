# scenes/: procedural collapsed-city scenes (autoland::scenes): CGAL for hulls, booleans and PLY,
# assimp for glTF export and users' meshes. Below the dataset formats: it needs only the base.
find_package(CGAL 5 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(assimp 5 REQUIRED)
find_package(GDAL CONFIG REQUIRED)  # elevation rasters and orthophotos (raster.cpp only)

autoland_add_library(scenes SOURCES
  src/scenes/cgal_ops.cpp
  src/scenes/generator.cpp
  src/scenes/shapes.cpp
  src/scenes/import.cpp
  src/scenes/ply_header.cpp
  src/scenes/glb_header.cpp
  src/scenes/preview.cpp
  src/scenes/recipe.cpp
  src/scenes/scene.cpp
  src/scenes/scene_io.cpp
  src/scenes/survey.cpp
  src/scenes/las.cpp
  src/scenes/raster.cpp
  src/scenes/trimesh.cpp
)
target_link_libraries(autoland_scenes
  PUBLIC autoland::core opencv_imgproc
  PRIVATE autoland::json CGAL::CGAL assimp::assimp opencv_imgcodecs GDAL::GDAL)
# CGAL's headers are heavy: no -Wpedantic noise from them, and -O1 to keep the build inside CI's limits
# (half the compile time of -O2 for these two files; generating a city block takes the same 3.9 s and
# gives the same bytes). Compiled on their own, not in a unity batch.
set_source_files_properties(src/scenes/cgal_ops.cpp src/scenes/scene_io.cpp PROPERTIES COMPILE_OPTIONS "-O1;-w"
                            SKIP_UNITY_BUILD_INCLUSION ON)
# The readers: users' meshes through assimp with the PLY and glb checks before it, scene.json, the recipe.
autoland_reader_sources(src/scenes/import.cpp src/scenes/ply_header.cpp src/scenes/glb_header.cpp src/scenes/recipe.cpp
                        src/scenes/scene_io.cpp src/scenes/survey.cpp src/scenes/las.cpp src/scenes/raster.cpp)

if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME scenes_test SOURCES test/generator_test.cpp test/scene_io_test.cpp test/import_test.cpp test/survey_test.cpp test/raster_test.cpp
    LIBS autoland::scenes autoland::io autoland::json autoland::testing)
  # Survey files another program wrote (test/data/real/README.md).
  target_compile_definitions(scenes_test PRIVATE AUTOLAND_REAL_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data/real")
endif()
