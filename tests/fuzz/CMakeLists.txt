# libFuzzer harnesses of the input parsers (docs/fuzzing.md), built by clang with VMSIM_FUZZ (the
# asan preset): each is a ctest (label `fuzz`) that fuzzes for VMSIM_FUZZ_SECONDS on a copy of its
# seed corpus (corpus/<name>/, which also holds the inputs of past findings: they run first), with
# the dictionary <name>.dict when there is one. `ci/fuzz` runs them for hours.
set(VMSIM_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz ctest fuzzes for")
add_custom_target(fuzzers)

function(vmsim_add_fuzzer name)
  cmake_parse_arguments(A "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${A_LIBS} vmsim_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name} PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzzers fuzz_${name})
  set(dict "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${name}>
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${VMSIM_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/findings "${dict}")
  # The fuzzing time, the start (every corpus input once) and the end, with room for a loaded machine.
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

vmsim_add_fuzzer(scenario LIBS vmsim_kinds)
vmsim_add_fuzzer(rig LIBS vmsim_hal)
vmsim_add_fuzzer(ert_config LIBS vmsim_ert)
vmsim_add_fuzzer(can_frame LIBS vmsim_hal)
vmsim_add_fuzzer(evdev LIBS vmsim_hal)
vmsim_add_fuzzer(dds_command LIBS vmsim_dds)
vmsim_add_fuzzer(replay_csv LIBS vmsim_hal_replay)
vmsim_add_fuzzer(mcap LIBS vmsim_dds)
vmsim_add_fuzzer(fmu_description LIBS vmsim_fmi_description)
vmsim_add_fuzzer(checkpoint LIBS vmsim_kinds)
vmsim_add_fuzzer(c_decls LIBS vmsim_ert)
vmsim_add_fuzzer(viewer_config LIBS vmsim_viewer_core)
