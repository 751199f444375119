# Runtime tests: scheduler, loop on virtual time, scenarios, logs, the CLI.
find_package(nlohmann_json 3.10 REQUIRED)
vmsim_add_gtest(runtime_tests SOURCES
  support.cpp
  histogram_test.cpp
  scheduler_test.cpp
  loop_test.cpp
  config_test.cpp
  model_task_test.cpp
  batch_group_test.cpp
  simulation_test.cpp
  log_test.cpp
  core_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS "runtime;threads")
target_compile_definitions(runtime_tests PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Counts heap allocations on the loop thread (operator new/delete replaced, and malloc where no
# sanitizer owns it): the real-time path must allocate nothing.
# The same counter measures how loading a scenario grows with its size (scaling_test.cpp).
vmsim_add_gtest(runtime_alloc_tests SOURCES alloc_test.cpp scaling_test.cpp support.cpp LIBS vmsim_test_alloc vmsim_kinds
                LABELS "runtime;threads")
target_compile_definitions(runtime_alloc_tests PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The vmsim command line: exit codes, error messages, SIGINT and SIGUSR1 handling.
add_test(NAME runtime.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:vmsim>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_test)
set_tests_properties(runtime.cli PROPERTIES LABELS "runtime;threads" TIMEOUT 300)
vmsim_threads_targets(vmsim)

# Every scenario in scenarios/ is validated and run briefly in SIL (the run's monitor thread, and the
# DDS publisher's in the DDS scenarios).
file(GLOB vmsim_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
if(NOT vmsim_scenarios)
  message(FATAL_ERROR "no scenarios/*.yaml found for the scenario smoke tests")
endif()
foreach(f IN LISTS vmsim_scenarios)
  get_filename_component(n ${f} NAME_WE)
  add_test(NAME runtime.scenario_smoke.${n}
           COMMAND $<TARGET_FILE:vmsim> run ${f} --mode sil --duration 1 --quiet
                   --out ${CMAKE_CURRENT_BINARY_DIR}/smoke/${n}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(runtime.scenario_smoke.${n} PROPERTIES LABELS "runtime;scenario;threads" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "status: completed")
endforeach()

# Lockstep runs (`vmsim run --batch-set`): the lanes' logs and summaries equal the runs alone.
if(VMSIM_PYTHON)
  add_test(NAME runtime.lockstep
           COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/lockstep_test.py --vmsim $<TARGET_FILE:vmsim>
                   --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/lockstep)
  set_tests_properties(runtime.lockstep PROPERTIES LABELS "runtime;lockstep" TIMEOUT 300)
endif()

# Logs end to end (label `log`): a real-time run killed by SIGKILL leaves whole CSV rows (about
# 1.5 s), and a MAT log equals the CSV log of the same signals bit for bit (scipy; about 1 s).
if(VMSIM_PYTHON)
  add_test(NAME log.crash_keeps_whole_rows
           COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/log_crash_test.py $<TARGET_FILE:vmsim>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/log_crash)
  add_test(NAME log.mat_matches_csv
           COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/log_mat_test.py $<TARGET_FILE:vmsim>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/log_mat)
  set_tests_properties(log.crash_keeps_whole_rows log.mat_matches_csv PROPERTIES LABELS "log;threads" TIMEOUT 120)
else()
  add_test(NAME log.python_missing COMMAND ${CMAKE_COMMAND} -E echo
    "FAIL: /usr/bin/python3 with python3-scipy is needed for the log tests; run ci/setup")
  set_tests_properties(log.python_missing PROPERTIES LABELS log WILL_FAIL ON)
endif()
