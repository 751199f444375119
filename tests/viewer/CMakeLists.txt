# Viewer tests (issue 8): the data model, kinematics and config as unit tests; the program itself
# under Xvfb with Mesa's software renderer, fed by a running simulation, checked by its screenshot.
vmsim_add_gtest(viewer_tests SOURCES viewer_test.cpp LIBS vmsim_viewer_core vmsim_generated LABELS viewer)

if(VMSIM_VIEWER_MISSING)
  # The viewer is optional at configure time, but a machine set up by ci/setup has everything.
  add_test(NAME viewer.screenshot COMMAND ${CMAKE_COMMAND} -E echo
           "FAIL: vmsim-viewer was not built, missing: ${VMSIM_VIEWER_MISSING}; run ci/setup")
  set_tests_properties(viewer.screenshot PROPERTIES WILL_FAIL ON LABELS viewer)
else()
  add_test(NAME viewer.screenshot
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.sh $<TARGET_FILE:vmsim-viewer>
                   $<TARGET_FILE:vmsim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/screenshot /usr/bin/python3
                   ${VMSIM_TEST_DOMAIN_VIEWER} ${VMSIM_TEST_DOMAIN_VIEWER_COUNT})
  set_tests_properties(viewer.screenshot PROPERTIES LABELS "viewer;threads" TIMEOUT 600 RUN_SERIAL ON)
  vmsim_threads_targets(vmsim-viewer vmsim)
endif()
if(TARGET vmsim-viewer)
  add_test(NAME viewer.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:vmsim-viewer>
                                   ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set_tests_properties(viewer.cli PROPERTIES LABELS viewer TIMEOUT 120)
endif()
