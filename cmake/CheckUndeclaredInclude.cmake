# tests.undeclared_include: an include of a part that the target does not link fails to compile. Builds the probe
# (test/include_probe/probe.cpp, which includes autoland/sim/analytic_world.hpp) with autoland::sim linked, which
# must compile, and with only autoland::core linked, which must fail for want of that header (as GCC or clang says it).
# Usage: cmake -DBUILD_DIR=<build tree> -P CheckUndeclaredInclude.cmake
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target autoland_include_probe_declared
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the probe that links autoland::sim does not compile:\n${out}")
endif()
message(STATUS "declared: the probe compiles where autoland::sim is linked")
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target autoland_include_probe_undeclared
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "the probe compiled with only autoland::core linked: an include of autoland::sim was found "
                      "without linking it (the parts' include folders are shared again)")
endif()
# GCC: "...: fatal error: autoland/sim/analytic_world.hpp: No such file or directory"; clang (the asan preset):
# "...: fatal error: 'autoland/sim/analytic_world.hpp' file not found".
string(REGEX MATCH "[^\n]*autoland/sim/analytic_world.hpp(: No such file or directory|' file not found)" line "${out}")
if(line STREQUAL "")
  message(FATAL_ERROR "the undeclared probe failed, but not for want of the header:\n${out}")
endif()
message(STATUS "undeclared: refused by the compiler: ${line}")
