# Soak: the validation scenario for an hour of simulated time with logs, DDS publishing (real
# Cyclone DDS on loopback, on its domain of tests/support/dds_domains.cmake) and a
# subscriber; resident memory and open file descriptors stay flat, every log is complete. About a
# minute in the release build; label `soak`, left out of the asan, clang and tsan presets
# (CMakePresets.json). A day: VMSIM_SOAK_HOURS=24 ctest -L soak (docs/failures.md, "Long runs").
find_program(VMSIM_SOAK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(VMSIM_SOAK_PYTHON)
  add_test(NAME soak.validation_1h
           COMMAND ${VMSIM_SOAK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.py --vmsim $<TARGET_FILE:vmsim>
                   --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/validation --domain ${VMSIM_TEST_DOMAIN_SOAK})
else()
  add_test(NAME soak.validation_1h COMMAND ${CMAKE_COMMAND} -E echo "FAIL: /usr/bin/python3 is needed")
  set_tests_properties(soak.validation_1h PROPERTIES WILL_FAIL ON)
endif()
# The timeout covers a day's run too (about 25 minutes here) when VMSIM_SOAK_HOURS asks for one.
set_tests_properties(soak.validation_1h PROPERTIES LABELS soak TIMEOUT 3600)
