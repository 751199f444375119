find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# The label `threads` marks the tests that start threads (the loop, log writers, DDS, the run's
# monitor, the evdev helper, the viewer's feed): the tsan test preset runs those under
# ThreadSanitizer. The target `threads_tests` builds what they run (the tsan build preset builds
# only that): vmsim_threads_targets(<target>...) adds to it.
add_custom_target(threads_tests)
function(vmsim_threads_targets)
  add_dependencies(threads_tests ${ARGN})
endfunction()

# One test binary per folder of unit, physics and integration tests. LABELS may be several
# ("runtime;threads"): gtest_discover_tests() cannot pass a list-valued property, so the labels are
# set on the discovered tests by an include file that CTest reads after the discovered list.
function(vmsim_add_gtest name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE vmsim_runtime GTest::gtest_main vmsim_warnings ${A_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_list PROPERTIES TIMEOUT ${A_TIMEOUT})
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file}
    "if(DEFINED ${name}_list)\n  set_tests_properties(\${${name}_list} PROPERTIES LABELS \"${A_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  if("threads" IN_LIST A_LABELS)
    vmsim_threads_targets(${name})
  endif()
endfunction()

vmsim_add_gtest(unit_tests SOURCES
  unit/integrator_test.cpp
  unit/model_instance_test.cpp
  unit/arm_kinematics_test.cpp
  unit/csv_log_test.cpp
  unit/mat_log_test.cpp
  LIBS PkgConfig::VMSIM_MATIO
  LABELS unit)

vmsim_add_gtest(physics_vehicle_tests SOURCES
  physics/vehicle_test.cpp
  physics/support.cpp
  LABELS physics)

# The allocation counter of the zero-allocation tests (an object library: it must replace the
# global allocation functions of every program that links it).
add_library(vmsim_test_alloc OBJECT support/alloc_counter.cpp)
target_include_directories(vmsim_test_alloc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_test_alloc PRIVATE vmsim_warnings)

# The DDS domain ids of the tests (VMSIM_TEST_DOMAIN_*), one table.
include(support/dds_domains.cmake)

# Test folders of the other areas, each with its own CMakeLists.txt.
foreach(area runtime log hal dds control plant integration ert viewer python study tools fmi soak)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The libFuzzer harnesses of the input parsers (clang builds with VMSIM_FUZZ: the asan preset).
if(VMSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# ThreadSanitizer builds (the tsan preset): the check that the suppressions leave our code checked.
if(VMSIM_SANITIZE MATCHES "thread")
  add_subdirectory(tsan)
endif()

# The generator: drift of generated/ against codegen_in/, under two hash seeds (determinism).
if(VMSIM_PYTHON)
  foreach(seed 0 4242)
    add_test(NAME codegen.generated_is_current_seed${seed}
      COMMAND ${CMAKE_COMMAND} -E env PYTHONHASHSEED=${seed} ${VMSIM_PYTHON} ${VMSIM_GENERATE} --check --quiet
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(codegen.generated_is_current_seed${seed} PROPERTIES LABELS codegen TIMEOUT 600)
  endforeach()
  add_test(NAME codegen.generator_unit_tests
    COMMAND ${VMSIM_PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/codegen -p "test_*.py" -v
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(codegen.generator_unit_tests PROPERTIES LABELS codegen TIMEOUT 300)
else()
  add_test(NAME codegen.python_missing COMMAND ${CMAKE_COMMAND} -E echo
    "FAIL: /usr/bin/python3 with python3-sympy is needed for the generator tests; run ci/setup")
  set_tests_properties(codegen.python_missing PROPERTIES WILL_FAIL ON)
endif()

# The layering: no two folders of runtime/ and hal/ include each other (tests/layering/folder_graph.py).
if(VMSIM_PYTHON)
  add_test(NAME layering.no_folder_cycles COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/layering/folder_graph.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(layering.no_folder_cycles PROPERTIES LABELS layering TIMEOUT 60)
endif()

# The key tables in docs/ are printed from the blocks' schemas, docs/dds.md's topic table from the
# DDS topic table (tests/docs/schema_docs.py).
if(VMSIM_PYTHON)
  add_test(NAME docs.schema_tables
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/schema_docs.py check --vmsim $<TARGET_FILE:vmsim>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.schema_tables PROPERTIES LABELS docs TIMEOUT 120)
  add_test(NAME docs.schema_docs_checker
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_schema_docs.py --vmsim $<TARGET_FILE:vmsim>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.schema_docs_checker PROPERTIES LABELS docs TIMEOUT 120)
  # Relative links resolve, the README's scenario table is complete and its model sizes current, no
  # history wording (tests/docs/check_docs.py; about 0.3 s), and that checker's own test.
  add_test(NAME docs.links_tables_wording
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py --vmsim $<TARGET_FILE:vmsim>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs.links_tables_wording PROPERTIES LABELS docs TIMEOUT 60)
  add_test(NAME docs.check_docs_checker COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_check_docs.py)
  set_tests_properties(docs.check_docs_checker PROPERTIES LABELS "docs;script" TIMEOUT 60)
  add_custom_target(update_schema_docs
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/schema_docs.py update --vmsim $<TARGET_FILE:vmsim>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS vmsim
    COMMENT "Rewriting the generated key tables in docs/*.md from the schemas"
    USES_TERMINAL)
else()
  add_test(NAME docs.python_missing COMMAND ${CMAKE_COMMAND} -E echo
    "FAIL: /usr/bin/python3 is needed to check the generated key tables in docs/; run ci/setup")
  set_tests_properties(docs.python_missing PROPERTIES LABELS docs WILL_FAIL ON)
endif()

# Golden baselines: every shipped scenario's SIL logs, byte for byte (tests/golden/golden.py).
# `cmake --build <dir> --target update_golden` rewrites them after a change of behaviour on purpose.
# The baselines hold what one build computes: floating point differs at rounding level with another
# compiler, other flags for the generated code or sanitizer instrumentation. A build of another
# flavour reports the check as skipped, saying which flavour the baselines need.
if(VMSIM_HOST_HAS_X86_64_V3 AND VMSIM_GENERATED_ARCH STREQUAL "auto")
  set(_vmsim_arch "x86-64-v3")
else()
  set(_vmsim_arch "${VMSIM_GENERATED_ARCH}")
endif()
set(_vmsim_sanitize "${VMSIM_SANITIZE}")
if(NOT _vmsim_sanitize)
  set(_vmsim_sanitize "none")
endif()
set(VMSIM_BUILD_FLAVOR
    "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}, generated code ${_vmsim_arch}, sanitizers ${_vmsim_sanitize}")
if(VMSIM_PYTHON)
  file(GLOB _vmsim_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
  foreach(scenario IN LISTS _vmsim_scenarios)
    get_filename_component(name ${scenario} NAME_WE)
    add_test(NAME golden.${name}
      COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.py check --vmsim $<TARGET_FILE:vmsim>
              --flavor "${VMSIM_BUILD_FLAVOR}" ${scenario}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(golden.${name} PROPERTIES LABELS golden TIMEOUT 900 SKIP_RETURN_CODE 77)
    add_test(NAME resume.${name}
      COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.py resume --vmsim $<TARGET_FILE:vmsim> ${scenario}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(resume.${name} PROPERTIES LABELS "golden;checkpoint" TIMEOUT 900)
  endforeach()
  add_custom_target(update_golden
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.py update --vmsim $<TARGET_FILE:vmsim>
            --flavor "${VMSIM_BUILD_FLAVOR}"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS vmsim
    COMMENT "Rewriting the golden baselines in tests/golden/ from the shipped scenarios"
    USES_TERMINAL)
endif()

if(VMSIM_BUILD_BENCHMARKS)
  add_executable(model_bench bench/model_bench.cpp)
  target_link_libraries(model_bench PRIVATE vmsim_runtime benchmark::benchmark vmsim_warnings)
  # Simulation::step(2000) in C++, the reference of tests/bench/python_bench.py.
  add_executable(step_bench bench/step_bench.cpp)
  target_include_directories(step_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(step_bench PRIVATE vmsim_runtime vmsim_kinds vmsim_warnings)
  # McapWriter::write() per message and the file bytes per message (docs/recording.md).
  add_executable(mcap_bench bench/mcap_bench.cpp)
  target_link_libraries(mcap_bench PRIVATE vmsim_runtime benchmark::benchmark vmsim_warnings)
  # A CSV row with and without the flush interval's clock read (docs/runtime.md, Benchmarks).
  add_executable(log_bench bench/log_bench.cpp)
  target_link_libraries(log_bench PRIVATE vmsim_runtime benchmark::benchmark vmsim_warnings)
endif()
