# Shared control (issue 5): the road task, the automations and the simulated human's kind.
add_library(vmsim_shared STATIC road.cpp shared_tasks.cpp extension.cpp)
target_link_libraries(vmsim_shared PUBLIC vmsim_runtime vmsim_control vmsim_hal_human PRIVATE vmsim_warnings)
vmsim_add_extension(NAME shared TARGET vmsim_shared)
