# Small helpers shared by the parts of the build.

# autoland_add_test(NAME <name> SOURCES <files...> LIBS <targets...>)
# One Google Test executable; every TEST in it becomes its own ctest test.
function(autoland_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # Under the sanitizers (the asan preset) the tests run several times slower; a test that sweeps thousands of
  # inputs may sweep fewer there (AUTOLAND_SANITIZED, docs/reliability.md). Under an emulator (the arm64
  # preset's qemu) they run about 20 times slower and keep the same limit.
  if(AUTOLAND_SANITIZE)
    target_compile_definitions(${ARG_NAME} PRIVATE AUTOLAND_SANITIZED=1)
    gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1200)
  elseif(CMAKE_CROSSCOMPILING_EMULATOR)
    gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1200)
  else()
    gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()

# autoland_add_benchmark(NAME <name> SOURCES <files...> LIBS <targets...>)
function(autoland_add_benchmark)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} benchmark::benchmark)
endfunction()

# autoland_add_library(<part> SOURCES <files...> [INCLUDE_DIR <dir>])
# The library autoland_<part> with its namespaced alias autoland::<part> and export name <part>; the
# include directory (default: ./include of the calling directory) is public in the build and installed.
function(autoland_add_library PART)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR" "SOURCES" ${ARGN})
  if(NOT ARG_INCLUDE_DIR)
    set(ARG_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
  endif()
  add_library(autoland_${PART} ${ARG_SOURCES})
  add_library(autoland::${PART} ALIAS autoland_${PART})
  set_target_properties(autoland_${PART} PROPERTIES EXPORT_NAME ${PART} OUTPUT_NAME autoland_${PART})
  target_include_directories(autoland_${PART} PUBLIC
    $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()

# autoland_install_component(<component> TARGETS <targets...>)
# Installs the targets, the calling directory's include/autoland headers and the export set
# autoland_<component>Targets.cmake that autolandConfig.cmake loads for find_package(autoland COMPONENTS ...).
function(autoland_install_component COMPONENT)
  cmake_parse_arguments(ARG "" "" "TARGETS" ${ARGN})
  install(TARGETS ${ARG_TARGETS} EXPORT autoland_${COMPONENT}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/autoland DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT autoland_${COMPONENT} NAMESPACE autoland:: FILE autoland_${COMPONENT}Targets.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/autoland)
endfunction()
