/* vmsim clean-room compatibility header for Embedded Coder code with continuous states.
 *
 * Generated model.h files include rtw_continuous.h and rtw_solver.h when the model has continuous
 * states, but Embedded Coder does not generate them: they ship with MATLAB. This header is written
 * from the documented and generated-code-visible names only (docs/ert.md, "Compatibility
 * headers"); no MathWorks file was copied. The types' layouts are private to the rtsi* macros of
 * rtw_solver.h, so any layout works as long as model code uses the macros. */
/* Also skipped when MathWorks' own rtw_continuous.h came first (its guard RTW_CONTINUOUS_H__), as in a
 * folder packaged with its MathWorks headers. */
#if !defined(VMSIM_ERT_COMPAT_RTW_CONTINUOUS_H) && !defined(RTW_CONTINUOUS_H__)
#define VMSIM_ERT_COMPAT_RTW_CONTINUOUS_H
#define RTW_CONTINUOUS_H__

/* Angle brackets: the include path's first rtwtypes.h, i.e. the model folder's own when it has one
 * (the folder comes before this one). With quotes the compiler would take the fallback next to
 * this file first, and the model's own definitions (int64_T as long long, creal_T ...) would then
 * meet different ones. */
#include <rtwtypes.h>

/* Whether the solver is at a major step (states accepted) or evaluating a stage (minor step). */
typedef enum { MINOR_TIME_STEP, MAJOR_TIME_STEP } SimTimeStep;

/* Single- or multitasking execution of a multi-rate model. */
typedef enum { SOLVER_MODE_AUTO, SOLVER_MODE_SINGLETASKING, SOLVER_MODE_MULTITASKING } SolverMode;

/* Mass-matrix kinds (only named by Simscape-style code; vmsim models have none). */
typedef enum { SS_MATRIX_NONE, SS_MATRIX_CONSTANT, SS_MATRIX_TIMEDEP, SS_MATRIX_STATEDEP } ssMatrixType;

/* Opaque in generated ERT code (older GRT code keeps a pointer to it). */
typedef struct RTWRTModelMethodsInfo_tag {
  void* rtModelPtr;
} RTWRTModelMethodsInfo;

#endif /* !VMSIM_ERT_COMPAT_RTW_CONTINUOUS_H && !RTW_CONTINUOUS_H__ */
