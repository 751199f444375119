/* bouncing_ball (../bouncing_ball/bouncing_ball.c) as an FMI 3.0 Model Exchange FMU: the same
 * equations and value references over the FMI 3.0 frame (common/fmi3_frame.c). */
#define BALL_TOKEN "{vmsim-test-fmu-bouncing_ball-fmi3}"
#include "../bouncing_ball/bouncing_ball.c"
