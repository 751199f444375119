/* resource (../resource/resource.c) as an FMI 3.0 Co-Simulation FMU: the resource folder comes as
 * the path resourcePath (common/fmi3_frame.c), not as a URI. */
#define RESOURCE_TOKEN "{vmsim-test-fmu-resource-fmi3}"
#include "../resource/resource.c"
