/* The van der Pol oscillator x0' = x1, x1' = mu (1 - x0^2) x1 - x0: FMI 2.0 Model Exchange, two
 * states, no events; nonlinear, so the importer's integrator is checked against a reference solution
 * (tests/fmi/import_test.py). van_der_pol3.c builds the same model as FMI 3.0. */
#include <stddef.h>

#include "../common/test_fmu.h"

#ifndef VDP_TOKEN
#define VDP_TOKEN "{vmsim-test-fmu-van_der_pol-fmi2}"
#endif

typedef struct {
  double x0, der_x0; /* 1, 1/s: the oscillator is dimensionless */
  double x1, der_x1;
  double mu; /* 1: the damping's strength */
} VanDerPol;

enum { kVrTime, kVrX0, kVrDerX0, kVrX1, kVrDerX1, kVrMu };

static const Var kVars[] = {
    {.vr = kVrTime, .name = "time", .type = kFloat64, .kind = kIndependent},
    {.vr = kVrX0, .name = "x0", .type = kFloat64, .kind = kExact, .offset = offsetof(VanDerPol, x0)},
    {.vr = kVrDerX0,
     .name = "der(x0)",
     .type = kFloat64,
     .kind = kCalculated,
     .offset = offsetof(VanDerPol, der_x0)},
    {.vr = kVrX1, .name = "x1", .type = kFloat64, .kind = kExact, .offset = offsetof(VanDerPol, x1)},
    {.vr = kVrDerX1,
     .name = "der(x1)",
     .type = kFloat64,
     .kind = kCalculated,
     .offset = offsetof(VanDerPol, der_x1)},
    {.vr = kVrMu,
     .name = "mu",
     .type = kFloat64,
     .kind = kParameterTunable,
     .offset = offsetof(VanDerPol, mu)},
};

static void start(Instance* in) {
  VanDerPol* m = in->model;
  m->x0 = 2.0;
  m->x1 = 0.0;
  m->mu = 1.0;
}

static void calculate(Instance* in) {
  VanDerPol* m = in->model;
  m->der_x0 = m->x1;
  m->der_x1 = m->mu * (1.0 - m->x0 * m->x0) * m->x1 - m->x0;
}

static void get_states(Instance* in, double* x) {
  const VanDerPol* m = in->model;
  x[0] = m->x0;
  x[1] = m->x1;
}

static void set_states(Instance* in, const double* x) {
  VanDerPol* m = in->model;
  m->x0 = x[0];
  m->x1 = x[1];
}

static void get_derivatives(Instance* in, double* dx) {
  const VanDerPol* m = in->model;
  dx[0] = m->der_x0;
  dx[1] = m->der_x1;
}

const ModelInfo kModel = {
    .token = VDP_TOKEN,
    .vars = kVars,
    .n_vars = sizeof kVars / sizeof kVars[0],
    .model_size = sizeof(VanDerPol),
    .model_exchange = true,
    .n_states = 2,
    .start = start,
    .calculate = calculate,
    .get_states = get_states,
    .set_states = set_states,
    .get_derivatives = get_derivatives,
};
