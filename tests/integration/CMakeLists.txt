# Shared control (issue 5): unit tests of the game, the road and the simulated human, the
# validation scenario's real-time path, and the SIL test of the paper's claims.
vmsim_add_gtest(shared_control_tests SOURCES shared_control_test.cpp
  LIBS vmsim_shared vmsim_test_alloc LABELS shared)
target_compile_definitions(shared_control_tests PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The paper's claims on the validation scenario, both automations, plus determinism (about 20 s).
if(VMSIM_PYTHON)
  add_test(NAME integration.validation_claims
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validation_test.py --vmsim $<TARGET_FILE:vmsim>
            --scenario ${PROJECT_SOURCE_DIR}/scenarios/validation.yaml --work ${CMAKE_CURRENT_BINARY_DIR}/validation)
  set_tests_properties(integration.validation_claims PROPERTIES LABELS "integration;shared" TIMEOUT 600)
else()
  add_test(NAME integration.validation_claims_python_missing COMMAND ${CMAKE_COMMAND} -E echo
    "FAIL: /usr/bin/python3 with python3-numpy, -yaml and -matplotlib is needed; run ci/setup")
  set_tests_properties(integration.validation_claims_python_missing PROPERTIES WILL_FAIL ON)
endif()

# Every shipped scenario with the plant starts at rest: 5 s with nobody acting, roll and pitch
# within 1 mrad (and the same run from the state as given rings beyond it). A few seconds.
if(VMSIM_PYTHON)
  add_test(NAME integration.plant_scenarios_start_at_rest
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/at_rest_test.py --vmsim $<TARGET_FILE:vmsim>
            --scenarios ${PROJECT_SOURCE_DIR}/scenarios --work ${CMAKE_CURRENT_BINARY_DIR}/at_rest)
  set_tests_properties(integration.plant_scenarios_start_at_rest PROPERTIES LABELS integration TIMEOUT 300)
endif()
