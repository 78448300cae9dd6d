# autoland::base: errors, crash-safe files, the seeded RNG, range checks, typed parameter tables.
autoland_add_library(base READER SOURCES src/files.cpp src/one_line.cpp src/params.cpp src/rng.cpp
  ${PROJECT_BINARY_DIR}/generated/revision.cpp)
# The revision changes with every commit: compiled on its own, so that a commit recompiles no unity batch.
set_source_files_properties(${PROJECT_BINARY_DIR}/generated/revision.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_features(autoland_base PUBLIC cxx_std_17)
