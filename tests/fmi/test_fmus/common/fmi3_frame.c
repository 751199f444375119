/* The FMI 3.0 functions of a test FMU over its kModel (test_fmu.h). An FMI 3.0 FMU exports every
 * function of the API whatever interfaces it offers (the list of runtime/fmi/abi/fmi3.h); what a test FMU
 * does not offer (Scheduled Execution, clocks, FMU state, derivatives, configuration mode, event mode in
 * Co-Simulation) is a stub that logs and returns fmi3Error. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "runtime/fmi/abi/fmi3.h"
#include "test_fmu.h"

/* The standard's signatures (runtime/fmi/abi/fmi3.h), exported: each definition below must match. */
#define DECLARE(ret, name, args) TEST_FMU_EXPORT ret name args;
VMSIM_FMI3_FUNCTIONS(DECLARE)
#undef DECLARE

typedef struct {
  Instance in;
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback log;
} Fmu3;

static const unsigned kAnyMode = ~0u;

static void log_fmi3(Instance* in, Status s, const char* category, const char* message) {
  const Fmu3* f = (const Fmu3*)in;
  if (f->log) f->log(f->env, (fmi3Status)s, category, message);
}

static fmi3Status stub(fmi3Instance i, const char* function, const char* why) {
  if (!i) return fmi3Error;
  return (fmi3Status)fmu_error(i, "%s: not supported (%s)", function, why);
}

/* a Model Exchange function on a Model Exchange instance */
static bool me(fmi3Instance i, unsigned modes, const char* function) {
  if (!fmu_allowed(i, modes, function)) return false;
  if (((Instance*)i)->model_exchange) return true;
  fmu_error(i, "%s: a Model Exchange function on a Co-Simulation instance", function);
  return false;
}

static bool sized(Instance* in, size_t n, size_t want, const void* array, const char* function) {
  if (n != want) {
    fmu_error(in, "%s: %zu values, this FMU has %zu", function, n, want);
    return false;
  }
  if (n > 0 && !array) {
    fmu_error(in, "%s: a NULL array", function);
    return false;
  }
  return true;
}

static fmi3Instance instantiate(fmi3String name, fmi3String token, fmi3String resourcePath,
                                bool model_exchange, fmi3Boolean loggingOn, fmi3InstanceEnvironment env,
                                fmi3LogMessageCallback log, const char* refusal) {
  const char* function = model_exchange ? "fmi3InstantiateModelExchange" : "fmi3InstantiateCoSimulation";
  char msg[512] = "";
  if (refusal)
    snprintf(msg, sizeof msg, "%s: %s", function, refusal);
  else if (!name || !*name)
    snprintf(msg, sizeof msg, "%s: no instance name", function);
  else if (!token || strcmp(token, kModel.token) != 0)
    snprintf(msg, sizeof msg, "%s: the instantiation token '%s' is not this FMU's ('%s')", function,
             token ? token : "(null)", kModel.token);
  else if (model_exchange ? !kModel.model_exchange : !kModel.co_simulation)
    snprintf(msg, sizeof msg, "%s: this FMU has no %s interface", function,
             model_exchange ? "Model Exchange" : "Co-Simulation");
  Fmu3* f = NULL;
  void* model = NULL;
  if (!msg[0]) {
    f = calloc(1, sizeof *f);
    model = f ? calloc(1, kModel.model_size ? kModel.model_size : 1) : NULL;
    if (!model) snprintf(msg, sizeof msg, "%s: out of memory", function);
  }
  if (msg[0]) {
    if (log) log(env, fmi3Error, "logStatusError", msg);
    free(f);
    return NULL;
  }
  f->env = env;
  f->log = log;
  Instance* in = &f->in;
  snprintf(in->name, sizeof in->name, "%s", name);
  in->fmi = 3;
  in->model_exchange = model_exchange;
  in->logging = loggingOn;
  in->log = log_fmi3;
  in->host = f;
  in->model = model;
  fmu_resources_from_path(in, resourcePath);
  if (!fmu_start(in)) { /* the model logged why */
    free(model);
    free(f);
    return NULL;
  }
  return f;
}

const char* fmi3GetVersion(void) { return "3.0"; }

fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
  (void)nCategories, (void)categories; /* every category: the test FMUs log little */
  if (!fmu_allowed(i, kAnyMode, "fmi3SetDebugLogging")) return fmi3Error;
  ((Instance*)i)->logging = loggingOn;
  return fmi3OK;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
  (void)visible;
  return instantiate(instanceName, instantiationToken, resourcePath, true, loggingOn, instanceEnvironment,
                     logMessage, NULL);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
  (void)visible, (void)earlyReturnAllowed, (void)requiredIntermediateVariables, (void)intermediateUpdate;
  /* hasEventMode and providesIntermediateUpdate are false: an importer must ask for neither */
  const char* refusal = eventModeUsed ? "eventModeUsed, but hasEventMode is false"
                        : nRequiredIntermediateVariables > 0
                            ? "intermediate variables, but providesIntermediateUpdate is false"
                            : NULL;
  return instantiate(instanceName, instantiationToken, resourcePath, false, loggingOn, instanceEnvironment,
                     logMessage, refusal);
}

fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage,
    fmi3ClockUpdateCallback clockUpdate, fmi3LockPreemptionCallback lockPreemption,
    fmi3UnlockPreemptionCallback unlockPreemption) {
  (void)instanceName, (void)instantiationToken, (void)resourcePath, (void)visible, (void)loggingOn;
  (void)clockUpdate, (void)lockPreemption, (void)unlockPreemption;
  if (logMessage)
    logMessage(instanceEnvironment, fmi3Error, "logStatusError",
               "fmi3InstantiateScheduledExecution: this FMU has no Scheduled Execution interface");
  return NULL;
}

void fmi3FreeInstance(fmi3Instance i) {
  if (!i) return;
  free(((Instance*)i)->model);
  free(i);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined,
                                       fmi3Float64 stopTime) {
  (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
  if (!fmu_allowed(i, kInstantiated, "fmi3EnterInitializationMode")) return fmi3Error;
  Instance* in = i;
  in->start_time = in->time = startTime;
  in->mode = kInitializationMode;
  return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance i) {
  if (!fmu_allowed(i, kInitializationMode, "fmi3ExitInitializationMode")) return fmi3Error;
  Instance* in = i;
  fmu_calculate(in); /* the initial equations, with the parameters as set now */
  in->mode = in->model_exchange ? kEventMode : kStepMode;
  return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance i) {
  if (!me(i, kContinuousTimeMode, "fmi3EnterEventMode")) return fmi3Error;
  ((Instance*)i)->mode = kEventMode;
  return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance i) {
  if (!fmu_allowed(i, kInitializationMode | kEventMode | kContinuousTimeMode | kStepMode, "fmi3Terminate"))
    return fmi3Error;
  ((Instance*)i)->mode = kTerminated;
  return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance i) {
  if (!fmu_allowed(i, kAnyMode, "fmi3Reset")) return fmi3Error;
  return fmu_start(i) ? fmi3OK : fmi3Error;
}

/* Scalars only: nValues is nValueReferences. */
static bool scalars(fmi3Instance i, size_t n, size_t n_values, const char* function) {
  if (!i) return false;
  if (n == n_values) return true;
  fmu_error(i, "%s: %zu values for %zu value references (this FMU has no arrays)", function, n_values, n);
  return false;
}

#define GETSET(T, VT)                                                                                    \
  fmi3Status fmi3Get##T(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3##T values[],       \
                        size_t nValues) {                                                                \
    if (!scalars(i, n, nValues, "fmi3Get" #T)) return fmi3Error;                                         \
    return (fmi3Status)fmu_get(i, vr, n, VT, values, "fmi3Get" #T);                                      \
  }                                                                                                      \
  fmi3Status fmi3Set##T(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3##T values[], \
                        size_t nValues) {                                                                \
    if (!scalars(i, n, nValues, "fmi3Set" #T)) return fmi3Error;                                         \
    return (fmi3Status)fmu_set(i, vr, n, VT, values, "fmi3Set" #T);                                      \
  }
GETSET(Float32, kFloat32)
GETSET(Float64, kFloat64)
GETSET(Int8, kInt8)
GETSET(UInt8, kUInt8)
GETSET(Int16, kInt16)
GETSET(UInt16, kUInt16)
GETSET(Int32, kInt32)
GETSET(UInt32, kUInt32)
GETSET(Int64, kInt64)
GETSET(UInt64, kUInt64)
GETSET(Boolean, kBoolean)
GETSET(String, kString)
#undef GETSET

fmi3Status fmi3GetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t n, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues) {
  if (!scalars(i, n, nValues, "fmi3GetBinary")) return fmi3Error;
  return (fmi3Status)fmu_get_binary(i, vr, n, valueSizes, values);
}

fmi3Status fmi3SetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues) {
  if (!scalars(i, n, nValues, "fmi3SetBinary")) return fmi3Error;
  return (fmi3Status)fmu_set_binary(i, vr, n, valueSizes, values);
}

fmi3Status fmi3GetClock(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Clock values[]) {
  (void)vr, (void)n, (void)values;
  return stub(i, "fmi3GetClock", "this FMU has no clocks");
}
fmi3Status fmi3SetClock(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Clock values[]) {
  (void)vr, (void)n, (void)values;
  return stub(i, "fmi3SetClock", "this FMU has no clocks");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance i, fmi3ValueReference vr, size_t* n) {
  (void)vr, (void)n;
  return stub(i, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies is false");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance i, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[], size_t nDependencies) {
  (void)dependent, (void)elementIndicesOfDependent, (void)independents, (void)elementIndicesOfIndependents;
  (void)dependencyKinds, (void)nDependencies;
  return stub(i, "fmi3GetVariableDependencies", "providesPerElementDependencies is false");
}

fmi3Status fmi3GetFMUState(fmi3Instance i, fmi3FMUState* s) {
  (void)s;
  return stub(i, "fmi3GetFMUState", "canGetAndSetFMUState is false");
}
fmi3Status fmi3SetFMUState(fmi3Instance i, fmi3FMUState s) {
  (void)s;
  return stub(i, "fmi3SetFMUState", "canGetAndSetFMUState is false");
}
fmi3Status fmi3FreeFMUState(fmi3Instance i, fmi3FMUState* s) {
  (void)s;
  return stub(i, "fmi3FreeFMUState", "canGetAndSetFMUState is false");
}
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance i, fmi3FMUState s, size_t* size) {
  (void)s, (void)size;
  return stub(i, "fmi3SerializedFMUStateSize", "canSerializeFMUState is false");
}
fmi3Status fmi3SerializeFMUState(fmi3Instance i, fmi3FMUState s, fmi3Byte bytes[], size_t size) {
  (void)s, (void)bytes, (void)size;
  return stub(i, "fmi3SerializeFMUState", "canSerializeFMUState is false");
}
fmi3Status fmi3DeserializeFMUState(fmi3Instance i, const fmi3Byte bytes[], size_t size, fmi3FMUState* s) {
  (void)bytes, (void)size, (void)s;
  return stub(i, "fmi3DeserializeFMUState", "canSerializeFMUState is false");
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance i, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity) {
  (void)unknowns, (void)nUnknowns, (void)knowns, (void)nKnowns, (void)seed, (void)nSeed, (void)sensitivity;
  (void)nSensitivity;
  return stub(i, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance i, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns,
                                    const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                    size_t nSensitivity) {
  (void)unknowns, (void)nUnknowns, (void)knowns, (void)nKnowns, (void)seed, (void)nSeed, (void)sensitivity;
  (void)nSensitivity;
  return stub(i, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance i) {
  return stub(i, "fmi3EnterConfigurationMode", "this FMU has no structural parameters");
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance i) {
  return stub(i, "fmi3ExitConfigurationMode", "this FMU has no structural parameters");
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[]) {
  (void)vr, (void)n, (void)intervals, (void)qualifiers;
  return stub(i, "fmi3GetIntervalDecimal", "this FMU has no clocks");
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[]) {
  (void)vr, (void)n, (void)counters, (void)resolutions, (void)qualifiers;
  return stub(i, "fmi3GetIntervalFraction", "this FMU has no clocks");
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                               fmi3Float64 shifts[]) {
  (void)vr, (void)n, (void)shifts;
  return stub(i, "fmi3GetShiftDecimal", "this FMU has no clocks");
}
fmi3Status fmi3GetShiftFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[]) {
  (void)vr, (void)n, (void)counters, (void)resolutions;
  return stub(i, "fmi3GetShiftFraction", "this FMU has no clocks");
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                                  const fmi3Float64 intervals[]) {
  (void)vr, (void)n, (void)intervals;
  return stub(i, "fmi3SetIntervalDecimal", "this FMU has no clocks");
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]) {
  (void)vr, (void)n, (void)counters, (void)resolutions;
  return stub(i, "fmi3SetIntervalFraction", "this FMU has no clocks");
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                               const fmi3Float64 shifts[]) {
  (void)vr, (void)n, (void)shifts;
  return stub(i, "fmi3SetShiftDecimal", "this FMU has no clocks");
}
fmi3Status fmi3SetShiftFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]) {
  (void)vr, (void)n, (void)counters, (void)resolutions;
  return stub(i, "fmi3SetShiftFraction", "this FMU has no clocks");
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance i) {
  return stub(i, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates is false");
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance i, fmi3Boolean* discreteStatesNeedUpdate,
                                    fmi3Boolean* terminateSimulation,
                                    fmi3Boolean* nominalsOfContinuousStatesChanged,
                                    fmi3Boolean* valuesOfContinuousStatesChanged,
                                    fmi3Boolean* nextEventTimeDefined, fmi3Float64* nextEventTime) {
  if (!me(i, kEventMode, "fmi3UpdateDiscreteStates")) return fmi3Error;
  if (!discreteStatesNeedUpdate || !terminateSimulation || !nominalsOfContinuousStatesChanged ||
      !valuesOfContinuousStatesChanged || !nextEventTimeDefined || !nextEventTime)
    return (fmi3Status)fmu_error(i, "fmi3UpdateDiscreteStates: a NULL argument");
  Instance* in = i;
  EventUpdate u = {0};
  fmu_calculate(in);
  if (kModel.event) kModel.event(in, &u);
  *discreteStatesNeedUpdate = false; /* one update reaches the new discrete states */
  *terminateSimulation = u.terminate;
  *nominalsOfContinuousStatesChanged = false;
  *valuesOfContinuousStatesChanged = u.values_changed;
  *nextEventTimeDefined = u.next_event_defined;
  *nextEventTime = u.next_event_defined ? u.next_event_time : 0.0;
  return fmi3OK;
}

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance i) {
  if (!me(i, kEventMode, "fmi3EnterContinuousTimeMode")) return fmi3Error;
  ((Instance*)i)->mode = kContinuousTimeMode;
  return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance i, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean* enterEventMode, fmi3Boolean* terminateSimulation) {
  (void)noSetFMUStatePriorToCurrentPoint;
  if (!me(i, kContinuousTimeMode, "fmi3CompletedIntegratorStep")) return fmi3Error;
  if (!enterEventMode || !terminateSimulation)
    return (fmi3Status)fmu_error(i, "fmi3CompletedIntegratorStep: a NULL argument");
  *enterEventMode = false; /* no step events: every event is a state or time event */
  *terminateSimulation = false;
  return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance i, fmi3Float64 time) {
  if (!me(i, kEventMode | kContinuousTimeMode, "fmi3SetTime")) return fmi3Error;
  if (!isfinite(time)) return (fmi3Status)fmu_error(i, "fmi3SetTime: time %g", time);
  ((Instance*)i)->time = time;
  return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance i, const fmi3Float64 x[], size_t nx) {
  if (!me(i, kContinuousTimeMode, "fmi3SetContinuousStates")) return fmi3Error;
  if (!sized(i, nx, kModel.n_states, x, "fmi3SetContinuousStates")) return fmi3Error;
  if (nx > 0) kModel.set_states(i, x);
  return fmi3OK;
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance i, fmi3Float64 dx[], size_t nx) {
  if (!me(i, kAnyMode, "fmi3GetContinuousStateDerivatives")) return fmi3Error;
  if (!sized(i, nx, kModel.n_states, dx, "fmi3GetContinuousStateDerivatives")) return fmi3Error;
  fmu_calculate(i);
  if (nx > 0) kModel.get_derivatives(i, dx);
  return fmi3OK;
}

fmi3Status fmi3GetEventIndicators(fmi3Instance i, fmi3Float64 z[], size_t nz) {
  if (!me(i, kAnyMode, "fmi3GetEventIndicators")) return fmi3Error;
  if (!sized(i, nz, kModel.n_event_indicators, z, "fmi3GetEventIndicators")) return fmi3Error;
  fmu_calculate(i);
  if (nz > 0) kModel.get_event_indicators(i, z);
  return fmi3OK;
}

fmi3Status fmi3GetContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t nx) {
  if (!me(i, kAnyMode, "fmi3GetContinuousStates")) return fmi3Error;
  if (!sized(i, nx, kModel.n_states, x, "fmi3GetContinuousStates")) return fmi3Error;
  fmu_calculate(i); /* until initialisation ends, the states follow their initial equations */
  if (nx > 0) kModel.get_states(i, x);
  return fmi3OK;
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance i, fmi3Float64 nominals[], size_t nx) {
  if (!me(i, kAnyMode, "fmi3GetNominalsOfContinuousStates")) return fmi3Error;
  if (!sized(i, nx, kModel.n_states, nominals, "fmi3GetNominalsOfContinuousStates")) return fmi3Error;
  for (size_t k = 0; k < nx; ++k) nominals[k] = 1.0; /* every state is of order one in SI */
  return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance i, size_t* n) {
  if (!me(i, kAnyMode, "fmi3GetNumberOfEventIndicators")) return fmi3Error;
  if (!n) return (fmi3Status)fmu_error(i, "fmi3GetNumberOfEventIndicators: a NULL argument");
  *n = kModel.n_event_indicators;
  return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance i, size_t* n) {
  if (!me(i, kAnyMode, "fmi3GetNumberOfContinuousStates")) return fmi3Error;
  if (!n) return (fmi3Status)fmu_error(i, "fmi3GetNumberOfContinuousStates: a NULL argument");
  *n = kModel.n_states;
  return fmi3OK;
}

fmi3Status fmi3EnterStepMode(fmi3Instance i) {
  return stub(i, "fmi3EnterStepMode", "hasEventMode is false: Step Mode follows initialisation");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance i, const fmi3ValueReference vr[], size_t n,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues) {
  (void)vr, (void)n, (void)orders, (void)values, (void)nValues;
  return stub(i, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  (void)noSetFMUStatePriorToCurrentPoint;
  if (!fmu_allowed(i, kStepMode, "fmi3DoStep")) return fmi3Error;
  Instance* in = i;
  if (in->model_exchange) return (fmi3Status)fmu_error(in, "fmi3DoStep: a Model Exchange instance");
  if (!eventHandlingNeeded || !terminateSimulation || !earlyReturn || !lastSuccessfulTime)
    return (fmi3Status)fmu_error(in, "fmi3DoStep: a NULL argument");
  const double t = currentCommunicationPoint, h = communicationStepSize;
  if (!isfinite(h) || h < 0.0) return (fmi3Status)fmu_error(in, "fmi3DoStep: communicationStepSize %g", h);
  /* a step starts where the last one ended; 1e-9 relative admits the importer's own sum of periods,
   * a skipped or repeated step is far beyond it */
  if (!(fabs(t - in->time) <= 1e-9 * fmax(1.0, fabs(t))))
    return (fmi3Status)fmu_error(in, "fmi3DoStep: currentCommunicationPoint %.17g, but the FMU is at %.17g",
                                 t, in->time);
  if (kModel.do_step) kModel.do_step(in, h);
  in->time = t + h;
  *eventHandlingNeeded = false; /* no event mode, no early return: the whole step, always */
  *terminateSimulation = false;
  *earlyReturn = false;
  *lastSuccessfulTime = in->time;
  return fmi3OK;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance i, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) {
  (void)clockReference, (void)activationTime;
  return stub(i, "fmi3ActivateModelPartition", "this FMU has no Scheduled Execution interface");
}
