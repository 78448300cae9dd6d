# libFuzzer targets for every reader of a file that comes from outside (docs/reliability.md). Built by the asan
# preset (clang, AddressSanitizer and UBSan), where the libraries that read outside files are compiled with
# coverage instrumentation (-fsanitize=fuzzer-no-link, autoland_reader_checks), so that the fuzzer sees their
# branches. scripts/fuzz.sh runs them; ctest
# runs each target once over its seed corpus and its regressions (fuzz.<target>.corpus).
add_library(autoland_fuzz_support STATIC support.cpp)
target_link_libraries(autoland_fuzz_support PUBLIC autoland::base)
autoland_reader_checks(autoland_fuzz_support)
set_target_properties(autoland_fuzz_support PROPERTIES UNITY_BUILD OFF)

# autoland_add_fuzzer(NAME LIBS...): fuzz_NAME, and its ctest over fuzz/corpus/NAME and fuzz/regressions/NAME.
function(autoland_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE autoland_fuzz_support ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  autoland_reader_checks(fuzz_${name})
  set_target_properties(fuzz_${name} PROPERTIES UNITY_BUILD OFF)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(NOT inputs)
    message(FATAL_ERROR "fuzz target ${name} has no seed corpus in fuzz/corpus/${name} (fuzz/make-seeds.sh)")
  endif()
  if(AUTOLAND_BUILD_TESTS)
    # Given files (not folders), libFuzzer runs each once and writes nothing.
    add_test(NAME fuzz.${name}.corpus COMMAND fuzz_${name} -rss_limit_mb=2048 ${inputs})
    set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS "unit;fuzz" TIMEOUT 600)
  endif()
endfunction()

autoland_add_fuzzer(dataset_manifest autoland::io)
autoland_add_fuzzer(dataset_images autoland::io)
autoland_add_fuzzer(json_files autoland::io autoland::eval autoland::scenes autoland::baselines)
autoland_add_fuzzer(mesh_import autoland::scenes)
autoland_add_fuzzer(survey_import autoland::scenes)
if(AUTOLAND_HAVE_ROS)
  autoland_add_fuzzer(bag_import autoland::ros1)
endif()
