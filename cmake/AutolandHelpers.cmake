# Small helpers shared by the parts of the build.

# Test tiers (docs/testing.md): every test carries exactly one of the labels unit (a library function, seconds),
# integration (a command or a service end to end, about a minute at most) and slow (long sweeps, missions, kill
# loops); other labels (cli, ros, reliability, sanitize, ...) stand beside it. scripts/test.sh picks tiers by label,
# and the test tests.tier_labels (cmake/CheckTestTiers.cmake) fails when a test has no tier or two.
set(AUTOLAND_TEST_TIERS unit integration slow)

# autoland_add_test(NAME <name> SOURCES <files...> LIBS <targets...> [TIER <tier>] [SLOW <gtest filter>]
#                   [LABELS <labels...>] [COST <n>] [TIMEOUT <s>])
# One Google Test executable; every TEST in it becomes its own ctest test, labelled TIER (unit unless given) and
# LABELS. SLOW names, as a Google Test filter (Suite.Name patterns joined by ':'), the tests of the executable that
# belong to the slow tier instead. COST marks an executable of long tests: ctest starts the costliest first (on a
# fresh build it has no timings of its own), so that a long test does not run alone at the end while the other
# core idles. TIMEOUT is each test's limit in a native build (300 s unless given).
function(autoland_add_test)
  cmake_parse_arguments(ARG "" "NAME;COST;TIMEOUT;TIER;SLOW" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT ARG_TIER)
    set(ARG_TIER unit)
  endif()
  if(NOT ARG_TIER IN_LIST AUTOLAND_TEST_TIERS)
    message(FATAL_ERROR "autoland_add_test(${ARG_NAME}): TIER '${ARG_TIER}' is none of ${AUTOLAND_TEST_TIERS}")
  endif()
  set(_cost)
  if(ARG_COST)
    set(_cost COST ${ARG_COST})
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # Under the sanitizers (the asan preset) the tests run several times slower; a test that sweeps thousands of
  # inputs may sweep fewer there (AUTOLAND_SANITIZED, docs/reliability.md). Under an emulator (the arm64
  # preset's qemu) they run about 20 times slower and keep the same limit.
  set(_timeout ${ARG_TIMEOUT})
  set(_discovery 60)
  if(AUTOLAND_SANITIZE)
    target_compile_definitions(${ARG_NAME} PRIVATE AUTOLAND_SANITIZED=1)
    set(_timeout 1200)
    set(_discovery 120)
  elseif(CMAKE_CROSSCOMPILING_EMULATOR)
    set(_timeout 1200)
    set(_discovery 120)
  endif()
  set(_filter)
  if(ARG_SLOW)
    set(_filter TEST_FILTER "-${ARG_SLOW}")
    gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT ${_discovery} TEST_FILTER "${ARG_SLOW}" TEST_LIST ${ARG_NAME}_SLOW_TESTS
      PROPERTIES TIMEOUT ${_timeout} LABELS slow ${_cost})
  endif()
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT ${_discovery} ${_filter} TEST_LIST ${ARG_NAME}_TESTS
    PROPERTIES TIMEOUT ${_timeout} LABELS ${ARG_TIER} ${_cost})
  if(ARG_LABELS)
    # gtest_discover_tests passes its properties through a flattened list, which cannot carry a list of labels: a
    # file that ctest reads after the discovered tests' gives each of them its tier and LABELS.
    set(_extra "${ARG_LABELS}")
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_labels.cmake)
    file(WRITE ${_file} "foreach(_t IN LISTS ${ARG_NAME}_SLOW_TESTS)\n"
                        "  set_tests_properties(\"\${_t}\" PROPERTIES LABELS \"slow;${_extra}\")\n"
                        "endforeach()\n"
                        "foreach(_t IN LISTS ${ARG_NAME}_TESTS)\n"
                        "  set_tests_properties(\"\${_t}\" PROPERTIES LABELS \"${ARG_TIER};${_extra}\")\n"
                        "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_file})
  endif()
endfunction()

# autoland_add_benchmark(NAME <name> SOURCES <files...> LIBS <targets...>)
function(autoland_add_benchmark)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} benchmark::benchmark)
endfunction()

# autoland_reader_checks(<target>): a library that reads files from outside (manifests, images, meshes, JSON,
# bags; the fuzz targets call it). Under the sanitizers it keeps UBSan's null, alignment and pointer-overflow
# checks, which the rest of the build leaves out for speed (CMakeLists.txt); with the fuzz targets it carries
# libFuzzer's coverage instrumentation, so that the fuzzer sees its branches.
function(_autoland_reader_options OUT)
  set(_opts)
  if(AUTOLAND_SANITIZE)
    list(APPEND _opts -fsanitize=null,alignment,pointer-overflow)
  endif()
  if(AUTOLAND_BUILD_FUZZ)
    list(APPEND _opts -fsanitize=fuzzer-no-link)
  endif()
  set(${OUT} ${_opts} PARENT_SCOPE)
endfunction()
function(autoland_reader_checks TARGET)
  _autoland_reader_options(_opts)
  if(_opts)
    target_compile_options(${TARGET} PRIVATE ${_opts})
  endif()
endfunction()

# autoland_reader_sources(<files...>): the same for the reading files of a library that mostly computes (the
# scenes' importers beside their generator, the regression check's readers beside the evaluation). Each is then
# compiled on its own, out of the unity batches, in those builds.
function(autoland_reader_sources)
  _autoland_reader_options(_opts)
  if(_opts)
    set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS ${_opts})
    set_property(SOURCE ${ARGN} PROPERTY SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endfunction()

# autoland_add_library(<part> SOURCES <files...> [INCLUDE_DIR <dir>] [READER])
# The library autoland_<part> with its namespaced alias autoland::<part> and export name <part>; the
# include directory (default: ./include of the calling directory, holding autoland/<part>/) is public in the build
# and installed; it is the part's alone, so that a file that includes a part it does not link fails to compile.
# READER: it reads files from outside (autoland_reader_checks).
function(autoland_add_library PART)
  cmake_parse_arguments(ARG "READER" "INCLUDE_DIR" "SOURCES" ${ARGN})
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  add_library(autoland_${PART} ${ARG_SOURCES})
  add_library(autoland::${PART} ALIAS autoland_${PART})
  set_target_properties(autoland_${PART} PROPERTIES EXPORT_NAME ${PART} OUTPUT_NAME autoland_${PART})
  target_include_directories(autoland_${PART} PUBLIC
    $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(autoland_${PART} PROPERTIES AUTOLAND_INCLUDE_DIR ${ARG_INCLUDE_DIR})
  if(ARG_READER)
    autoland_reader_checks(autoland_${PART})
  endif()
endfunction()

# autoland_install_component(<component> TARGETS <targets...>)
# Installs the targets, the headers of each (its include folder's autoland/) and the export set
# autoland_<component>Targets.cmake that autolandConfig.cmake loads for find_package(autoland COMPONENTS ...).
function(autoland_install_component COMPONENT)
  cmake_parse_arguments(ARG "" "" "TARGETS" ${ARGN})
  install(TARGETS ${ARG_TARGETS} EXPORT autoland_${COMPONENT}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  foreach(_target IN LISTS ARG_TARGETS)
    get_target_property(_dir ${_target} AUTOLAND_INCLUDE_DIR)
    install(DIRECTORY ${_dir}/autoland DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endforeach()
  install(EXPORT autoland_${COMPONENT} NAMESPACE autoland:: FILE autoland_${COMPONENT}Targets.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autoland)
endfunction()
