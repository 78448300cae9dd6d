# tools/: the autoland program (docs/architecture.md).
#   autoland::jobs  one library call per job (detect, dataset analytic, plan, train, tune), each built
#                   when the parts it needs are
#   autoland        the command line: a table of subcommands, one source file each, thin over the jobs
#                   and the libraries
find_package(CLI11 REQUIRED)

set(_jobs src/detect.cpp src/analytic.cpp src/stereo.cpp)
set(_cli cli/main.cpp cli/common.cpp cli/detect.cpp cli/dataset.cpp)
set(_subcommands "detect;dataset analytic;dataset verify;dataset merge;dataset stereo-error")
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
  list(APPEND _subcommands "scene generate;scene import;scene import-survey;scene preview;render")
endif()
if(AUTOLAND_BUILD_EVAL)
  list(APPEND _jobs src/tune.cpp src/states.cpp)
  list(APPEND _cli cli/eval.cpp cli/tune.cpp)
  list(APPEND _subcommands "eval;eval truth;eval regress;eval merge;eval states;tune")
endif()
if(AUTOLAND_HAVE_MISSION)
  list(APPEND _cli cli/mission.cpp cli/campaign.cpp)
  list(APPEND _subcommands "mission;campaign;campaign merge")
endif()
if(AUTOLAND_HAVE_ROS)
  list(APPEND _cli cli/ros.cpp)
  list(APPEND _subcommands "ros play;dataset import-bag")
endif()
list(JOIN _subcommands ", " _subcommand_text)
message(STATUS "autoland subcommands: ${_subcommand_text}")

list(TRANSFORM _jobs PREPEND jobs/)
add_library(autoland_jobs ${_jobs})
add_library(autoland::jobs ALIAS autoland_jobs)
target_include_directories(autoland_jobs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/jobs/include)
target_link_libraries(autoland_jobs PUBLIC autoland::io autoland::detectors autoland::sensor PRIVATE autoland::sim autoland::json)
if(AUTOLAND_BUILD_PLAN)
  target_link_libraries(autoland_jobs PUBLIC autoland::plan)
endif()
if(AUTOLAND_BUILD_BASELINES)
  target_link_libraries(autoland_jobs PRIVATE autoland::baselines)
endif()
if(AUTOLAND_BUILD_EVAL)
  target_link_libraries(autoland_jobs PUBLIC autoland::eval PRIVATE autoland::scenes)
endif()

if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME jobs_test SOURCES jobs/test/jobs_test.cpp LIBS autoland::jobs autoland::io autoland::sim autoland::json autoland::testing)
  if(AUTOLAND_BUILD_EVAL)
    autoland_add_test(NAME states_test SOURCES jobs/test/states_test.cpp LIBS autoland::jobs autoland::testing)
  endif()
endif()

add_executable(autoland ${_cli})
target_link_libraries(autoland PRIVATE autoland::jobs autoland::detectors autoland::sim CLI11::CLI11)
if(AUTOLAND_HAVE_MISSION)
  target_link_libraries(autoland PRIVATE autoland::mission)
endif()
if(AUTOLAND_BUILD_SCENES)
  target_link_libraries(autoland PRIVATE autoland::scenes autoland::datasets)
endif()
if(AUTOLAND_HAVE_ROS)
  target_link_libraries(autoland PRIVATE autoland::ros1)
endif()
# CLI11 (2.1, header-only) emits its parser into every file that uses it: the subcommands' files are
# compiled as one unit (each stays its own source file), about 25 s instead of 10 s a file on 2 cores.
set_target_properties(autoland PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
install(TARGETS autoland RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The command-line tests, each where the parts it drives are built. Each carries one tier label (unit,
# integration, slow: docs/testing.md) before its others; `sanitize` marks what the asan preset runs of the command
# line: the hostile inputs, the bad input, and the smallest end-to-end case of each command (smoke_cli.sh).
if(AUTOLAND_BUILD_TESTS)
  # autoland_cli_test(NAME SCRIPT TIMEOUT LABELS [ARGS...]): LABELS is a list whose first entry is the tier.
  function(autoland_cli_test NAME SCRIPT TIMEOUT LABELS)
    list(GET LABELS 0 _tier)
    if(NOT _tier IN_LIST AUTOLAND_TEST_TIERS)
      message(FATAL_ERROR "autoland_cli_test(${NAME}): the first label '${_tier}' is none of ${AUTOLAND_TEST_TIERS}")
    endif()
    add_test(NAME ${NAME} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/${SCRIPT} $<TARGET_FILE:autoland>
             ${CMAKE_CURRENT_BINARY_DIR}/${NAME}_work ${ARGN})
    # The command-line tests are the longest: a high cost makes ctest start them first, so that the short
    # ones fill the other core instead of one long test running alone at the end.
    # Two tests share the cores: OpenMP's threads (Open3D's TSDF in the mission) sleep when they wait instead of
    # spinning against the other test's.
    set(_env OMP_WAIT_POLICY=PASSIVE)
    set(_t ${TIMEOUT})
    if(AUTOLAND_SANITIZE)
      # Under ASan and UBSan (the asan preset) the program runs several times slower; the scripts are told, for
      # what a sanitizer changes (hostile_inputs.sh: no ulimit -v beside ASan's shadow memory).
      math(EXPR _t "${TIMEOUT} * 4")
      list(APPEND _env AUTOLAND_SANITIZED=1)
    endif()
    set_tests_properties(${NAME} PROPERTIES TIMEOUT ${_t} LABELS "${LABELS}" COST 1000 ENVIRONMENT "${_env}")
  endfunction()
  autoland_cli_test(cli.smoke smoke_cli.sh 300 "integration;cli;sanitize")
  if(AUTOLAND_BUILD_PLAN)
    autoland_cli_test(cli.plan plan_cli.sh 300 "integration;cli")
  endif()
  if(AUTOLAND_HAVE_MISSION)
    # One test a part (mission_cli.sh says which checks each holds), so that the two cores fly them side by side.
    foreach(_part rubble city kill situations stereo-confirm-rubble stereo-confirm-city)
      autoland_cli_test(cli.mission.${_part} mission_cli.sh 600 "slow;cli;mission" ${_part})
    endforeach()
    foreach(_part same-seed stereo-frames)
      autoland_cli_test(cli.mission.${_part} mission_cli.sh 300 "integration;cli;mission" ${_part})
    endforeach()
    autoland_cli_test(cli.mission.bad-input mission_cli.sh 300 "integration;cli;mission;sanitize" bad-input)
    autoland_cli_test(cli.campaign campaign_cli.sh 600 "integration;cli;mission")
  endif()
  if(AUTOLAND_BUILD_EVAL)
    autoland_cli_test(cli.bad_input cli_test.sh 300 "integration;cli;sanitize")
    autoland_cli_test(cli.eval_report eval_cli.sh 300 "integration;cli;eval")
    autoland_cli_test(cli.terrain_map map_cli.sh 300 "integration;cli;eval")
    autoland_cli_test(eval.regress_golden_sites regress_cli.sh 300 "integration;eval;regression"
                      ${PROJECT_SOURCE_DIR}/eval/test/golden/rubble-small-seed3.json)
  endif()
  if(AUTOLAND_BUILD_SCENES)
    autoland_cli_test(cli.render_faults render_faults.sh 300 "integration;cli")
    autoland_cli_test(cli.hostile_inputs hostile_inputs.sh 300 "integration;cli;reliability;sanitize")
    if(AUTOLAND_BUILD_EVAL)
      # Kills at seeded random moments, scaled by the uninterrupted run's time measured in the same test beside
      # whatever else runs (kill_resume.sh requires that most kills land mid-run), so not serial. Three parts.
      foreach(_part render shards outputs)
        autoland_cli_test(cli.kill_resume.${_part} kill_resume.sh 600 "slow;cli;reliability" ${_part})
      endforeach()
      # A size-limited tmpfs mounted as root; skips with its reason (exit 77) where mounting is refused.
      autoland_cli_test(cli.full_disk full_disk.sh 300 "integration;cli;reliability")
      set_tests_properties(cli.full_disk PROPERTIES SKIP_RETURN_CODE 77)
    endif()
    # A Slurm cluster on this machine runs its own jobs on both cores: alone.
    autoland_cli_test(slurm.arrays_equal_one_process slurm_test.sh 600 "integration;slurm" ${PROJECT_SOURCE_DIR})
    set_tests_properties(slurm.arrays_equal_one_process PROPERTIES RUN_SERIAL TRUE)
  endif()
  if(AUTOLAND_BUILD_SCENES AND AUTOLAND_BUILD_BASELINES AND AUTOLAND_BUILD_EVAL)
    autoland_cli_test(cli.baselines baselines_cli.sh 300 "integration;cli")
  endif()
  # Against a real ROS master; skips with its reason (exit 77) where ROS is not installed or not built.
  autoland_cli_test(ros.node_against_master ros_cli.sh 300 "integration;ros;cli;sanitize" "${AUTOLAND_ROS_PACKAGE_DIR}")
  set_tests_properties(ros.node_against_master PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
