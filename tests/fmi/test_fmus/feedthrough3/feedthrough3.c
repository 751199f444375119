/* Direct feedthrough of every FMI 3.0 type: FMI 3.0 Co-Simulation. Each TYPE_out is TYPE_in as set
 * now (a get after a set sees the new value without a step); a fixed String and a fixed Binary
 * parameter have outputs of their own. For the importer's conversions of bus values to the FMU's
 * types: rounding, saturation, Booleans (tests/fmi/import_test.py). */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "../common/test_fmu.h"

typedef struct {
  float f32_in, f32_out;
  double f64_in, f64_out;
  int8_t i8_in, i8_out;
  uint8_t u8_in, u8_out;
  int16_t i16_in, i16_out;
  uint16_t u16_in, u16_out;
  int32_t i32_in, i32_out;
  uint32_t u32_in, u32_out;
  int64_t i64_in, i64_out;
  uint64_t u64_in, u64_out;
  bool b_in, b_out;
  int64_t e_in, e_out; /* the enumeration Level: 1 low, 2 medium, 3 high */
  char label[256];
  int32_t label_length;
  uint8_t blob[256];
  size_t blob_bytes;
  int32_t blob_size, blob_sum;
} Feedthrough3;

/* value references: inputs 1..12, their outputs 101..112, the parameters and theirs from 200 */
#define F(field) .offset = offsetof(Feedthrough3, field)
#define PAIR(k, T, type_, kind_, in_field, out_field)                                  \
  {.vr = k, .name = #T "_in", .type = type_, .kind = kind_, F(in_field)}, {            \
    .vr = 100 + k, .name = #T "_out", .type = type_, .kind = kCalculated, F(out_field) \
  }
static const Var kVars[] = {
    {.vr = 0, .name = "time", .type = kFloat64, .kind = kIndependent},
    PAIR(1, Float32, kFloat32, kInput, f32_in, f32_out),
    PAIR(2, Float64, kFloat64, kInput, f64_in, f64_out),
    PAIR(3, Int8, kInt8, kDiscreteInput, i8_in, i8_out),
    PAIR(4, UInt8, kUInt8, kDiscreteInput, u8_in, u8_out),
    PAIR(5, Int16, kInt16, kDiscreteInput, i16_in, i16_out),
    PAIR(6, UInt16, kUInt16, kDiscreteInput, u16_in, u16_out),
    PAIR(7, Int32, kInt32, kDiscreteInput, i32_in, i32_out),
    PAIR(8, UInt32, kUInt32, kDiscreteInput, u32_in, u32_out),
    PAIR(9, Int64, kInt64, kDiscreteInput, i64_in, i64_out),
    PAIR(10, UInt64, kUInt64, kDiscreteInput, u64_in, u64_out),
    PAIR(11, Boolean, kBoolean, kDiscreteInput, b_in, b_out),
    {.vr = 12,
     .name = "Enumeration_in",
     .type = kInt64,
     .kind = kDiscreteInput,
     F(e_in),
     .ranged = true,
     .min = 1,
     .max = 3},
    {.vr = 112, .name = "Enumeration_out", .type = kInt64, .kind = kCalculated, F(e_out)},
    {.vr = 200,
     .name = "label",
     .type = kString,
     .kind = kParameterFixed,
     F(label),
     .capacity = sizeof(((Feedthrough3*)0)->label)},
    {.vr = 201, .name = "label_length", .type = kInt32, .kind = kCalculated, F(label_length)},
    {.vr = 202,
     .name = "blob",
     .type = kBinary,
     .kind = kParameterFixed,
     F(blob),
     .capacity = sizeof(((Feedthrough3*)0)->blob),
     .size_offset = offsetof(Feedthrough3, blob_bytes)},
    {.vr = 203, .name = "blob_size", .type = kInt32, .kind = kCalculated, F(blob_size)},
    {.vr = 204, .name = "blob_sum", .type = kInt32, .kind = kCalculated, F(blob_sum)},
};
#undef PAIR
#undef F

static void start(Instance* in) {
  Feedthrough3* m = in->model;
  m->e_in = 1;
  strcpy(m->label, "vmsim");
  static const uint8_t blob[] = {0x01, 0x02, 0xff}; /* the description's start "0102ff" */
  memcpy(m->blob, blob, sizeof blob);
  m->blob_bytes = sizeof blob;
}

static void calculate(Instance* in) {
  Feedthrough3* m = in->model;
  m->f32_out = m->f32_in;
  m->f64_out = m->f64_in;
  m->i8_out = m->i8_in;
  m->u8_out = m->u8_in;
  m->i16_out = m->i16_in;
  m->u16_out = m->u16_in;
  m->i32_out = m->i32_in;
  m->u32_out = m->u32_in;
  m->i64_out = m->i64_in;
  m->u64_out = m->u64_in;
  m->b_out = m->b_in;
  m->e_out = m->e_in;
  m->label_length = (int32_t)strlen(m->label);
  m->blob_size = (int32_t)m->blob_bytes;
  int32_t sum = 0;
  for (size_t k = 0; k < m->blob_bytes; ++k) sum += m->blob[k];
  m->blob_sum = sum;
}

const ModelInfo kModel = {
    .token = "{vmsim-test-fmu-feedthrough-fmi3}",
    .vars = kVars,
    .n_vars = sizeof kVars / sizeof kVars[0],
    .model_size = sizeof(Feedthrough3),
    .co_simulation = true,
    .start = start,
    .calculate = calculate,
};
