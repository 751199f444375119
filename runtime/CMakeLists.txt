find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# MCAP recordings (runtime/log/mcap_writer.cpp): chunk compression and the format's CRC-32.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VMSIM_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(VMSIM_LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)
# MAT v5 files (the `mat` log kind): Debian's libmatio-dev.
pkg_check_modules(VMSIM_MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)

# The bottom layer every other library may use, hal/ included: the strict configuration reader
# with schemas, the registry of blocks, channel functions, the SPSC ring, name suggestions, the
# checkpoint byte stream and the rate rule. It depends on no other folder of the project.
add_library(vmsim_core STATIC
  core/config_node.cpp
  core/schema.cpp
  core/registry.cpp
  core/names.cpp
  core/channel_function.cpp
  core/state_io.cpp
  core/rates.cpp)
target_include_directories(vmsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_core PUBLIC yaml-cpp PRIVATE vmsim_warnings)

# The runtime: model wrappers, integrators, the scheduler and loop, the built-in blocks, logs, and
# the scenario loader with the Simulation object. No DDS, no devices: those libraries plug in
# through vmsim::Registry and vmsim_add_extension().
add_library(vmsim_runtime STATIC
  integrate/integrator.cpp
  model/model_instance.cpp
  model/model_task.cpp
  model/batch_group.cpp
  model/equilibrium.cpp
  model/arm_kinematics.cpp
  sched/clock.cpp
  sched/histogram.cpp
  sched/signal_bus.cpp
  sched/scheduler.cpp
  sched/loop.cpp
  blocks/operator_task.cpp
  blocks/drive_controller.cpp
  blocks/builtin.cpp
  blocks/log_file.cpp
  log/csv_log.cpp
  log/part_file.cpp
  log/mat_log.cpp
  log/log_task.cpp
  log/log_writer.cpp
  log/mcap_writer.cpp
  log/mcap_reader.cpp
  scenario/kinds.cpp
  scenario/loader.cpp
  scenario/lockstep.cpp
  scenario/report.cpp
  scenario/simulation.cpp)
target_include_directories(vmsim_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(vmsim_runtime PRIVATE VMSIM_VERSION="${PROJECT_VERSION}")
# `git describe` of the source tree at configure time, for --version and summary.json (empty
# outside a git checkout). Only report.cpp sees it: checkpoints name the project version alone.
find_package(Git QUIET)
set(VMSIM_GIT_DESCRIBE "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE VMSIM_GIT_DESCRIBE
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _vmsim_git_rc)
  if(NOT _vmsim_git_rc EQUAL 0)
    set(VMSIM_GIT_DESCRIBE "")
  endif()
endif()
set_property(SOURCE scenario/report.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             VMSIM_GIT_DESCRIBE="${VMSIM_GIT_DESCRIBE}")
# The Runge-Kutta stage sums are loops over the state vector: vectorise them even with an epilogue
# (GCC's -O2 only vectorises loops it can prove need none; clang's -O2 vectorises them already and
# has no such option). No contraction: every element, in the vector body or the epilogue, of one
# model or of four lanes (BatchGroup), goes through the same operations whatever -march a build
# adds.
set_source_files_properties(integrate/integrator.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")
target_link_libraries(vmsim_runtime
  PUBLIC vmsim_core vmsim_generated vmsim_hal_interface vmsim_hal_replay Eigen3::Eigen yaml-cpp Threads::Threads
         nlohmann_json::nlohmann_json
  PRIVATE vmsim_warnings PkgConfig::VMSIM_ZSTD PkgConfig::VMSIM_LZ4 ZLIB::ZLIB PkgConfig::VMSIM_MATIO)

add_executable(vmsim cli/main.cpp cli/run_command.cpp cli/bench_command.cpp cli/schema_command.cpp cli/usage.cpp)
target_link_libraries(vmsim PRIVATE vmsim_runtime CLI11::CLI11 nlohmann_json::nlohmann_json vmsim_warnings)
target_include_directories(vmsim PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
install(TARGETS vmsim RUNTIME DESTINATION bin)

# The Python tools `vmsim study`, `sweep` and `validation` run (and plot_log.py). vmsim finds them in
# ../share/vmsim/tools relative to itself: build/<preset>/share/vmsim/tools in the build tree (vmsim
# is build/<preset>/runtime/vmsim), <prefix>/share/vmsim/tools once installed.
set(_vmsim_tools study.py shared_control.py plot_log.py log_formats.py)
set(_vmsim_tools_out "")
foreach(f IN LISTS _vmsim_tools)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/share/vmsim/tools/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/tools/${f}
            ${CMAKE_BINARY_DIR}/share/vmsim/tools/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/${f})
  list(APPEND _vmsim_tools_out ${CMAKE_BINARY_DIR}/share/vmsim/tools/${f})
endforeach()
add_custom_target(vmsim_tools ALL DEPENDS ${_vmsim_tools_out})
add_dependencies(vmsim vmsim_tools)
list(TRANSFORM _vmsim_tools PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/tools/)
install(PROGRAMS ${_vmsim_tools} DESTINATION share/vmsim/tools)
# The shipped scenarios (and the recordings they replay) as examples.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION share/vmsim/scenarios)

# Scenario kinds from other libraries, for every front end (the vmsim command, the Python module).
# A library calls, in its CMakeLists.txt,
#   vmsim_add_kinds(TARGET <library> HEADER <its header> FUNCTION <namespace::function>)
# where FUNCTION(vmsim::Registry&), declared in HEADER, registers its kinds; vmsim_kinds links the
# library and vmsim::register_library_kinds() (runtime/cli/library_kinds.h) calls each function.
add_library(vmsim_kinds STATIC cli/library_kinds.cpp)
target_include_directories(vmsim_kinds PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vmsim_kinds PUBLIC vmsim_runtime PRIVATE vmsim_warnings)
target_link_libraries(vmsim PRIVATE vmsim_kinds)
set_property(GLOBAL PROPERTY VMSIM_KINDS_HEADERS "")
set_property(GLOBAL PROPERTY VMSIM_KINDS_FUNCTIONS "")
function(vmsim_add_kinds)
  cmake_parse_arguments(A "" "TARGET;HEADER;FUNCTION" "" ${ARGN})
  if(NOT A_TARGET OR NOT A_HEADER OR NOT A_FUNCTION)
    message(FATAL_ERROR "vmsim_add_kinds(TARGET <library> HEADER <header> FUNCTION <namespace::function>)")
  endif()
  target_link_libraries(vmsim_kinds PUBLIC ${A_TARGET})
  set_property(GLOBAL APPEND PROPERTY VMSIM_KINDS_HEADERS ${A_HEADER})
  set_property(GLOBAL APPEND PROPERTY VMSIM_KINDS_FUNCTIONS ${A_FUNCTION})
endfunction()

# Subcommands of the vmsim command from other libraries. A library calls, in its CMakeLists.txt,
#   vmsim_add_extension(NAME <name> TARGET <library>)
# and defines `void vmsim_extension_<name>(vmsim::Extension& ext)` (runtime/cli/extension.h);
# vmsim links the library and calls that function at start-up (docs/runtime.md).
set_property(GLOBAL PROPERTY VMSIM_EXTENSIONS "")
function(vmsim_add_extension)
  cmake_parse_arguments(A "" "NAME;TARGET" "" ${ARGN})
  if(NOT A_NAME OR NOT A_TARGET)
    message(FATAL_ERROR "vmsim_add_extension(NAME <name> TARGET <library>)")
  endif()
  target_link_libraries(vmsim PRIVATE ${A_TARGET})
  set_property(GLOBAL APPEND PROPERTY VMSIM_EXTENSIONS ${A_NAME})
endfunction()
# Written once the whole tree is configured, so libraries of directories added after this one count.
function(vmsim_write_extensions)
  get_property(names GLOBAL PROPERTY VMSIM_EXTENSIONS)
  set(content "// Generated by runtime/CMakeLists.txt: one line per vmsim_add_extension().\n")
  foreach(n IN LISTS names)
    string(APPEND content "VMSIM_EXTENSION(${n})\n")
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/runtime/vmsim_extensions.inc CONTENT "${content}" @ONLY)
  get_property(headers GLOBAL PROPERTY VMSIM_KINDS_HEADERS)
  get_property(functions GLOBAL PROPERTY VMSIM_KINDS_FUNCTIONS)
  set(content "// Generated by runtime/CMakeLists.txt: the header of every vmsim_add_kinds().\n")
  foreach(h IN LISTS headers)
    string(APPEND content "#include \"${h}\"\n")
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/runtime/vmsim_kinds_headers.inc CONTENT "${content}" @ONLY)
  set(content "// Generated by runtime/CMakeLists.txt: the function of every vmsim_add_kinds().\n")
  foreach(f IN LISTS functions)
    string(APPEND content "VMSIM_KINDS(${f})\n")
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/runtime/vmsim_kinds_functions.inc CONTENT "${content}" @ONLY)
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL vmsim_write_extensions)

# DDS publishing is a library of its own (the core builds and tests without it).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()

# Embedded Coder (ERT) models as scenario tasks (docs/ert.md).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ert/CMakeLists.txt)
  add_subdirectory(ert)
endif()

# FMI: models as FMUs, FMUs as scenario tasks (docs/fmi.md). Sanitizer builds import FMUs but do not
# export them: an FMU is a self-contained shared library (`-z defs`, libstdc++ linked in) for tools
# without the sanitizers' run-time libraries.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fmi/CMakeLists.txt)
  add_subdirectory(fmi)
endif()

# Control design (LQR, LQ games) for the simulated human and the automation.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/control/CMakeLists.txt)
  add_subdirectory(control)
endif()

# Shared control: the simulated human's kind, the road task, the automations (issue 5).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/shared/CMakeLists.txt)
  add_subdirectory(shared)
endif()
