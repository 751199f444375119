/* stair (../stair/stair.c) as an FMI 3.0 Model Exchange FMU: counter an Int32, the next event time
 * announced by fmi3UpdateDiscreteStates (common/fmi3_frame.c). */
#define STAIR_TOKEN "{vmsim-test-fmu-stair-fmi3}"
#include "../stair/stair.c"
