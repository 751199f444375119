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
# Shapes of genuine R2014b-R2018a output: the folder's own old-style rtwtypes.h with ode5 at 5 ms
# and the combined step (swing), ode3 at 100 ms (tank), a non-inlined S-function with a customized
# step function and the -D flags of defines.txt (valve).
vmsim_add_ert_model(ert_swing SOURCES ${fx}/swing/swing.c ${fx}/swing/swing_data.c ${fx}/swing/rt_nonfinite.c
    ${fx}/swing/rtGetInf.c ${fx}/swing/rtGetNaN.c
  INCLUDE_DIRS ${fx}/swing DEFINES_FILE ${fx}/swing/defines.txt
  EXPORTS swing_initialize swing_step swing_terminate swing_U swing_Y OUTPUT_DIRECTORY ${fx_out})
vmsim_add_ert_model(ert_tank SOURCES ${fx}/tank/tank.c ${fx}/tank/tank_data.c
  INCLUDE_DIRS ${fx}/tank DEFINES_FILE ${fx}/tank/defines.txt
  EXPORTS tank_initialize tank_step tank_terminate rtU rtY OUTPUT_DIRECTORY ${fx_out})
vmsim_add_ert_model(ert_valve SOURCES ${fx}/valve/valve.c ${fx}/valve/sfun_orifice.c
  INCLUDE_DIRS ${fx}/valve DEFINES_FILE ${fx}/valve/defines.txt
  EXPORTS valve_initialize valve_flow valve_terminate OUTPUT_DIRECTORY ${fx_out})
list(APPEND ert_fixture_targets ert_mr ert_lag ert_gain ert_integ ert_swing ert_tank ert_valve)
foreach(m mr lag gain integ swing tank valve)
  configure_file(${fx}/${m}/model.yaml ${fx_out}/${m}.yaml COPYONLY)
endforeach()
configure_file(${fx}/mr/model_tid.yaml ${fx_out}/mr_tid.yaml COPYONLY)
add_custom_target(ert_fixtures DEPENDS ${ert_fixture_targets})

vmsim_add_gtest(ert_tests SOURCES ert_test.cpp c_decls_test.cpp LIBS vmsim_ert LABELS ert)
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

# A model YAML's library relative to its folder from any working directory, never one of the same
# name on the system's library path; and `vmsim validate -v` printing an ERT task's wiring.
add_test(NAME ert.library_path COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/library_path_test.sh $<TARGET_FILE:vmsim>
         ${fx_out} ${CMAKE_CURRENT_BINARY_DIR}/library_path)
set_tests_properties(ert.library_path PROPERTIES LABELS ert TIMEOUT 120)
add_test(NAME ert.cli_validate_wiring COMMAND $<TARGET_FILE:vmsim> validate -v ${fx_out}/ert_demo.yaml)
set_tests_properties(ert.cli_validate_wiring PROPERTIES LABELS ert TIMEOUT 120
  PASS_REGULAR_EXPRESSION "model lag_b \\(Embedded Coder, [^)]*libert_lag.so\\): solver discrete compiled in, step 0.001 s, 1 step\\(s\\) per tick, 1 rate\\(s\\)\n  b.lag_u <- a.lag_y\n")

# `vmsim ert init` on every fixture (init, validate, run of its starter scenario), the CMake
# helper's and docs/ert.md's gcc line's libraries, each run's log equal to the fixture's example
# main; the C++ class fixture refused.
if(VMSIM_PYTHON)
  add_test(NAME ert.init COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/init_test.py --vmsim $<TARGET_FILE:vmsim>
           --source ${PROJECT_SOURCE_DIR} --fixtures ${fx_out} --work ${CMAKE_CURRENT_BINARY_DIR}/init_test)
  set_tests_properties(ert.init PROPERTIES LABELS ert TIMEOUT 600 ENVIRONMENT "CC=${CMAKE_C_COMPILER}")
else()
  message(WARNING "python3 not found: the test ert.init (vmsim ert init on every fixture) is not built")
endif()
