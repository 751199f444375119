/* A ball dropped from h0 onto the ground, bouncing back with restitution e until it rests: FMI 2.0
 * Model Exchange with one state event indicator, the height. Between impacts the motion is a
 * parabola, which RK4 integrates exactly: the impacts' times and the apexes are known in closed form
 * (tests/fmi/import_test.py). bouncing_ball3.c builds the same model as FMI 3.0. */
#include <math.h>
#include <stddef.h>

#include "../common/test_fmu.h"

#ifndef BALL_TOKEN
#define BALL_TOKEN "{vmsim-test-fmu-bouncing_ball-fmi2}"
#endif

/* below this speed after an impact [m/s] the ball rests: without it the impacts would come ever
 * closer in time (a Zeno point at about 2.6 s for the defaults) */
static const double kRestSpeed = 0.01;

typedef struct {
  double h, der_h; /* m, m/s */
  double v, der_v; /* m/s, m/s^2 */
  double g;        /* m/s^2 */
  double e;        /* 1: speed after an impact over the speed before it */
  double h0;       /* m: the height at the start */
  bool resting;
} Ball;

enum { kVrTime, kVrH, kVrDerH, kVrV, kVrDerV, kVrG, kVrE, kVrH0 };

static const Var kVars[] = {
    {.vr = kVrTime, .name = "time", .type = kFloat64, .kind = kIndependent},
    {.vr = kVrH, .name = "h", .type = kFloat64, .kind = kCalculated, .offset = offsetof(Ball, h)},
    {.vr = kVrDerH, .name = "der(h)", .type = kFloat64, .kind = kCalculated, .offset = offsetof(Ball, der_h)},
    {.vr = kVrV, .name = "v", .type = kFloat64, .kind = kExact, .offset = offsetof(Ball, v)},
    {.vr = kVrDerV, .name = "der(v)", .type = kFloat64, .kind = kCalculated, .offset = offsetof(Ball, der_v)},
    {.vr = kVrG, .name = "g", .type = kFloat64, .kind = kParameterFixed, .offset = offsetof(Ball, g)},
    {.vr = kVrE, .name = "e", .type = kFloat64, .kind = kParameterTunable, .offset = offsetof(Ball, e)},
    {.vr = kVrH0, .name = "h0", .type = kFloat64, .kind = kParameterFixed, .offset = offsetof(Ball, h0)},
};

static void start(Instance* in) {
  Ball* b = in->model;
  b->g = 9.81;
  b->e = 0.7;
  b->h0 = 1.0;
  b->v = 0.0;
}

static void initialize(Instance* in) {
  Ball* b = in->model;
  b->h = b->h0;
  b->resting = false;
}

static void calculate(Instance* in) {
  Ball* b = in->model;
  b->der_h = b->resting ? 0.0 : b->v;
  b->der_v = b->resting ? 0.0 : -b->g;
}

static void get_states(Instance* in, double* x) {
  const Ball* b = in->model;
  x[0] = b->h;
  x[1] = b->v;
}

static void set_states(Instance* in, const double* x) {
  Ball* b = in->model;
  b->h = x[0];
  b->v = x[1];
}

static void get_derivatives(Instance* in, double* dx) {
  const Ball* b = in->model;
  dx[0] = b->der_h;
  dx[1] = b->der_v;
}

static void get_event_indicators(Instance* in, double* z) { z[0] = ((const Ball*)in->model)->h; }

/* The impact: the event indicator h has reached 0 from above. h stays as it is (a few nanometres
 * below 0 at most, from the importer's event location); the speed turns. */
static void event(Instance* in, EventUpdate* u) {
  Ball* b = in->model;
  if (b->resting || !(b->h <= 0.0 && b->v < 0.0)) return; /* e.g. h crossing 0 upwards after an impact */
  b->v = -b->e * b->v;
  if (fabs(b->v) < kRestSpeed) {
    b->v = 0.0;
    b->resting = true;
  }
  u->values_changed = true;
  fmu_log(in, kOK, "logEvents", "t = %.17g s: impact, v = %.17g m/s%s", in->time, b->v,
          b->resting ? ", resting" : "");
}

const ModelInfo kModel = {
    .token = BALL_TOKEN,
    .vars = kVars,
    .n_vars = sizeof kVars / sizeof kVars[0],
    .model_size = sizeof(Ball),
    .model_exchange = true,
    .n_states = 2,
    .n_event_indicators = 1,
    .start = start,
    .initialize = initialize,
    .calculate = calculate,
    .get_states = get_states,
    .set_states = set_states,
    .get_derivatives = get_derivatives,
    .get_event_indicators = get_event_indicators,
    .event = event,
};
