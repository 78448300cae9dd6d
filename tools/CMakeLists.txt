# The autoland program: one subcommand per job, each a thin layer over the libraries.
find_package(CLI11 REQUIRED)
add_executable(autoland autoland.cpp)
target_link_libraries(autoland PRIVATE autoland::io autoland::baselines CLI11::CLI11)
if(TARGET autoland_scenes)
  target_link_libraries(autoland PRIVATE autoland::scenes autoland::datasets autoland::eval)
endif()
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
