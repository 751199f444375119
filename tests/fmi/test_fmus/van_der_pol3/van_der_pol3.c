/* van_der_pol (../van_der_pol/van_der_pol.c) as an FMI 3.0 Model Exchange FMU: the same equations
 * and value references over the FMI 3.0 frame (common/fmi3_frame.c). */
#define VDP_TOKEN "{vmsim-test-fmu-van_der_pol-fmi3}"
#include "../van_der_pol/van_der_pol.c"
