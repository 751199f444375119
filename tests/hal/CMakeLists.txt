# hal/ tests: unit tests anywhere (socketpair CAN frames, recorded input events), and the qemu test
# bed that runs the real HAL code on Debian's kernel with vcan and uinput.
# As vmsim_add_gtest() does, but with two labels, "unit" and "hal" (gtest_discover_tests() cannot
# pass a list-valued property: the labels are set on the discovered tests by a second include file).
add_executable(hal_unit_tests
  mapping_test.cpp
  j1939_test.cpp
  can_source_test.cpp
  event_state_test.cpp
  replay_test.cpp
  feedback_test.cpp
  rig_config_test.cpp)
target_link_libraries(hal_unit_tests PRIVATE vmsim_test_alloc vmsim_hal vmsim_runtime GTest::gtest_main vmsim_warnings)
target_include_directories(hal_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(hal_unit_tests DISCOVERY_TIMEOUT 60 TEST_LIST hal_unit_tests_list PROPERTIES TIMEOUT 120)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hal_unit_tests_labels.cmake
  "if(DEFINED hal_unit_tests_list)\n  set_tests_properties(\${hal_unit_tests_list} PROPERTIES LABELS \"unit;hal\")\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/hal_unit_tests_labels.cmake)
target_compile_definitions(hal_unit_tests PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/qemu/CMakeLists.txt)
  add_subdirectory(qemu)
endif()

if(VMSIM_BUILD_BENCHMARKS)
  add_executable(hal_bench hal_bench.cpp)
  target_link_libraries(hal_bench PRIVATE vmsim_hal benchmark::benchmark vmsim_warnings)
endif()
