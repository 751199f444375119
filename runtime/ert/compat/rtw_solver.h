/* vmsim clean-room compatibility header: the fixed-step solver bookkeeping (RTWSolverInfo and its
 * rtsi* accessor macros) that Embedded Coder's generated rt_ertODEUpdateContinuousStates() and
 * model_initialize() use.
 *
 * Written from the macro names that generated code calls and their documented meaning (a setter
 * stores a pointer or value, a getter reads it back; "rtsiSetT" writes the model's time through the
 * stored time pointer); no MathWorks file was copied. It is a superset covering the names seen in
 * code from R2014b on (docs/ert.md lists them); a name missing here shows up as an implicit
 * function declaration, which vmsim's model builds treat as an error. */
/* Also skipped when MathWorks' own rtw_solver.h came first (its guard RTW_SOLVER_H__). */
#if !defined(VMSIM_ERT_COMPAT_RTW_SOLVER_H) && !defined(RTW_SOLVER_H__)
#define VMSIM_ERT_COMPAT_RTW_SOLVER_H
#define RTW_SOLVER_H__

/* Angle brackets: the include path's first one (see rtw_continuous.h). */
#include <rtw_continuous.h>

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

/* The name simstruc.h (models with non-inlined S-functions) gives the same solver information. */
typedef RTWSolverInfo ssSolverInfo;

/* the model and the solver's own data */
#define rtsiSetRTModelPtr(S, rtm) ((S)->rtModelPtr = (void*)(rtm))
#define rtsiGetRTModelPtr(S) ((S)->rtModelPtr)
#define rtsiSetSolverData(S, sd) ((S)->solverData = (void*)(sd))
#define rtsiGetSolverData(S) ((S)->solverData)
#define rtsiSetSolverName(S, sn) ((S)->solverName = (sn))
#define rtsiGetSolverName(S) ((S)->solverName)
#define rtsiSetVariableStepSolver(S, vs) ((S)->isVariableStepSolver = (vs))
#define rtsiIsVariableStepSolver(S) ((S)->isVariableStepSolver)
#define rtsiSetSolverNeedsReset(S, sn) ((S)->solverNeedsReset = (sn))
#define rtsiGetSolverNeedsReset(S) ((S)->solverNeedsReset)
#define rtsiSetSolverMode(S, sm) ((S)->solverMode = (sm))
#define rtsiGetSolverMode(S) ((S)->solverMode)
#define rtsiSetSolverMaxOrder(S, mo) ((S)->solverMaxOrder = (mo))
#define rtsiGetSolverMaxOrder(S) ((S)->solverMaxOrder)

/* major/minor time step (through the model's own flag) */
#define rtsiSetSimTimeStepPtr(S, stp) ((S)->simTimeStepPtr = (stp))
#define rtsiSetSimTimeStep(S, st) (*((S)->simTimeStepPtr) = (st))
#define rtsiGetSimTimeStep(S) (*((S)->simTimeStepPtr))
#define rtsiIsMajorTimeStep(S) (rtsiGetSimTimeStep(S) == MAJOR_TIME_STEP)
#define rtsiIsMinorTimeStep(S) (rtsiGetSimTimeStep(S) == MINOR_TIME_STEP)
#define rtsiSetIsMinorTimeStepWithModeChange(S, mc) ((S)->isMinorTimeStepWithModeChange = (mc))
#define rtsiGetIsMinorTimeStepWithModeChange(S) ((S)->isMinorTimeStepWithModeChange)
#define rtsiIsModeUpdateTimeStep(S) (rtsiIsMajorTimeStep(S) || rtsiGetIsMinorTimeStepWithModeChange(S))
#define rtsiSetBlockStateForSolverChangedAtMajorStep(S, v) ((S)->blockStateForSolverChangedAtMajorStep = (v))
#define rtsiGetBlockStateForSolverChangedAtMajorStep(S) ((S)->blockStateForSolverChangedAtMajorStep)
#define rtsiSetContTimeOutputInconsistentWithStateAtMajorStep(S, v) \
  ((S)->contTimeOutputInconsistentWithStateAtMajorStep = (v))
#define rtsiGetContTimeOutputInconsistentWithStateAtMajorStep(S) \
  ((S)->contTimeOutputInconsistentWithStateAtMajorStep)

/* time and step size */
#define rtsiSetTPtr(S, tp) ((S)->tPtr = (tp))
#define rtsiSetT(S, t) ((*((S)->tPtr))[0] = (t))
#define rtsiGetT(S) ((*((S)->tPtr))[0])
#define rtsiSetSolverStopTime(S, st) ((S)->solverStopTime = (st))
#define rtsiGetSolverStopTime(S) ((S)->solverStopTime)
#define rtsiSetStepSizePtr(S, ssp) ((S)->stepSizePtr = (ssp))
#define rtsiSetStepSize(S, ss) (*((S)->stepSizePtr) = (ss))
#define rtsiGetStepSize(S) (*((S)->stepSizePtr))
#define rtsiSetMinStepSize(S, ss) ((S)->minStepSize = (ss))
#define rtsiGetMinStepSize(S) ((S)->minStepSize)
#define rtsiSetMaxStepSize(S, ss) ((S)->maxStepSize = (ss))
#define rtsiGetMaxStepSize(S) ((S)->maxStepSize)
#define rtsiSetFixedStepSize(S, ss) ((S)->fixedStepSize = (ss))
#define rtsiGetFixedStepSize(S) ((S)->fixedStepSize)

/* continuous states and their derivatives */
#define rtsiSetdXPtr(S, dxp) ((S)->dXPtr = (dxp))
#define rtsiSetdX(S, dx) (*((S)->dXPtr) = (dx))
#define rtsiGetdX(S) (*((S)->dXPtr))
#define rtsiSetContStatesPtr(S, cp) ((S)->contStatesPtr = (cp))
#define rtsiGetContStates(S) (*((S)->contStatesPtr))
#define rtsiSetNumContStatesPtr(S, cp) ((S)->numContStatesPtr = (cp))
#define rtsiGetNumContStates(S) (*((S)->numContStatesPtr))
#define rtsiSetContStateDisabledPtr(S, cdp) ((S)->contStateDisabledPtr = (cdp))
#define rtsiGetContStateDisabled(S) (*((S)->contStateDisabledPtr))
#define rtsiSetNumPeriodicContStatesPtr(S, pp) ((S)->numPeriodicContStatesPtr = (pp))
#define rtsiGetNumPeriodicContStates(S) (*((S)->numPeriodicContStatesPtr))
#define rtsiSetPeriodicContStateIndicesPtr(S, pp) ((S)->periodicContStateIndicesPtr = (pp))
#define rtsiGetPeriodicContStateIndices(S) (*((S)->periodicContStateIndicesPtr))
#define rtsiSetPeriodicContStateRangesPtr(S, pp) ((S)->periodicContStateRangesPtr = (pp))
#define rtsiGetPeriodicContStateRanges(S) (*((S)->periodicContStateRangesPtr))

/* errors */
#define rtsiSetErrorStatusPtr(S, esp) ((S)->errStatusPtr = (esp))
#define rtsiSetErrorStatus(S, es) (*((S)->errStatusPtr) = (es))
#define rtsiGetErrorStatus(S) (*((S)->errStatusPtr))

/* implicit solvers (ode14x, ode1be) */
#define rtsiSetSolverExtrapolationOrder(S, eo) ((S)->solverExtrapolationOrder = (eo))
#define rtsiGetSolverExtrapolationOrder(S) ((S)->solverExtrapolationOrder)
#define rtsiSetSolverNumberNewtonIterations(S, nn) ((S)->solverNumberNewtonIterations = (nn))
#define rtsiGetSolverNumberNewtonIterations(S) ((S)->solverNumberNewtonIterations)
#define rtsiSetSolverComputingJacobian(S, v) ((S)->isComputingJacobian = (v))
#define rtsiIsSolverComputingJacobian(S) ((S)->isComputingJacobian)

/* mass matrices (named by newer code even when the model has none) */
#define rtsiSetSolverMassMatrixType(S, t) ((S)->massMatrixType = (t))
#define rtsiGetSolverMassMatrixType(S) ((S)->massMatrixType)
#define rtsiSetSolverMassMatrixNzMax(S, n) ((S)->massMatrixNzMax = (n))
#define rtsiGetSolverMassMatrixNzMax(S) ((S)->massMatrixNzMax)
#define rtsiSetSolverMassMatrixIr(S, ir) ((S)->massMatrixIr = (ir))
#define rtsiGetSolverMassMatrixIr(S) ((S)->massMatrixIr)
#define rtsiSetSolverMassMatrixJc(S, jc) ((S)->massMatrixJc = (jc))
#define rtsiGetSolverMassMatrixJc(S) ((S)->massMatrixJc)
#define rtsiSetSolverMassMatrixPr(S, pr) ((S)->massMatrixPr = (pr))
#define rtsiGetSolverMassMatrixPr(S) ((S)->massMatrixPr)

#endif /* !VMSIM_ERT_COMPAT_RTW_SOLVER_H && !RTW_SOLVER_H__ */
