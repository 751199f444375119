# DDS publishing and commands (issue 7): Cyclone DDS through its C API, types from IDL.
# A library of its own; the core runtime builds and tests without it (runtime/CMakeLists.txt adds
# this folder only when it exists).
find_package(CycloneDDS REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# The types: ROS 2 messages and vmsim's own, @final (plain CDR) as rmw_cyclonedds expects.
idlc_generate(TARGET vmsim_dds_idl FILES idl/ros_types.idl idl/vmsim_types.idl
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl DEFAULT_EXTENSIBILITY final)
# Compiled once, as C without the project's C++ warning flags (idlc's output is not ours).
add_library(vmsim_dds_types STATIC ${CMAKE_CURRENT_BINARY_DIR}/ros_types.c ${CMAKE_CURRENT_BINARY_DIR}/vmsim_types.c)
add_dependencies(vmsim_dds_types vmsim_dds_idl_generate)
target_include_directories(vmsim_dds_types SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vmsim_dds_types PUBLIC CycloneDDS::ddsc)

# The bridge: the topic table, domain configuration, the `dds` publishing task, the command readers,
# echo/topics/send/bench, and the scenario kinds (for every front end: vmsim, the Python module).
add_library(vmsim_dds STATIC
  kinds.cpp
  topics.cpp
  domain.cpp
  samples.cpp
  topic_samples.cpp
  cdr.cpp
  record_task.cpp
  poll_window.cpp
  publish_task.cpp
  commands.cpp
  tools.cpp)
target_include_directories(vmsim_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_dds
  PUBLIC vmsim_runtime vmsim_dds_types CycloneDDS::ddsc Threads::Threads
  PRIVATE vmsim_warnings)

vmsim_add_kinds(TARGET vmsim_dds HEADER runtime/dds/kinds.h FUNCTION vmsim::dds::add_dds_kinds)

# The `echo`, `dds-topics`, `dds-send` and `dds-bench` subcommands, plugged into vmsim.
add_library(vmsim_dds_cli STATIC cli/extension.cpp)
target_link_libraries(vmsim_dds_cli PUBLIC vmsim_dds CLI11::CLI11 PRIVATE vmsim_warnings)
vmsim_add_extension(NAME dds TARGET vmsim_dds_cli)

# The same tools standalone (a subscriber / commander on another PC, and the test processes).
add_executable(vmsim-dds cli/vmsim_dds_main.cpp)
target_link_libraries(vmsim-dds PRIVATE vmsim_dds_cli vmsim_warnings)

# The ROS 2 package `vmsim` in docs/ros2/vmsim (messages from the IDL, the URDF from the parameter
# files, the loopback Cyclone configuration from domain_xml()); tests/dds checks it is current.
if(VMSIM_PYTHON)
  add_custom_target(update_ros2_files
    COMMAND ${VMSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/ros2_files.py update --tool $<TARGET_FILE:vmsim-dds>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDS vmsim-dds
    COMMENT "Rewriting docs/ros2/vmsim from the IDL, the parameter files and the DDS configuration"
    USES_TERMINAL)
endif()
install(TARGETS vmsim-dds RUNTIME DESTINATION bin)
