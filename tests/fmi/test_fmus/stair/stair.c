/* A counter that time events step: FMI 2.0 Model Exchange without continuous states. counter is 1
 * from t = 0 and grows by 1 at each of t = 1, 2, 3 ... s, which the FMU announces one at a time as
 * the next event time at each discrete update (fmi2NewDiscreteStates). stair3.c builds the same
 * model as FMI 3.0 (fmi3UpdateDiscreteStates). */
#include <stdint.h>

#include "../common/test_fmu.h"

#ifndef STAIR_TOKEN
#define STAIR_TOKEN "{vmsim-test-fmu-stair-fmi2}"
#endif

/* [s] an update this close before the next event time is that event: the importer's time, a sum
 * of steps, may fall short of t_k by rounding */
static const double kEventTimeTolerance = 1e-9;

typedef struct {
  int32_t counter;
  double next_event; /* s */
} Stair;

enum { kVrTime, kVrCounter };

static const Var kVars[] = {
    {.vr = kVrTime, .name = "time", .type = kFloat64, .kind = kIndependent},
    {.vr = kVrCounter,
     .name = "counter",
     .type = kInt32,
     .kind = kCalculated,
     .offset = offsetof(Stair, counter)},
};

static void initialize(Instance* in) {
  Stair* s = in->model;
  s->counter = 1;
  s->next_event = 1.0;
}

static void event(Instance* in, EventUpdate* u) {
  Stair* s = in->model;
  if (in->time >= s->next_event - kEventTimeTolerance) {
    ++s->counter;
    s->next_event += 1.0;
    fmu_log(in, kOK, "logEvents", "t = %.17g s: counter %d", in->time, (int)s->counter);
  }
  u->next_event_defined = true;
  u->next_event_time = s->next_event;
}

const ModelInfo kModel = {
    .token = STAIR_TOKEN,
    .vars = kVars,
    .n_vars = sizeof kVars / sizeof kVars[0],
    .model_size = sizeof(Stair),
    .model_exchange = true,
    .initialize = initialize,
    .event = event,
};
