# The coupled plant: rigid-body cross-check against MuJoCo, energy, holding, IK, closed loop, roll, solvers.
find_package(mujoco REQUIRED)

vmsim_add_gtest(plant_crosscheck_tests SOURCES mujoco_crosscheck_test.cpp LIBS mujoco::mujoco LABELS plant)
