# Embedded Coder adapter tests (issue 9): fixtures written in Embedded Coder's form, each built
# into its own shared library with vmsim_add_ert_model(), loaded by the `ert` task kind.
set(fx ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(fx_out ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(fx_shared ${fx}/shared/rt_nonfinite.c)

# The mass-spring-damper at several fixed steps (solver order, sub-stepping, the refused step).
set(msd_variants "ert_msd:msd:0.001" "ert_msd_10ms:msd_10ms:0.01" "ert_msd_5ms:msd_5ms:0.005"
                 "ert_msd_250us:msd_250us:0.00025")
set(ert_fixture_targets "")
foreach(v IN LISTS msd_variants)
  string(REPLACE ":" ";" parts ${v})
  list(GET parts 0 MSD_TARGET)
  list(GET parts 1 MSD_NAME)
  list(GET parts 2 MSD_STEP)
  vmsim_add_ert_model(${MSD_TARGET} SOURCES ${fx}/msd/msd.c ${fx}/msd/msd_data.c ${fx_shared}
    INCLUDE_DIRS ${fx}/msd ${fx}/shared DEFINITIONS MSD_STEP_SIZE=${MSD_STEP}
    EXPORTS msd_initialize msd_output msd_update msd_step msd_terminate rtU rtY
    OUTPUT_DIRECTORY ${fx_out})
  configure_file(${fx}/msd/model.yaml.in ${fx_out}/${MSD_NAME}.yaml @ONLY)
  list(APPEND ert_fixture_targets ${MSD_TARGET})
endforeach()
vmsim_add_ert_model(ert_mr SOURCES ${fx}/mr/mr.c ${fx_shared} INCLUDE_DIRS ${fx}/mr ${fx}/shared
  EXPORTS mr_initialize mr_step0 mr_step1 mr_step mr_terminate rtU rtY OUTPUT_DIRECTORY ${fx_out})
vmsim_add_ert_model(ert_lag SOURCES ${fx}/lag/lag.c INCLUDE_DIRS ${fx}/lag
  EXPORTS lag lag_initialize lag_step lag_terminate OUTPUT_DIRECTORY ${fx_out})
vmsim_add_ert_model(ert_gain SOURCES ${fx}/gain/gain.c ${fx_shared} INCLUDE_DIRS ${fx}/gain ${fx}/shared
  EXPORTS gain_initialize gain_custom OUTPUT_DIRECTORY ${fx_out})
vmsim_add_ert_model(ert_integ SOURCES ${fx}/integ/integ.cpp ${fx}/integ/vmsim_bridge.cpp INCLUDE_DIRS ${fx}/integ
  EXPORTS integ_new integ_initialize integ_step integ_terminate integ_delete integ_sizeof_ExtU integ_sizeof_ExtY
  OUTPUT_DIRECTORY ${fx_out})
list(APPEND ert_fixture_targets ert_mr ert_lag ert_gain ert_integ)
foreach(m mr lag gain integ)
  configure_file(${fx}/${m}/model.yaml ${fx_out}/${m}.yaml COPYONLY)
endforeach()
configure_file(${fx}/mr/model_tid.yaml ${fx_out}/mr_tid.yaml COPYONLY)
add_custom_target(ert_fixtures DEPENDS ${ert_fixture_targets})

vmsim_add_gtest(ert_tests SOURCES ert_test.cpp LIBS vmsim_ert LABELS ert)
target_compile_definitions(ert_tests PRIVATE VMSIM_ERT_FIXTURES="${fx_out}")
add_dependencies(ert_tests ert_fixtures)

# The real-time path (the adapter's step, libffi calls included) allocates nothing.
vmsim_add_gtest(ert_alloc_tests SOURCES ert_alloc_test.cpp LIBS vmsim_ert vmsim_test_alloc LABELS ert)
target_compile_definitions(ert_alloc_tests PRIVATE VMSIM_ERT_FIXTURES="${fx_out}")
add_dependencies(ert_alloc_tests ert_fixtures)

# `vmsim run` on a scenario with two Embedded Coder models and vmsim's own plant in one process,
# and `vmsim validate` refusing a model step that does not divide the tick.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ert_demo.yaml ${fx_out}/ert_demo.yaml COPYONLY)
add_test(NAME ert.cli_run COMMAND $<TARGET_FILE:vmsim> run ${fx_out}/ert_demo.yaml --mode sil --quiet
         --out ${CMAKE_CURRENT_BINARY_DIR}/cli_run)
set_tests_properties(ert.cli_run PROPERTIES LABELS ert TIMEOUT 300 PASS_REGULAR_EXPRESSION "status: completed")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ert_bad_step.yaml ${fx_out}/ert_bad_step.yaml COPYONLY)
add_test(NAME ert.cli_refuses_step COMMAND $<TARGET_FILE:vmsim> validate ${fx_out}/ert_bad_step.yaml)
set_tests_properties(ert.cli_refuses_step PROPERTIES LABELS ert TIMEOUT 120 WILL_FAIL ON)
add_test(NAME ert.cli_refuses_step_message COMMAND $<TARGET_FILE:vmsim> validate ${fx_out}/ert_bad_step.yaml)
set_tests_properties(ert.cli_refuses_step_message PROPERTIES LABELS ert TIMEOUT 120
  PASS_REGULAR_EXPRESSION "ert_bad_step.yaml:[0-9]+:[0-9]+: tasks\\[0\\]\\.rate: .*fixed step 1 ms .*does not divide the task's tick 0.5 ms")
