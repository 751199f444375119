# Operator devices behind one interface (hal/operator.h).
add_library(vmsim_hal_interface INTERFACE)
target_include_directories(vmsim_hal_interface INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_hal_interface INTERFACE vmsim_core)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEVDEV REQUIRED IMPORTED_TARGET libevdev)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)

# Channel mapping and replay of recorded operator logs: plain C++, also used by the core runtime.
add_library(vmsim_hal_replay STATIC mapping.cpp replay/replay_source.cpp)
target_link_libraries(vmsim_hal_replay PUBLIC vmsim_hal_interface PRIVATE vmsim_warnings)

# The simulated human operator (issue 5): plain C++, an OperatorSource like the devices.
add_library(vmsim_hal_human STATIC human/human_source.cpp)
target_link_libraries(vmsim_hal_human PUBLIC vmsim_hal_interface PRIVATE vmsim_warnings)

# The device backends (evdev, SocketCAN), the rig config and the composite rig.
add_library(vmsim_hal STATIC
  feedback.cpp
  rig/rig.cpp
  rig/rig_config.cpp
  can/j1939.cpp
  can/can_source.cpp
  evdev/event_state.cpp
  evdev/evdev_source.cpp
  evdev/device_list.cpp)
target_link_libraries(vmsim_hal
  PUBLIC vmsim_hal_interface vmsim_hal_replay PkgConfig::LIBEVDEV Threads::Threads
  PRIVATE yaml-cpp vmsim_warnings)

# The `rig` source kind and the rig file's schemas, for every front end (vmsim, the Python module).
add_library(vmsim_hal_kinds STATIC cli/kinds.cpp)
target_link_libraries(vmsim_hal_kinds PUBLIC vmsim_hal vmsim_runtime PRIVATE vmsim_warnings)
vmsim_add_kinds(TARGET vmsim_hal_kinds HEADER hal/cli/kinds.h FUNCTION vmsim::hal::register_kinds)

# `vmsim devices`, plugged into the runtime's vmsim CLI.
add_library(vmsim_hal_cli STATIC cli/devices_command.cpp cli/extension.cpp)
target_link_libraries(vmsim_hal_cli PUBLIC vmsim_hal CLI11::CLI11 vmsim_runtime PRIVATE vmsim_warnings)
vmsim_add_extension(NAME hal TARGET vmsim_hal_cli)

# The same subcommand standalone, for tests and for a rig PC without the full vmsim.
add_executable(vmsim-devices cli/vmsim_devices_main.cpp)
target_link_libraries(vmsim-devices PRIVATE vmsim_hal_cli vmsim_warnings)
install(TARGETS vmsim-devices RUNTIME DESTINATION bin)
