# Operator devices behind one interface (hal/operator.h).
add_library(vmsim_hal_interface INTERFACE)
target_include_directories(vmsim_hal_interface INTERFACE ${PROJECT_SOURCE_DIR})
