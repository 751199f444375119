# 0 "tests/ert/fixtures/msd/msd.c"
# 1 "tests/ert/fixtures/msd/msd.c"



# 1 "tests/ert/fixtures/msd/msd.h" 1
# 11 "tests/ert/fixtures/msd/msd.h"
# 12 "tests/ert/fixtures/msd/msd.h" 2
# 1 "tests/ert/fixtures/msd/msd_types.h" 1






# 6 "tests/ert/fixtures/msd/msd_types.h"
typedef struct P_ P;
typedef struct tag_RTM RT_MODEL;
# 13 "tests/ert/fixtures/msd/msd.h" 2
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
# 14 "tests/ert/fixtures/msd/msd.h" 2
# 1 "runtime/ert/compat/rtw_continuous.h" 1
# 18 "runtime/ert/compat/rtw_continuous.h"
# 1 "runtime/ert/compat/rtwtypes.h" 1
# 19 "runtime/ert/compat/rtw_continuous.h" 2


typedef enum { MINOR_TIME_STEP, MAJOR_TIME_STEP } SimTimeStep;


typedef enum { SOLVER_MODE_AUTO, SOLVER_MODE_SINGLETASKING, SOLVER_MODE_MULTITASKING } SolverMode;


typedef enum { SS_MATRIX_NONE, SS_MATRIX_CONSTANT, SS_MATRIX_TIMEDEP, SS_MATRIX_STATEDEP } ssMatrixType;


typedef struct RTWRTModelMethodsInfo_tag {
  void* rtModelPtr;
} RTWRTModelMethodsInfo;
# 15 "tests/ert/fixtures/msd/msd.h" 2
# 1 "runtime/ert/compat/rtw_solver.h" 1
# 16 "runtime/ert/compat/rtw_solver.h"
# 1 "runtime/ert/compat/rtw_continuous.h" 1
# 17 "runtime/ert/compat/rtw_solver.h" 2

typedef struct RTWSolverInfo_tag {
  void* rtModelPtr;
  SimTimeStep* simTimeStepPtr;
  void* solverData;
  const char_T* solverName;
  boolean_T isVariableStepSolver;
  boolean_T solverNeedsReset;
  boolean_T isMinorTimeStepWithModeChange;
  boolean_T blockStateForSolverChangedAtMajorStep;
  boolean_T contTimeOutputInconsistentWithStateAtMajorStep;
  boolean_T isComputingJacobian;
  SolverMode solverMode;
  time_T solverStopTime;
  time_T* stepSizePtr;
  time_T minStepSize;
  time_T maxStepSize;
  time_T fixedStepSize;
  int_T solverExtrapolationOrder;
  int_T solverNumberNewtonIterations;
  int_T solverMaxOrder;
  time_T** tPtr;
  real_T** dXPtr;
  real_T** contStatesPtr;
  int_T* numContStatesPtr;
  boolean_T** contStateDisabledPtr;
  int_T* numPeriodicContStatesPtr;
  int_T** periodicContStateIndicesPtr;
  real_T** periodicContStateRangesPtr;
  const char_T** errStatusPtr;
  ssMatrixType massMatrixType;
  int_T massMatrixNzMax;
  int_T* massMatrixIr;
  int_T* massMatrixJc;
  real_T* massMatrixPr;
} RTWSolverInfo;


typedef RTWSolverInfo ssSolverInfo;
# 16 "tests/ert/fixtures/msd/msd.h" 2
# 1 "runtime/ert/compat/rtwtypes.h" 1
# 17 "tests/ert/fixtures/msd/msd.h" 2
# 36 "tests/ert/fixtures/msd/msd.h"
typedef struct {
  real_T Accel;
} DW;


typedef struct {
  real_T Position_CSTATE;
  real_T Velocity_CSTATE;
} X;


typedef struct {
  real_T Position_CSTATE;
  real_T Velocity_CSTATE;
} XDot;


typedef struct {
  boolean_T Position_CSTATE;
  boolean_T Velocity_CSTATE;
} XDis;



typedef struct {
  real_T* y;
  real_T* f[4];
} ODE4_IntgData;



typedef struct {
  real_T Force;
} ExtU;


typedef struct {
  real_T Position;
  real_T Velocity;
  real_T Acceleration;
} ExtY;


struct P_ {
  real_T m;
  real_T k;
  real_T c;
  real_T x0;
  real_T v0;
};


struct tag_RTM {
  const char_T* errorStatus;
  RTWSolverInfo solverInfo;
  X* contStates;
  int_T* periodicContStateIndices;
  real_T* periodicContStateRanges;
  real_T* derivs;
  boolean_T* contStateDisabled;
  boolean_T zCCacheNeedsReset;
  boolean_T derivCacheNeedsReset;
  boolean_T CTOutputIncnstWithState;
  real_T odeY[2];
  real_T odeF[4][2];
  ODE4_IntgData intgData;
  struct {
    int_T numContStates;
    int_T numPeriodicContStates;
    int_T numSampTimes;
  } Sizes;
  struct {
    uint32_T clockTick0;
    time_T stepSize0;
    uint32_T clockTick1;
    SimTimeStep simTimeStep;
    boolean_T stopRequestedFlag;
    time_T* t;
    time_T tArray[2];
  } Timing;
};

extern P rtP;
extern X rtX;
extern DW rtDW;
extern ExtU rtU;
extern ExtY rtY;

extern void msd_initialize(void);
extern void msd_output(void);
extern void msd_update(void);
extern void msd_step(void);
extern void msd_terminate(void);

extern RT_MODEL* const rtM;
# 5 "tests/ert/fixtures/msd/msd.c" 2
# 1 "tests/ert/fixtures/msd/msd_private.h" 1



# 1 "runtime/ert/compat/rtwtypes.h" 1
# 5 "tests/ert/fixtures/msd/msd_private.h" 2
# 16 "tests/ert/fixtures/msd/msd_private.h"
extern void msd_derivatives(void);
# 6 "tests/ert/fixtures/msd/msd.c" 2

X rtX;
XDis rtXDis;
DW rtDW;
ExtU rtU;
ExtY rtY;
static RT_MODEL rtM_;
RT_MODEL* const rtM = &rtM_;


static void rt_ertODEUpdateContinuousStates(RTWSolverInfo* si) {
  time_T t = ((*((si)->tPtr))[0]);
  time_T tnew = ((si)->solverStopTime);
  time_T h = (*((si)->stepSizePtr));
  real_T* x = (*((si)->contStatesPtr));
  ODE4_IntgData* id = (ODE4_IntgData*)((si)->solverData);
  real_T* y = id->y;
  real_T* f0 = id->f[0];
  real_T* f1 = id->f[1];
  real_T* f2 = id->f[2];
  real_T* f3 = id->f[3];
  real_T temp;
  int_T i;
  int_T nXc = 2;
  (*((si)->simTimeStepPtr) = (MINOR_TIME_STEP));


  (void)memcpy(y, x, (uint_T)nXc * sizeof(real_T));



  (*((si)->dXPtr) = (f0));
  msd_derivatives();


  temp = 0.5 * h;
  for (i = 0; i < nXc; i++) {
    x[i] = y[i] + (temp * f0[i]);
  }

  ((*((si)->tPtr))[0] = (t + temp));
  (*((si)->dXPtr) = (f1));
  msd_output();
  msd_derivatives();


  for (i = 0; i < nXc; i++) {
    x[i] = y[i] + (temp * f1[i]);
  }

  (*((si)->dXPtr) = (f2));
  msd_output();
  msd_derivatives();


  for (i = 0; i < nXc; i++) {
    x[i] = y[i] + (h * f2[i]);
  }

  ((*((si)->tPtr))[0] = (tnew));
  (*((si)->dXPtr) = (f3));
  msd_output();
  msd_derivatives();



  temp = h / 6.0;
  for (i = 0; i < nXc; i++) {
    x[i] = y[i] + temp * (f0[i] + 2.0 * f1[i] + 2.0 * f2[i] + f3[i]);
  }

  (*((si)->simTimeStepPtr) = (MAJOR_TIME_STEP));
}


void msd_output(void) {
  if ((((rtM)->Timing.simTimeStep) == MAJOR_TIME_STEP)) {

    ((&rtM->solverInfo)->solverStopTime = (((rtM->Timing.clockTick0 + 1) * rtM->Timing.stepSize0)));
  }


  if ((((rtM)->Timing.simTimeStep) == MINOR_TIME_STEP)) {
    rtM->Timing.t[0] = ((*((&rtM->solverInfo)->tPtr))[0]);
  }


  rtY.Position = rtX.Position_CSTATE;


  rtY.Velocity = rtX.Velocity_CSTATE;


  rtDW.Accel = ((rtU.Force - rtP.c * rtX.Velocity_CSTATE) - rtP.k * rtX.Position_CSTATE) / rtP.m;


  rtY.Acceleration = rtDW.Accel;
}


void msd_update(void) {
  if ((((rtM)->Timing.simTimeStep) == MAJOR_TIME_STEP)) {
    rt_ertODEUpdateContinuousStates(&rtM->solverInfo);
  }


  ++rtM->Timing.clockTick0;
  rtM->Timing.t[0] = ((&rtM->solverInfo)->solverStopTime);


  rtM->Timing.clockTick1++;
}


void msd_derivatives(void) {
  XDot* _rtXdot;
  _rtXdot = ((XDot*)rtM->derivs);


  _rtXdot->Position_CSTATE = rtX.Velocity_CSTATE;


  _rtXdot->Velocity_CSTATE = rtDW.Accel;
}


void msd_initialize(void) {



  rt_InitInfAndNaN(sizeof(real_T));

  {

    ((&rtM->solverInfo)->simTimeStepPtr = (&rtM->Timing.simTimeStep));
    ((&rtM->solverInfo)->tPtr = (&((rtM)->Timing.t)));
    ((&rtM->solverInfo)->stepSizePtr = (&rtM->Timing.stepSize0));
    ((&rtM->solverInfo)->dXPtr = (&rtM->derivs));
    ((&rtM->solverInfo)->contStatesPtr = ((real_T**)&rtM->contStates));
    ((&rtM->solverInfo)->numContStatesPtr = (&rtM->Sizes.numContStates));
    ((&rtM->solverInfo)->numPeriodicContStatesPtr = (&rtM->Sizes.numPeriodicContStates));
    ((&rtM->solverInfo)->periodicContStateIndicesPtr = (&rtM->periodicContStateIndices));
    ((&rtM->solverInfo)->periodicContStateRangesPtr = (&rtM->periodicContStateRanges));
    ((&rtM->solverInfo)->contStateDisabledPtr = ((boolean_T**)&rtM->contStateDisabled));
    ((&rtM->solverInfo)->errStatusPtr = ((&((rtM)->errorStatus))));
    ((&rtM->solverInfo)->rtModelPtr = (void*)(rtM));
  }

  (*((&rtM->solverInfo)->simTimeStepPtr) = (MAJOR_TIME_STEP));
  ((&rtM->solverInfo)->isMinorTimeStepWithModeChange = (
# 155 "tests/ert/fixtures/msd/msd.c" 3 4
 0
# 155 "tests/ert/fixtures/msd/msd.c"
 ));
  rtM->intgData.y = rtM->odeY;
  rtM->intgData.f[0] = rtM->odeF[0];
  rtM->intgData.f[1] = rtM->odeF[1];
  rtM->intgData.f[2] = rtM->odeF[2];
  rtM->intgData.f[3] = rtM->odeF[3];
  rtM->contStates = ((X*)&rtX);
  rtM->contStateDisabled = ((boolean_T*)&rtXDis);
  rtM->Sizes.numContStates = 2;
  rtM->Sizes.numPeriodicContStates = 0;
  ((&rtM->solverInfo)->solverData = (void*)((void*)&rtM->intgData));
  ((&rtM->solverInfo)->solverName = ("ode4"));
  ((rtM)->Timing.t = (&rtM->Timing.tArray[0]));
  rtM->Timing.stepSize0 = 0.001;


  rtX.Position_CSTATE = rtP.x0;
  rtX.Velocity_CSTATE = rtP.v0;
}


void msd_terminate(void) {
}



void msd_step(void) {
  msd_output();
  msd_update();
}
