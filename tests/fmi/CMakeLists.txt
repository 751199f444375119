# FMI (runtime/fmi, docs/fmi.md).
find_program(VMSIM_FMI_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

# The `fmu` task kind on the hand-written test FMUs (test_fmus/, target vmsim_test_fmus): known
# solutions (a bouncing ball, time events), a reference solution, every variable type, resources,
# refusals. vmsim and the FMUs are both part of the default build.
add_subdirectory(test_fmus)  # hand-written FMUs for the `fmu` task kind: VMSIM_TEST_FMU_DIR
get_property(_test_fmu_dir GLOBAL PROPERTY VMSIM_TEST_FMU_DIR)
get_property(_test_fmu_files GLOBAL PROPERTY VMSIM_TEST_FMU_FILES)
add_test(NAME fmi.import
         COMMAND ${VMSIM_FMI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/import_test.py --vmsim $<TARGET_FILE:vmsim>
                 --fmus ${_test_fmu_dir} --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/import)
set_tests_properties(fmi.import PROPERTIES LABELS fmi TIMEOUT 300 REQUIRED_FILES "${_test_fmu_files}"
                     DEPENDS fmi.test_fmus.xsd)
# The real-time path's allocation test (tests/runtime/alloc_test.cpp) runs FMUs as tasks too.
target_compile_definitions(runtime_alloc_tests PRIVATE VMSIM_TEST_FMU_DIR="${_test_fmu_dir}")
add_dependencies(runtime_alloc_tests vmsim_test_fmus)

# Export: every generated model exported as FMI 2.0 and 3.0 FMUs and checked from outside vmsim: the
# model description against the standard's XSD (xmllint), the binary's exported symbols against the
# functions the standard requires, and, for the models with a native reference run, the test
# importer fmu_master.c (C, libxml2, dlopen; none of vmsim's code) stepping the FMU against the
# native run's log.
if(NOT TARGET vmsim_fmi)
  return()  # sanitizer builds have no FMI export (runtime/CMakeLists.txt)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(VMSIM_TEST_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
# C, and its own malloc family (it counts the FMU's allocations): no project warnings target.
add_executable(fmu_master fmu_master.c)
target_link_libraries(fmu_master PRIVATE PkgConfig::VMSIM_TEST_LIBXML2 ${CMAKE_DL_LIBS} m)

get_property(models GLOBAL PROPERTY VMSIM_FMU_MODELS)
foreach(m IN LISTS models)
  foreach(v 2 3)
    add_test(NAME fmi.export.${m}.fmi${v}
             COMMAND ${VMSIM_FMI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fmu_test.py --vmsim $<TARGET_FILE:vmsim>
                     --master $<TARGET_FILE:fmu_master> --model ${m} --fmi ${v} --source ${PROJECT_SOURCE_DIR}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/${m}_fmi${v})
    set_tests_properties(fmi.export.${m}.fmi${v} PROPERTIES LABELS fmi TIMEOUT 300)
  endforeach()
  add_dependencies(fmu_master vmsim_fmu_binaries_${m})
endforeach()

# The exported plant's doStep against the native RK4 step (a benchmark, not a test).
if(VMSIM_BUILD_BENCHMARKS)
  add_executable(fmu_bench fmu_bench.cpp)
  target_link_libraries(fmu_bench PRIVATE vmsim_runtime benchmark::benchmark vmsim_warnings ${CMAKE_DL_LIBS})
  get_property(fmu_binaries GLOBAL PROPERTY VMSIM_FMU_BINARY_DIR)
  target_compile_definitions(fmu_bench PRIVATE VMSIM_FMU_BINARY_DIR="${fmu_binaries}")
  add_dependencies(fmu_bench vmsim_fmu_binaries_plant)
endif()

# The plant exported and run back inside vmsim (`kind: fmu`): the native trajectory bit for bit.
add_test(NAME fmi.roundtrip
         COMMAND ${VMSIM_FMI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/roundtrip_test.py --vmsim $<TARGET_FILE:vmsim>
                 --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/roundtrip)
set_tests_properties(fmi.roundtrip PROPERTIES LABELS fmi TIMEOUT 300)
