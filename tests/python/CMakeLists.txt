# The Python module's tests: pytest from Debian (python3-pytest) on the module in the build tree.
if(TARGET vmsim_python)
  foreach(name api automation env example)
    add_test(NAME python.${name}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${VMSIM_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  add_test(NAME python.install
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${VMSIM_PYTHON_INSTALL_DIR})
  set_tests_properties(python.install PROPERTIES LABELS python TIMEOUT 300)
else()
  # Reported as not run (skipped), never as passed.
  if(VMSIM_SANITIZE)
    set(_why "a sanitizer build (VMSIM_SANITIZE=${VMSIM_SANITIZE}) has no Python module: the python3 of Debian does not load the sanitizer runtime first; the release preset runs these tests")
  else()
    set(_why "the Python module was not built (VMSIM_BUILD_PYTHON=OFF, or python3-dev / python3-pybind11 missing: run ci/setup)")
  endif()
  add_test(NAME python.not_built COMMAND sh -c "echo 'SKIPPED: ${_why}' >&2; exit 77")
  set_tests_properties(python.not_built PROPERTIES LABELS python SKIP_RETURN_CODE 77)
endif()
