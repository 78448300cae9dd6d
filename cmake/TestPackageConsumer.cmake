# Installs the build tree into a scratch prefix, then configures and builds examples/ against it as an outside project
# (find_package(autoland COMPONENTS core [io])) and runs each example that was built: flat_plane always; with
# AUTOLAND_BIN (a build with the tools), detect_depth_image and stream_dataset on a small analytic dataset it writes.
# Run by ctest (package.examples).
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
# A cross build's consumer is cross-built with the same toolchain and run under its emulator.
set(toolchain_arg "")
if(TOOLCHAIN_FILE)
  set(toolchain_arg "-DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release ${toolchain_arg}
                        "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINK_FLAGS}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer project failed (${rc})")
endif()
string(REPLACE "|" ";" emulator "${EMULATOR}")
# run_example(NAME PATTERN ARGS...): runs build/NAME with ARGS; its output must match PATTERN.
function(run_example name pattern)
  execute_process(COMMAND ${emulator} "${WORK_DIR}/build/${name}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${name} said: ${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the example ${name} failed (${rc})")
  endif()
  if(NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "the example ${name}'s output does not match '${pattern}'")
  endif()
endfunction()
run_example(flat_plane "candidates=[1-9]")
if(AUTOLAND_BIN)
  foreach(example detect_depth_image stream_dataset)
    if(NOT EXISTS "${WORK_DIR}/build/${example}")
      message(FATAL_ERROR "the example ${example} was not built against a full install")
    endif()
  endforeach()
  execute_process(COMMAND "${AUTOLAND_BIN}" dataset analytic --world flat-roof --out "${WORK_DIR}/dataset" RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "autoland dataset analytic failed (${rc})")
  endif()
  file(GLOB depths "${WORK_DIR}/dataset/analytic-flat-roof/depth/*.png")
  list(SORT depths)
  list(GET depths 0 first)
  # The first view of the flat-roof sequence is a nadir view from 10 m (its frame id, p00000_h10_t00_y000).
  run_example(detect_depth_image "candidates=[1-9].*site 1: " "${first}" 10)
  run_example(stream_dataset "frames=[1-9][0-9]* sites=[1-9][0-9]* clusters=[1-9]" "${WORK_DIR}/dataset")
endif()
