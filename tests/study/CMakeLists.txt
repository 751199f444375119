# Studies (`vmsim study`, `vmsim sweep`) and the installed vmsim (docs/studies.md). Label `study`.
if(NOT VMSIM_PYTHON)
  add_test(NAME study.python_missing COMMAND ${CMAKE_COMMAND} -E echo
    "FAIL: /usr/bin/python3 with python3-distributed, -tqdm, -scipy, -numpy, -yaml is needed; run ci/setup")
  set_tests_properties(study.python_missing PROPERTIES LABELS study WILL_FAIL ON)
  return()
endif()

# Bad input, the designs, the results table, a failed run, sweep: on the local cluster.
add_test(NAME study.cli
  COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/study_cli_test.py --vmsim $<TARGET_FILE:vmsim>
          --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(study.cli PROPERTIES LABELS study TIMEOUT 300)

# A real `dask scheduler` and two `dask worker` processes on 127.0.0.1.
foreach(t identical kill resume)
  add_test(NAME study.dask_${t}
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dask_test.py ${t} --vmsim $<TARGET_FILE:vmsim>
            --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/dask_${t})
  # each starts its own cluster; one at a time keeps the shared cores from timing out its workers
  set_tests_properties(study.dask_${t} PROPERTIES LABELS study TIMEOUT 300 RESOURCE_LOCK vmsim_dask)
endforeach()

# cmake --install into a temporary prefix; the installed vmsim without the source tree.
add_test(NAME study.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                                    ${PROJECT_SOURCE_DIR})
set_tests_properties(study.install PROPERTIES LABELS study TIMEOUT 300)
