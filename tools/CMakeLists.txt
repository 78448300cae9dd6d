# tools/: the autoland program (docs/architecture.md).
#   autoland::jobs  one library call per job (detect, dataset analytic, plan, train, tune), each built
#                   when the parts it needs are
#   autoland        the command line: a table of subcommands, one source file each, thin over the jobs
#                   and the libraries
find_package(CLI11 REQUIRED)

set(_jobs src/detect.cpp src/analytic.cpp)
set(_cli cli/main.cpp cli/common.cpp cli/detect.cpp cli/dataset.cpp)
set(_subcommands "detect;dataset analytic;dataset verify;dataset merge")
if(AUTOLAND_BUILD_PLAN)
  list(APPEND _jobs src/plan.cpp)
  list(APPEND _cli cli/plan.cpp)
  list(APPEND _subcommands "plan")
endif()
if(AUTOLAND_BUILD_BASELINES)
  list(APPEND _jobs src/train.cpp)
  list(APPEND _cli cli/train.cpp)
  list(APPEND _subcommands "train hinzmann")
endif()
if(AUTOLAND_BUILD_SCENES)
  list(APPEND _cli cli/scene.cpp cli/render.cpp)
  list(APPEND _subcommands "scene generate;scene import;scene preview;render")
endif()
if(AUTOLAND_BUILD_EVAL)
  list(APPEND _jobs src/tune.cpp)
  list(APPEND _cli cli/eval.cpp cli/tune.cpp)
  list(APPEND _subcommands "eval;eval truth;eval regress;tune")
endif()
list(JOIN _subcommands ", " _subcommand_text)
message(STATUS "autoland subcommands: ${_subcommand_text}")

list(TRANSFORM _jobs PREPEND jobs/)
add_library(autoland_jobs ${_jobs})
add_library(autoland::jobs ALIAS autoland_jobs)
target_include_directories(autoland_jobs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/jobs/include)
target_link_libraries(autoland_jobs PUBLIC autoland::io autoland::detectors PRIVATE autoland::sim autoland::json)
if(AUTOLAND_BUILD_PLAN)
  target_link_libraries(autoland_jobs PUBLIC autoland::plan)
endif()
if(AUTOLAND_BUILD_BASELINES)
  target_link_libraries(autoland_jobs PRIVATE autoland::baselines)
endif()
if(AUTOLAND_BUILD_EVAL)
  target_link_libraries(autoland_jobs PUBLIC autoland::eval PRIVATE autoland::scenes)
endif()

add_executable(autoland ${_cli})
target_link_libraries(autoland PRIVATE autoland::jobs autoland::detectors CLI11::CLI11)
if(AUTOLAND_BUILD_SCENES)
  target_link_libraries(autoland PRIVATE autoland::scenes autoland::datasets)
endif()
# CLI11 is header-only and heavy: parsed once for all the subcommands' files.
target_precompile_headers(autoland PRIVATE <CLI/CLI.hpp>)
install(TARGETS autoland RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AUTOLAND_BUILD_TESTS)
  add_test(NAME cli.bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/cli_test.sh $<TARGET_FILE:autoland>
           ${CMAKE_CURRENT_BINARY_DIR}/cli_test_work)
  set_tests_properties(cli.bad_input PROPERTIES TIMEOUT 300 LABELS cli)
  if(TARGET autoland_datasets)
    add_test(NAME cli.render_faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/render_faults.sh $<TARGET_FILE:autoland>
             ${CMAKE_CURRENT_BINARY_DIR}/render_faults_work)
    set_tests_properties(cli.render_faults PROPERTIES TIMEOUT 600 LABELS cli RUN_SERIAL TRUE)
    add_test(NAME cli.baselines COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/baselines_cli.sh $<TARGET_FILE:autoland>
             ${CMAKE_CURRENT_BINARY_DIR}/baselines_cli_work)
    set_tests_properties(cli.baselines PROPERTIES TIMEOUT 600 LABELS cli)
    add_test(NAME cli.plan COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/plan_cli.sh $<TARGET_FILE:autoland>
             ${CMAKE_CURRENT_BINARY_DIR}/plan_cli_work)
    set_tests_properties(cli.plan PROPERTIES TIMEOUT 600 LABELS cli)
    add_test(NAME cli.eval_report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/eval_cli.sh $<TARGET_FILE:autoland>
             ${CMAKE_CURRENT_BINARY_DIR}/eval_cli_work)
    set_tests_properties(cli.eval_report PROPERTIES TIMEOUT 600 LABELS "cli;eval")
    add_test(NAME eval.regress_golden_sites
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/regress_cli.sh $<TARGET_FILE:autoland>
                     ${CMAKE_CURRENT_BINARY_DIR}/regress_cli_work ${PROJECT_SOURCE_DIR}/eval/test/golden/rubble-small-seed3.json)
    set_tests_properties(eval.regress_golden_sites PROPERTIES TIMEOUT 600 LABELS "eval;regression")
    add_test(NAME slurm.array_render_equals_one_process
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/slurm_test.sh $<TARGET_FILE:autoland>
                     ${CMAKE_CURRENT_BINARY_DIR}/slurm_test_work ${PROJECT_SOURCE_DIR})
    set_tests_properties(slurm.array_render_equals_one_process PROPERTIES TIMEOUT 900 LABELS slurm RUN_SERIAL TRUE)
  endif()
endif()
