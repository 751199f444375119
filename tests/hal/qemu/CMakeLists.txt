# The qemu test bed: boots Debian's generic kernel (vcan, uinput) with a busybox initramfs holding
# hal_vm_tests, vmsim-devices, vmsim with the shipped scenarios and can-utils, and runs the real
# HAL code there, and the rig scenarios with uinput devices. The binary is not
# registered on its own: on the host (no vcan, no uinput) it would only fail.
add_executable(hal_vm_tests hal_vm_test.cpp uinput_device.cpp)
target_link_libraries(hal_vm_tests PRIVATE vmsim_test_alloc vmsim_hal vmsim_hal_cli GTest::gtest_main vmsim_warnings)
target_include_directories(hal_vm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME hal.qemu_vcan_uinput
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu_tests.sh
    --tests $<TARGET_FILE:hal_vm_tests>
    --devices $<TARGET_FILE:vmsim-devices>
    --vmsim $<TARGET_FILE:vmsim>
    --scenarios ${PROJECT_SOURCE_DIR}/scenarios
    --work ${CMAKE_CURRENT_BINARY_DIR}/vm)
# At most 2 minutes (the script's own qemu timeout is shorter, so it reports what happened).
# Labelled `threads`: it is the test of the evdev source's helper thread (the tsan preset runs it).
set_tests_properties(hal.qemu_vcan_uinput PROPERTIES LABELS "hal;integration;qemu;threads" TIMEOUT 120)
vmsim_threads_targets(hal_vm_tests vmsim-devices vmsim)
