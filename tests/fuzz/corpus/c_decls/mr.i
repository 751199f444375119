# 0 "tests/ert/fixtures/mr/mr.c"
# 1 "tests/ert/fixtures/mr/mr.c"

# 1 "tests/ert/fixtures/mr/mr.h" 1
# 10 "tests/ert/fixtures/mr/mr.h"
# 1 "tests/ert/fixtures/mr/mr_types.h" 1




typedef struct tag_RTM RT_MODEL;
# 11 "tests/ert/fixtures/mr/mr.h" 2
# 1 "tests/ert/fixtures/shared/rt_nonfinite.h" 1





# 7 "tests/ert/fixtures/shared/rt_nonfinite.h" 2
# 1 "runtime/ert/compat/rtwtypes.h" 1
# 17 "runtime/ert/compat/rtwtypes.h"
# 18 "runtime/ert/compat/rtwtypes.h" 2
# 19 "runtime/ert/compat/rtwtypes.h" 2


# 22 "runtime/ert/compat/rtwtypes.h" 2



# 24 "runtime/ert/compat/rtwtypes.h"
typedef int8_t int8_T;
typedef uint8_t uint8_T;
typedef int16_t int16_T;
typedef uint16_t uint16_T;
typedef int32_t int32_T;
typedef uint32_t uint32_T;
typedef int64_t int64_T;
typedef uint64_t uint64_T;
typedef float real32_T;
typedef double real64_T;

typedef double real_T;
typedef double time_T;
typedef unsigned char boolean_T;
typedef int int_T;
typedef unsigned int uint_T;
typedef unsigned long ulong_T;
typedef unsigned long long ulonglong_T;
typedef char char_T;
typedef unsigned char uchar_T;
typedef char_T byte_T;
typedef void* pointer_T;

typedef struct {
  real32_T re, im;
} creal32_T;
typedef struct {
  real64_T re, im;
} creal64_T;
typedef struct {
  real_T re, im;
} creal_T;
# 8 "tests/ert/fixtures/shared/rt_nonfinite.h" 2

extern real_T rtInf;
extern real_T rtMinusInf;
extern real_T rtNaN;
extern real32_T rtInfF;
extern real32_T rtMinusInfF;
extern real32_T rtNaNF;
extern void rt_InitInfAndNaN(size_t realSize);
extern boolean_T rtIsInf(real_T value);
extern boolean_T rtIsNaN(real_T value);
# 12 "tests/ert/fixtures/mr/mr.h" 2
# 1 "runtime/ert/compat/rtwtypes.h" 1
# 13 "tests/ert/fixtures/mr/mr.h" 2
# 28 "tests/ert/fixtures/mr/mr.h"
typedef struct {
  real_T Integrator_DSTATE;
  real_T RateTransition_Buf;
  real_T Counter_DSTATE;
} DW;


typedef struct {
  real_T Rate;
} ExtU;


typedef struct {
  real_T Integral;
  real_T SlowIntegral;
  int32_T SlowHits;
  boolean_T SlowTick;
} ExtY;


struct tag_RTM {
  const char_T* volatile errorStatus;
  struct {
    struct {
      uint32_T TID[2];
    } TaskCounters;
  } Timing;
};

extern DW rtDW;
extern ExtU rtU;
extern ExtY rtY;

extern void mr_initialize(void);
extern void mr_step0(void);
extern void mr_step1(void);
extern void mr_step(int_T tid);
extern void mr_terminate(void);

extern RT_MODEL* const rtM;
# 3 "tests/ert/fixtures/mr/mr.c" 2

DW rtDW;
ExtU rtU;
ExtY rtY;
static RT_MODEL rtM_;
RT_MODEL* const rtM = &rtM_;


static void rate_monotonic_scheduler(void) {
  (rtM->Timing.TaskCounters.TID[1])++;
  if ((rtM->Timing.TaskCounters.TID[1]) > 9) {
    rtM->Timing.TaskCounters.TID[1] = 0;
  }
}


void mr_step0(void) {

  rtY.Integral = rtDW.Integrator_DSTATE;


  if (((rtM)->Timing.TaskCounters.TID[(1)] == 0)) {
    rtDW.RateTransition_Buf = rtDW.Integrator_DSTATE;
  }


  rtDW.Integrator_DSTATE += 0.0005 * rtU.Rate;

  rate_monotonic_scheduler();
}


void mr_step1(void) {

  rtY.SlowIntegral = rtDW.RateTransition_Buf;


  rtDW.Counter_DSTATE += 1.0;
  rtY.SlowHits = (int32_T)rtDW.Counter_DSTATE;
  rtY.SlowTick = (boolean_T)(!rtY.SlowTick);
}


void mr_initialize(void) {
  rt_InitInfAndNaN(sizeof(real_T));
  rtDW.Integrator_DSTATE = 0.0;
  rtDW.RateTransition_Buf = 0.0;
  rtDW.Counter_DSTATE = 0.0;
  rtM->Timing.TaskCounters.TID[1] = 0;
}


void mr_terminate(void) {
}



void mr_step(int_T tid) {
  switch (tid) {
    case 0:
      mr_step0();
      break;
    case 1:
      mr_step1();
      break;
    default:
      break;
  }
}
