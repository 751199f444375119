# Shared control (issue 5): the road task, the automations and the simulated human's kind.
add_library(vmsim_shared STATIC road.cpp shared_tasks.cpp extension.cpp)
target_link_libraries(vmsim_shared PUBLIC vmsim_runtime vmsim_control vmsim_hal_human
  PRIVATE CLI11::CLI11 vmsim_warnings)
# `vmsim sweep` and `vmsim validation` run the metrics and plotting tool of the source tree.
target_compile_definitions(vmsim_shared PRIVATE
  VMSIM_SHARED_CONTROL_TOOL="${PROJECT_SOURCE_DIR}/runtime/tools/shared_control.py")
vmsim_add_extension(NAME shared TARGET vmsim_shared)
