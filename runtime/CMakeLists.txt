find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

# The core runtime: model wrappers, integrators, logs. No DDS, no devices.
add_library(vmsim_runtime STATIC
  integrate/integrator.cpp
  model/model_instance.cpp
  model/stepper.cpp
  log/csv_log.cpp)
target_include_directories(vmsim_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_runtime PUBLIC vmsim_generated Eigen3::Eigen PRIVATE vmsim_warnings)

add_executable(vmsim cli/main.cpp cli/maneuver.cpp)
target_link_libraries(vmsim PRIVATE vmsim_runtime CLI11::CLI11 vmsim_warnings)

# DDS publishing is a library of its own (the core builds and tests without it).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()

# Control design (LQR, LQ games) for the simulated human and the automation.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/control/CMakeLists.txt)
  add_subdirectory(control)
endif()
