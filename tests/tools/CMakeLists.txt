# The Python tools in runtime/tools/: plot_log.py (globs, suggestions, units, a python3 without
# matplotlib) and the validation figures of shared_control.py (the publication style), on small
# logs of their own (about 1 s and 4 s).
if(VMSIM_PYTHON)
  add_test(NAME tools.plot_log COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_log.py)
  add_test(NAME tools.validation_figures COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_validation_figures.py)
  # `script`: no compiled code runs, so the sanitizer builds leave them out
  set_tests_properties(tools.plot_log tools.validation_figures PROPERTIES LABELS "tools;script" TIMEOUT 120)
else()
  add_test(NAME tools.python_missing COMMAND ${CMAKE_COMMAND} -E echo
    "FAIL: /usr/bin/python3 with python3-matplotlib is needed for the tools' tests; run ci/setup")
  set_tests_properties(tools.python_missing PROPERTIES LABELS tools WILL_FAIL ON)
endif()
