# DDS tests (issue 7). In-process: geometry, command checks, staleness, the real-time path (no
# allocation, no blocking, loop statistics unchanged), QoS and ROS names. With real processes on
# loopback: delivery >= 99 %, command round trip, staleness fallback, crash and restart.
# Each test has its own DDS domain id so parallel ctest runs do not cross-talk; the process tests
# move theirs by a multiple of 6 per run (process_test.py, run_domain) so that a run in another build
# or checkout on the same machine rarely meets them.
# The domains of all tests: 42-44 the shipped DDS scenarios (plant_dds, vehicle_dds, validation_live:
# smoke and golden runs), 60-61 dds.ros2.domain_and_config, 62-63 dds_tests' late-joiner and wire
# tests, 65 the soak test (tests/soak), 68 the tsan canary (tests/tsan), 70-144 the process tests
# (70, 71, 72 + 6k), 74-75 dds_tests in-process, 150-229 the viewer's screenshot test.
vmsim_add_gtest(dds_tests SOURCES dds_test.cpp LIBS vmsim_dds_cli vmsim_test_alloc LABELS "dds;threads")
target_compile_definitions(dds_tests PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_program(VMSIM_DDS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
# Under ThreadSanitizer every process is several times slower: the same simulated timeline runs at a
# third of real-time speed there (process_test.py --time-scale), and alone (RUN_SERIAL: not beside
# the qemu test bed, which takes a whole core), so discovery and the subscribers keep up as in the
# normal build.
set(_dds_time_scale 1)
set(_dds_serial OFF)
if(VMSIM_SANITIZE MATCHES "thread")
  set(_dds_time_scale 3)
  set(_dds_serial ON)
endif()
set(_dds_procs stream:70 commands:71 crash:72)
foreach(entry IN LISTS _dds_procs)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 domain)
  if(VMSIM_DDS_PYTHON)
    add_test(NAME dds.process.${name}
             COMMAND ${VMSIM_DDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/process_test.py ${name}
                     --vmsim $<TARGET_FILE:vmsim> --tool $<TARGET_FILE:vmsim-dds> --domain ${domain}
                     --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/process_${name}
                     --time-scale ${_dds_time_scale})
  else()
    add_test(NAME dds.process.${name} COMMAND ${CMAKE_COMMAND} -E echo "FAIL: /usr/bin/python3 is needed")
    set_tests_properties(dds.process.${name} PROPERTIES WILL_FAIL ON)
  endif()
  set_tests_properties(dds.process.${name} PROPERTIES LABELS "dds;threads" TIMEOUT 600 RUN_SERIAL ${_dds_serial})
endforeach()

# The ROS 2 package docs/ros2/vmsim: current with the IDL, the parameter files and domain_xml()
# (runtime/dds/ros2_files.py check), and what a ROS 2 user meets (ros2_test.py): ROS_DOMAIN_ID as
# the tools' default domain, echo saying what it waits for, the shipped loopback Cyclone
# configuration in a real participant meeting a `--loopback` one. Domains 60-61: clear of the
# process tests' 70-144 (which move with the process id) and of the viewer's 150-229.
if(VMSIM_DDS_PYTHON)
  add_test(NAME dds.ros2.files_current
           COMMAND ${VMSIM_DDS_PYTHON} ${PROJECT_SOURCE_DIR}/runtime/dds/ros2_files.py check --tool $<TARGET_FILE:vmsim-dds>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME dds.ros2.domain_and_config
           COMMAND ${VMSIM_DDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ros2_test.py --tool $<TARGET_FILE:vmsim-dds>
                   --source ${PROJECT_SOURCE_DIR} --domain 60)
  add_test(NAME dds.ros2.generator_rejects COMMAND ${VMSIM_DDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_ros2_files.py)
  set_tests_properties(dds.ros2.files_current dds.ros2.generator_rejects PROPERTIES LABELS dds TIMEOUT 60)
  set_tests_properties(dds.ros2.domain_and_config PROPERTIES LABELS "dds;threads" TIMEOUT 120)
endif()
vmsim_threads_targets(vmsim vmsim-dds)
