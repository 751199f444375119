vmsim_add_gtest(control_tests SOURCES lq_game_test.cpp LIBS vmsim_control LABELS unit)
