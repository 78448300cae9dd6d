cmake_minimum_required(VERSION 3.22)
project(autoland VERSION 0.1.1 LANGUAGES CXX
        DESCRIPTION "Vision-based landing-site detection for UAVs on collapsed buildings")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Parts of the build. The onboard preset turns everything off but the core and its tests.
option(AUTOLAND_BUILD_TESTS "Build the Google Test suites" ON)
option(AUTOLAND_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(AUTOLAND_BUILD_BASELINES "Build autoland::baselines (Park, Forster, Hinzmann)" ON)
option(AUTOLAND_BUILD_PLAN "Build autoland::plan (OctoMap, OMPL, NLopt)" ON)
option(AUTOLAND_BUILD_DATASETS "Build autoland::io (dataset reader/writer)" ON)
option(AUTOLAND_BUILD_SCENES "Build autoland::scenes (procedural scenes; CGAL, assimp)" ON)
option(AUTOLAND_BUILD_EVAL "Build autoland::eval (ground truth, metrics, reports)" ON)
option(AUTOLAND_BUILD_MISSION "Build autoland::mission (exploration, TSDF mesh; Open3D)" ON)
option(AUTOLAND_BUILD_TOOLS "Build the autoland program" ON)
option(AUTOLAND_BUILD_ROS "Build the ROS 1 node autoland_detector, `autoland ros play` and `dataset import-bag` when ROS 1 is found" OFF)
option(AUTOLAND_WITH_PCL "Use PCL as a reference in benchmarks and tests (never in core)" ON)
option(AUTOLAND_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUTOLAND_BUILD_FUZZ "Build the libFuzzer targets (clang; the asan preset)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AutolandHelpers)
include(GNUInstallDirs)

if(AUTOLAND_SANITIZE)
  # UBSan's findings stop the test that meets them (a report alone would leave the test green). Its object-size
  # check is left out: ASan's shadow memory catches every out-of-bounds access that check would, and the check
  # stops clang from inlining (a 10-line Eigen covariance kept 115 functions out of line with it, 27 without),
  # which made the detectors' tests 30 times slower than the release build (docs/reliability.md). The null,
  # alignment and pointer-overflow checks keep Eigen's small functions out of line as well (the renderer's unity
  # file: 55 out of line with them, none without): they are left to the libraries that read outside files
  # (autoland_reader_checks), where speed does not matter and the fuzz targets run; a null dereference elsewhere is
  # still ASan's SEGV report.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=object-size,null,alignment,pointer-overflow
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # Only the libraries a binary uses, as Debian's gcc links everywhere but under -fsanitize (clang's runtime is
  # static here): without it every sanitized program loaded every OpenCV module that ROS's cv_bridge names, and Qt
  # and FFmpeg behind them (438 libraries for autoland, 241 with it), and spent most of its start in the loader.
  add_link_options(-fsanitize=address,undefined LINKER:--as-needed)
endif()
if(AUTOLAND_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AUTOLAND_BUILD_FUZZ needs clang (libFuzzer); configure with the asan preset")
  endif()
  # Coverage for libFuzzer in the libraries that read outside files (autoland_reader_checks); the targets link the
  # fuzzer's main.
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# What needs what (docs/architecture.md): the evaluation judges on the scenes' meshes with the renderer;
# the renderer (part of datasets/) needs the scenes; the tools need the dataset formats.
if(AUTOLAND_BUILD_EVAL AND NOT (AUTOLAND_BUILD_SCENES AND AUTOLAND_BUILD_DATASETS))
  message(FATAL_ERROR "AUTOLAND_BUILD_EVAL needs AUTOLAND_BUILD_SCENES and AUTOLAND_BUILD_DATASETS")
endif()
if(AUTOLAND_BUILD_SCENES AND NOT AUTOLAND_BUILD_DATASETS)
  message(FATAL_ERROR "AUTOLAND_BUILD_SCENES needs AUTOLAND_BUILD_DATASETS (the renderer writes datasets)")
endif()
if(AUTOLAND_BUILD_TOOLS AND NOT AUTOLAND_BUILD_DATASETS)
  message(FATAL_ERROR "AUTOLAND_BUILD_TOOLS needs AUTOLAND_BUILD_DATASETS")
endif()
# JSON files are read and written by everything above the core.
set(AUTOLAND_NEED_JSON OFF)
if(AUTOLAND_BUILD_DATASETS OR AUTOLAND_BUILD_SCENES)
  set(AUTOLAND_NEED_JSON ON)
endif()

# Core dependencies: what flies.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The arm64 cross build finds core and imgproc by their files (OpenCVConfig.cmake is not installable there).
option(AUTOLAND_OPENCV_FROM_LIBRARIES "Find OpenCV core and imgproc by their files (the arm64 cross build)" OFF)
if(AUTOLAND_OPENCV_FROM_LIBRARIES)
  include(OpenCVFromLibraries)
else()
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
endif()
find_package(nanoflann REQUIRED)

if(AUTOLAND_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(AUTOLAND_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
set(AUTOLAND_HAVE_PCL OFF)
if(AUTOLAND_WITH_PCL AND (AUTOLAND_BUILD_TESTS OR AUTOLAND_BUILD_BENCHMARKS))
  find_package(PCLNormals QUIET)
  if(PCLNormals_FOUND)
    set(AUTOLAND_HAVE_PCL ON)
  else()
    message(STATUS "PCL not found: the PCL reference benchmark and test are not built")
  endif()
endif()

# The git revision goes into every dataset.json; "unknown" outside a checkout.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE AUTOLAND_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR AUTOLAND_GIT_REVISION STREQUAL "")
  set(AUTOLAND_GIT_REVISION "unknown")
endif()
set(AUTOLAND_HAVE_ROS OFF)
if(AUTOLAND_BUILD_ROS AND AUTOLAND_BUILD_DATASETS)
  include(AutolandRos1)  # outside the onboard core: the node is a tool beside it
endif()
set(AUTOLAND_HAVE_MISSION OFF)
if(AUTOLAND_BUILD_MISSION AND AUTOLAND_BUILD_EVAL AND AUTOLAND_BUILD_PLAN AND AUTOLAND_BUILD_TOOLS)
  set(AUTOLAND_HAVE_MISSION ON)
endif()
configure_file(cmake/config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/autoland/config.hpp @ONLY)
configure_file(cmake/revision.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp @ONLY)

add_subdirectory(libautoland)
if(AUTOLAND_BUILD_DATASETS)
  add_subdirectory(io)
  add_subdirectory(datasets)
endif()
if(AUTOLAND_BUILD_SCENES)
  add_subdirectory(scenes)
endif()
if(AUTOLAND_BUILD_EVAL)
  add_subdirectory(eval)
endif()
if(AUTOLAND_HAVE_MISSION)
  add_subdirectory(mission)
endif()
if(AUTOLAND_HAVE_ROS)
  add_subdirectory(ros1)
endif()
if(AUTOLAND_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(AUTOLAND_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(AutolandPackage)

if(AUTOLAND_BUILD_TESTS)
  string(REPLACE ";" "|" _consumer_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  # examples/ builds against the installed package as an outside project, and each example runs.
  set(_examples_bin)
  if(AUTOLAND_BUILD_TOOLS)
    set(_examples_bin "-DAUTOLAND_BIN=$<TARGET_FILE:autoland>")
  endif()
  add_test(NAME package.examples
           COMMAND ${CMAKE_COMMAND}
                   -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/examples ${_examples_bin}
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/package_consumer_test
                   "-DCONSUMER_LINK_FLAGS=$<$<BOOL:${AUTOLAND_SANITIZE}>:-fsanitize=address,undefined>"
                   "-DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}" "-DEMULATOR=${_consumer_emulator}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/TestPackageConsumer.cmake)
  set_tests_properties(package.examples PROPERTIES TIMEOUT 600 LABELS "integration;package")
  # Every test carries exactly one tier label (cmake/AutolandHelpers.cmake, docs/testing.md); the check first shows
  # that it catches a deliberately unlabelled test and a test with two tiers in a fixture project of its own.
  add_test(NAME tests.tier_labels
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSELF_TEST=${CMAKE_BINARY_DIR}/tier_labels_fixture
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CheckTestTiers.cmake)
  set_tests_properties(tests.tier_labels PROPERTIES TIMEOUT 120 LABELS unit)
  # Each part's headers are in an include folder of its own: a file that includes a part its target does not link
  # fails to compile. The test builds one probe file both ways (cmake/CheckUndeclaredInclude.cmake).
  add_library(autoland_include_probe_declared OBJECT EXCLUDE_FROM_ALL test/include_probe/probe.cpp)
  target_link_libraries(autoland_include_probe_declared PRIVATE autoland::core autoland::sim)
  add_library(autoland_include_probe_undeclared OBJECT EXCLUDE_FROM_ALL test/include_probe/probe.cpp)
  target_link_libraries(autoland_include_probe_undeclared PRIVATE autoland::core)
  add_test(NAME tests.undeclared_include
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CheckUndeclaredInclude.cmake)
  set_tests_properties(tests.undeclared_include PROPERTIES TIMEOUT 300 LABELS unit)
  # The size limits and the include graph of docs/architecture.md, on the sources as they are.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME tests.source_sizes COMMAND ${Python3_EXECUTABLE} scripts/check-sizes.py WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    add_test(NAME tests.include_graph COMMAND ${Python3_EXECUTABLE} scripts/include-graph.py WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(tests.source_sizes tests.include_graph PROPERTIES TIMEOUT 60 LABELS unit)
  else()
    message(STATUS "autoland: no python3: tests.source_sizes and tests.include_graph are not added")
  endif()
endif()
