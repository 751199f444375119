/* An FMU that reads its resources: at instantiation, the number in resources/value.txt becomes
 * the output value. FMI 2.0 Co-Simulation, where the importer gives the folder as a file: URI;
 * resource3.c builds the same model as FMI 3.0, where it is a path. A file that cannot be read or
 * holds no number refuses the instantiation through the logger. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include "../common/test_fmu.h"

#ifndef RESOURCE_TOKEN
#define RESOURCE_TOKEN "{vmsim-test-fmu-resource-fmi2}"
#endif

typedef struct {
  double value; /* 1 */
} Resource;

static const Var kVars[] = {
    {.vr = 0, .name = "time", .type = kFloat64, .kind = kIndependent},
    {.vr = 1, .name = "value", .type = kFloat64, .kind = kCalculated, .offset = offsetof(Resource, value)},
};

static bool instantiate(Instance* in) {
  char text[256];
  if (!fmu_read_resource(in, "value.txt", text, sizeof text)) return false;
  char* end = NULL;
  errno = 0;
  const double x = strtod(text, &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r' || *end == '\n')) ++end;
  if (end == text || !end || *end || errno || !isfinite(x)) {
    fmu_error(in, "the resource %svalue.txt holds no number: '%.40s'", in->resources, text);
    return false;
  }
  ((Resource*)in->model)->value = x;
  return true;
}

const ModelInfo kModel = {
    .token = RESOURCE_TOKEN,
    .vars = kVars,
    .n_vars = sizeof kVars / sizeof kVars[0],
    .model_size = sizeof(Resource),
    .co_simulation = true,
    .instantiate = instantiate,
};
