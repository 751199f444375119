# ------------------------------------------------------------------------------------------------
# GENERATED FILE: do NOT modify by hand.
# Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
# Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
# ------------------------------------------------------------------------------------------------

# The generated models, one static library each plus an aggregate target; position independent,
# for the shared objects that link them (the Python module, the FMUs).
add_library(vmsim_generated INTERFACE)
target_include_directories(vmsim_generated INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(vmsim_model_arm_controller STATIC arm_controller/arm_controller.cpp)
target_include_directories(vmsim_model_arm_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(vmsim_model_arm_controller PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vmsim_model_arm_controller PRIVATE vmsim_generated_flags)
target_link_libraries(vmsim_generated INTERFACE vmsim_model_arm_controller)
add_library(vmsim_model_plant STATIC plant/plant.cpp plant/plant_batch4.cpp plant/plant_jacobian.cpp)
target_include_directories(vmsim_model_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(vmsim_model_plant PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vmsim_model_plant PRIVATE vmsim_generated_flags)
target_link_libraries(vmsim_generated INTERFACE vmsim_model_plant)
set_source_files_properties(plant/plant_jacobian.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-fno-schedule-insns;-fno-sched-pressure>")
add_library(vmsim_model_vehicle STATIC vehicle/vehicle.cpp vehicle/vehicle_batch4.cpp vehicle/vehicle_jacobian.cpp)
target_include_directories(vmsim_model_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(vmsim_model_vehicle PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vmsim_model_vehicle PRIVATE vmsim_generated_flags)
target_link_libraries(vmsim_generated INTERFACE vmsim_model_vehicle)
set_source_files_properties(vehicle/vehicle_jacobian.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-fno-schedule-insns;-fno-sched-pressure>")
