/* Direct feedthrough of every FMI 2.0 type: FMI 2.0 Co-Simulation. Each output is its input as set
 * now (a get after a set sees the new value without a step); a tunable gain and a fixed String
 * parameter have outputs of their own. For the importer's conversions of bus values to the FMU's
 * types (tests/fmi/import_test.py). */
#include <stddef.h>
#include <string.h>

#include "../common/test_fmu.h"

typedef struct {
  double real_in, real_out;
  double gain; /* 1 */
  double real_gain_out;
  int int_in, int_out;
  int bool_in, bool_out; /* fmi2Boolean */
  int enum_in, enum_out; /* the enumeration Level: 1 low, 2 medium, 3 high */
  char label[256];
  int label_length;
} Feedthrough;

enum {
  kVrTime,
  kVrRealIn,
  kVrIntIn,
  kVrBoolIn,
  kVrEnumIn,
  kVrRealOut,
  kVrIntOut,
  kVrBoolOut,
  kVrEnumOut,
  kVrGain,
  kVrRealGainOut,
  kVrLabel,
  kVrLabelLength
};

#define F(field) .offset = offsetof(Feedthrough, field)
static const Var kVars[] = {
    {.vr = kVrTime, .name = "time", .type = kFloat64, .kind = kIndependent},
    {.vr = kVrRealIn, .name = "real_in", .type = kFloat64, .kind = kInput, F(real_in)},
    {.vr = kVrIntIn, .name = "int_in", .type = kInt32, .kind = kDiscreteInput, F(int_in)},
    {.vr = kVrBoolIn, .name = "bool_in", .type = kBoolean, .kind = kDiscreteInput, F(bool_in)},
    {.vr = kVrEnumIn,
     .name = "enum_in",
     .type = kInt32,
     .kind = kDiscreteInput,
     F(enum_in),
     .ranged = true,
     .min = 1,
     .max = 3},
    {.vr = kVrRealOut, .name = "real_out", .type = kFloat64, .kind = kCalculated, F(real_out)},
    {.vr = kVrIntOut, .name = "int_out", .type = kInt32, .kind = kCalculated, F(int_out)},
    {.vr = kVrBoolOut, .name = "bool_out", .type = kBoolean, .kind = kCalculated, F(bool_out)},
    {.vr = kVrEnumOut, .name = "enum_out", .type = kInt32, .kind = kCalculated, F(enum_out)},
    {.vr = kVrGain, .name = "gain", .type = kFloat64, .kind = kParameterTunable, F(gain)},
    {.vr = kVrRealGainOut, .name = "real_gain_out", .type = kFloat64, .kind = kCalculated, F(real_gain_out)},
    {.vr = kVrLabel,
     .name = "label",
     .type = kString,
     .kind = kParameterFixed,
     F(label),
     .capacity = sizeof(((Feedthrough*)0)->label)},
    {.vr = kVrLabelLength, .name = "label_length", .type = kInt32, .kind = kCalculated, F(label_length)},
};
#undef F

static void start(Instance* in) {
  Feedthrough* m = in->model;
  m->enum_in = 1;
  m->gain = 1.0;
  strcpy(m->label, "vmsim");
}

static void calculate(Instance* in) {
  Feedthrough* m = in->model;
  m->real_out = m->real_in;
  m->int_out = m->int_in;
  m->bool_out = m->bool_in;
  m->enum_out = m->enum_in;
  m->real_gain_out = m->gain * m->real_in;
  m->label_length = (int)strlen(m->label);
}

const ModelInfo kModel = {
    .token = "{vmsim-test-fmu-feedthrough-fmi2}",
    .vars = kVars,
    .n_vars = sizeof kVars / sizeof kVars[0],
    .model_size = sizeof(Feedthrough),
    .co_simulation = true,
    .start = start,
    .calculate = calculate,
};
