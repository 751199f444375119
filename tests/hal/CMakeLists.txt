# hal/ tests: unit tests anywhere (socketpair CAN frames, recorded input events), and the qemu test
# bed that runs the real HAL code on Debian's kernel with vcan and uinput.
vmsim_add_gtest(hal_unit_tests SOURCES
  mapping_test.cpp
  j1939_test.cpp
  can_source_test.cpp
  event_state_test.cpp
  replay_test.cpp
  feedback_test.cpp
  rig_config_test.cpp
  LIBS vmsim_test_alloc vmsim_hal
  LABELS "unit;hal"
  TIMEOUT 120)
target_compile_definitions(hal_unit_tests PRIVATE VMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/qemu/CMakeLists.txt)
  add_subdirectory(qemu)
endif()

if(VMSIM_BUILD_BENCHMARKS)
  add_executable(hal_bench hal_bench.cpp)
  target_link_libraries(hal_bench PRIVATE vmsim_hal benchmark::benchmark vmsim_warnings)
endif()
