# Control design run at start-up: LQR and feedback-Nash LQ games (Eigen).
add_library(vmsim_control STATIC lq_game.cpp arm_game.cpp)
target_include_directories(vmsim_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_control PUBLIC Eigen3::Eigen PRIVATE vmsim_warnings)
