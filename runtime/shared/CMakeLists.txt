# Shared control: the road task, the automations and the simulated human's kind.
add_library(vmsim_shared STATIC road.cpp shared_tasks.cpp kinds.cpp)
target_link_libraries(vmsim_shared PUBLIC vmsim_runtime vmsim_control vmsim_hal_human PRIVATE vmsim_warnings)
vmsim_add_kinds(TARGET vmsim_shared HEADER runtime/shared/register.h FUNCTION vmsim::shared::register_kinds)

# `vmsim study`, `vmsim sweep` and `vmsim validation`, which run the Python tools installed next to
# vmsim (share/vmsim/tools, runtime/CMakeLists.txt).
add_library(vmsim_shared_cli STATIC extension.cpp)
target_include_directories(vmsim_shared_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_shared_cli PRIVATE CLI11::CLI11 vmsim_warnings)
vmsim_add_extension(NAME shared TARGET vmsim_shared_cli)
