# The coupled plant: rigid-body cross-check against MuJoCo, energy, holding, IK, closed loop, roll, solvers.
find_package(mujoco REQUIRED)

vmsim_add_gtest(plant_crosscheck_tests SOURCES mujoco_crosscheck_test.cpp LIBS mujoco::mujoco LABELS plant)

add_library(vmsim_test_machine STATIC machine.cpp)
target_include_directories(vmsim_test_machine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vmsim_test_machine PUBLIC vmsim_runtime PRIVATE vmsim_warnings)

vmsim_add_gtest(plant_tests SOURCES energy_test.cpp arm_test.cpp outputs_test.cpp equilibrium_test.cpp batch4_test.cpp jacobian_test.cpp LIBS vmsim_test_machine LABELS plant)
