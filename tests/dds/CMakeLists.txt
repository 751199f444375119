# DDS tests (issue 7). In-process: geometry, command checks, staleness, the real-time path (no
# allocation, no blocking, loop statistics unchanged), QoS and ROS names. With real processes on
# loopback: delivery >= 99 %, command round trip, staleness fallback, crash and restart, the
# round-trip bench.
# Each test has its own DDS domain ids, from tests/support/dds_domains.cmake.
vmsim_add_gtest(dds_tests SOURCES dds_test.cpp LIBS vmsim_dds_cli vmsim_test_alloc LABELS "dds;threads")
target_compile_definitions(dds_tests PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VMSIM_TEST_DOMAIN_LATE_JOINER=${VMSIM_TEST_DOMAIN_LATE_JOINER} VMSIM_TEST_DOMAIN_WIRE=${VMSIM_TEST_DOMAIN_WIRE}
  VMSIM_TEST_DOMAIN_AUTOMATION=${VMSIM_TEST_DOMAIN_AUTOMATION} VMSIM_TEST_DOMAIN_PUBLISHER=${VMSIM_TEST_DOMAIN_PUBLISHER})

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
foreach(name stream commands crash bench)
  string(TOUPPER ${name} upper)
  set(domain ${VMSIM_TEST_DOMAIN_PROCESS_${upper}})
  set(domain_step ${VMSIM_TEST_DOMAIN_PROCESS_${upper}_STEP})
  set(domain_count ${VMSIM_TEST_DOMAIN_PROCESS_${upper}_COUNT})
  if(VMSIM_DDS_PYTHON)
    add_test(NAME dds.process.${name}
             COMMAND ${VMSIM_DDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/process_test.py ${name}
                     --vmsim $<TARGET_FILE:vmsim> --tool $<TARGET_FILE:vmsim-dds> --domain ${domain}
                     --domain-step ${domain_step} --domain-count ${domain_count} --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/process_${name}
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
# configuration in a real participant meeting a `--loopback` one.
if(VMSIM_DDS_PYTHON)
  add_test(NAME dds.ros2.files_current
           COMMAND ${VMSIM_DDS_PYTHON} ${PROJECT_SOURCE_DIR}/runtime/dds/ros2_files.py check --tool $<TARGET_FILE:vmsim-dds>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME dds.ros2.domain_and_config
           COMMAND ${VMSIM_DDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ros2_test.py --tool $<TARGET_FILE:vmsim-dds>
                   --source ${PROJECT_SOURCE_DIR} --domain ${VMSIM_TEST_DOMAIN_ROS2})
  add_test(NAME dds.ros2.generator_rejects COMMAND ${VMSIM_DDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_ros2_files.py)
  set_tests_properties(dds.ros2.files_current dds.ros2.generator_rejects PROPERTIES LABELS dds TIMEOUT 60)
  set_tests_properties(dds.ros2.domain_and_config PROPERTIES LABELS "dds;threads" TIMEOUT 120)
endif()
vmsim_threads_targets(vmsim vmsim-dds)

# MCAP recordings read by Foxglove's reader (tests/log/mcap_check.mjs, npm packages from the
# fixture mcap_reader_js of tests/log), cut by SIGKILL and at random bytes, and played back to a
# separate subscriber process.
if(VMSIM_DDS_PYTHON AND TARGET mcap_write_sample)
  foreach(case read crash play)
    add_test(NAME dds.record.${case}
             COMMAND ${VMSIM_DDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/record_test.py ${case} --vmsim $<TARGET_FILE:vmsim>
                     --checker ${PROJECT_SOURCE_DIR}/tests/log/mcap_check.mjs --source ${PROJECT_SOURCE_DIR}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/record --domain ${VMSIM_TEST_DOMAIN_PLAYBACK})
    set_tests_properties(dds.record.${case} PROPERTIES LABELS "dds;log" TIMEOUT 300
                         FIXTURES_REQUIRED mcap_reader_js ENVIRONMENT VMSIM_MCAP_JS=${CMAKE_BINARY_DIR}/tests/log/js/node_modules)
  endforeach()
endif()
