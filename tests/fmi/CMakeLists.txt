# FMI export (runtime/fmi, docs/fmi.md): every generated model exported as FMI 2.0 and 3.0 FMUs
# and checked from outside vmsim: the model description against the standard's XSD (xmllint), the
# binary's exported symbols against the functions the standard requires, and, for the models with
# a native reference run, the test importer fmu_master.c (C, libxml2, dlopen; none of vmsim's code)
# stepping the FMU against the native run's log.
if(NOT TARGET vmsim_fmi)
  return()  # sanitizer builds have no FMI export (runtime/CMakeLists.txt)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(VMSIM_TEST_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
# C, and its own malloc family (it counts the FMU's allocations): no project warnings target.
add_executable(fmu_master fmu_master.c)
target_link_libraries(fmu_master PRIVATE PkgConfig::VMSIM_TEST_LIBXML2 ${CMAKE_DL_LIBS} m)

find_program(VMSIM_FMI_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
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
