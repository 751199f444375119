/* The FMI 2.0 functions of a test FMU over its kModel (test_fmu.h). Built once with TEST_FMU_ME for
 * the Model Exchange FMUs and once with TEST_FMU_CS for the Co-Simulation ones: each FMU exports the
 * common functions and those of its interface (FMI 2.0 sections 2.1, 3.2, 4.2), and nothing else.
 * What a test FMU does not offer (FMU state, directional derivatives, input and output derivatives)
 * is a stub that logs and returns fmi2Error. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "runtime/fmi/abi/fmi2.h"
#include "test_fmu.h"

#if defined(TEST_FMU_ME) == defined(TEST_FMU_CS)
#error "define exactly one of TEST_FMU_ME and TEST_FMU_CS"
#endif

/* The standard's signatures (runtime/fmi/abi/fmi2.h), exported: each definition below must match. */
#define DECLARE(ret, name, args) TEST_FMU_EXPORT ret name args;
VMSIM_FMI2_FUNCTIONS(DECLARE)
#ifdef TEST_FMU_ME
VMSIM_FMI2_ME_FUNCTIONS(DECLARE)
#else
VMSIM_FMI2_CS_FUNCTIONS(DECLARE)
#endif
#undef DECLARE

typedef struct {
  Instance in;
  fmi2CallbackFunctions cb;
  bool own_memory; /* allocated with calloc: the importer gave no allocateMemory */
} Fmu2;

static const unsigned kAnyMode = ~0u;

static void log_fmi2(Instance* in, Status s, const char* category, const char* message) {
  const fmi2CallbackFunctions* cb = in->host;
  if (cb->logger) cb->logger(cb->componentEnvironment, in->name, (fmi2Status)s, category, "%s", message);
}

static void* alloc(const fmi2CallbackFunctions* cb, size_t size) {
  if (size == 0) size = 1;
  void* p = cb->allocateMemory ? cb->allocateMemory(1, size) : calloc(1, size);
  if (p) memset(p, 0, size); /* allocateMemory is calloc-like; not every importer's is */
  return p;
}

static void release(const fmi2CallbackFunctions* cb, bool own, void* p) {
  if (!p) return;
  if (own || !cb->freeMemory)
    free(p);
  else
    cb->freeMemory(p);
}

static fmi2Status stub(fmi2Component c, const char* function, const char* why) {
  if (!c) return fmi2Error;
  return (fmi2Status)fmu_error(c, "%s: not supported (%s)", function, why);
}

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  (void)nCategories, (void)categories; /* every category: the test FMUs log little */
  if (!fmu_allowed(c, kAnyMode, "fmi2SetDebugLogging")) return fmi2Error;
  ((Instance*)c)->logging = loggingOn != fmi2False;
  return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
  (void)visible;
  if (!functions) return NULL; /* nothing to log through */
  const char* name = instanceName ? instanceName : "";
#define REFUSE(...)                                                                                      \
  do {                                                                                                   \
    if (functions->logger) {                                                                             \
      char msg_[512];                                                                                    \
      snprintf(msg_, sizeof msg_, __VA_ARGS__);                                                          \
      functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError", "%s", msg_); \
    }                                                                                                    \
    return NULL;                                                                                         \
  } while (0)
  if (!instanceName || !*instanceName) REFUSE("fmi2Instantiate: no instance name");
  if (!fmuGUID || strcmp(fmuGUID, kModel.token) != 0)
    REFUSE("fmi2Instantiate: the GUID '%s' is not this FMU's ('%s')", fmuGUID ? fmuGUID : "(null)",
           kModel.token);
  if (fmuType == fmi2ModelExchange && !kModel.model_exchange)
    REFUSE("fmi2Instantiate: this FMU has no Model Exchange interface");
  if (fmuType == fmi2CoSimulation && !kModel.co_simulation)
    REFUSE("fmi2Instantiate: this FMU has no Co-Simulation interface");
  if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation)
    REFUSE("fmi2Instantiate: unknown fmuType %d", (int)fmuType);
  Fmu2* f = alloc(functions, sizeof *f);
  void* model = f ? alloc(functions, kModel.model_size) : NULL;
  if (!model) {
    release(functions, !functions->allocateMemory, f);
    REFUSE("fmi2Instantiate: out of memory");
  }
#undef REFUSE
  f->cb = *functions; /* the importer's struct need not outlive this call */
  f->own_memory = !functions->allocateMemory;
  Instance* in = &f->in;
  snprintf(in->name, sizeof in->name, "%s", name);
  in->fmi = 2;
  in->model_exchange = fmuType == fmi2ModelExchange;
  in->logging = loggingOn != fmi2False;
  in->log = log_fmi2;
  in->host = &f->cb;
  in->model = model;
  fmu_resources_from_uri(in, fmuResourceLocation); /* only a model that reads resources needs it */
  if (!fmu_start(in)) {                            /* the model logged why */
    release(&f->cb, f->own_memory, model);
    release(&f->cb, f->own_memory, f);
    return NULL;
  }
  fmu_log(in, kOK, "logEvents", "instantiated (%s)", in->model_exchange ? "Model Exchange" : "Co-Simulation");
  return f;
}

void fmi2FreeInstance(fmi2Component c) {
  if (!c) return;
  Fmu2* f = c;
  const fmi2CallbackFunctions cb = f->cb;
  const bool own = f->own_memory;
  release(&cb, own, f->in.model);
  release(&cb, own, f);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
  if (!fmu_allowed(c, kInstantiated, "fmi2SetupExperiment")) return fmi2Error;
  Instance* in = c;
  in->start_time = in->time = startTime;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  if (!fmu_allowed(c, kInstantiated, "fmi2EnterInitializationMode")) return fmi2Error;
  ((Instance*)c)->mode = kInitializationMode;
  return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  if (!fmu_allowed(c, kInitializationMode, "fmi2ExitInitializationMode")) return fmi2Error;
  Instance* in = c;
  fmu_calculate(in); /* the initial equations, with the parameters as set now */
  in->mode = in->model_exchange ? kEventMode : kStepMode;
  return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
  if (!fmu_allowed(c, kInitializationMode | kEventMode | kContinuousTimeMode | kStepMode, "fmi2Terminate"))
    return fmi2Error;
  ((Instance*)c)->mode = kTerminated;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
  if (!fmu_allowed(c, kAnyMode, "fmi2Reset")) return fmi2Error;
  return fmu_start(c) ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  return (fmi2Status)fmu_get(c, vr, n, kFloat64, value, "fmi2GetReal");
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  return (fmi2Status)fmu_get(c, vr, n, kInt32, value, "fmi2GetInteger");
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
  return (fmi2Status)fmu_get(c, vr, n, kBoolean, value, "fmi2GetBoolean");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
  return (fmi2Status)fmu_get(c, vr, n, kString, value, "fmi2GetString");
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  return (fmi2Status)fmu_set(c, vr, n, kFloat64, value, "fmi2SetReal");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Integer value[]) {
  return (fmi2Status)fmu_set(c, vr, n, kInt32, value, "fmi2SetInteger");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean value[]) {
  return (fmi2Status)fmu_set(c, vr, n, kBoolean, value, "fmi2SetBoolean");
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
  return (fmi2Status)fmu_set(c, vr, n, kString, value, "fmi2SetString");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
  (void)s;
  return stub(c, "fmi2GetFMUstate", "canGetAndSetFMUstate is false");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
  (void)s;
  return stub(c, "fmi2SetFMUstate", "canGetAndSetFMUstate is false");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
  (void)s;
  return stub(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate is false");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size) {
  (void)s, (void)size;
  return stub(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate is false");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size) {
  (void)s, (void)bytes, (void)size;
  return stub(c, "fmi2SerializeFMUstate", "canSerializeFMUstate is false");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* s) {
  (void)bytes, (void)size, (void)s;
  return stub(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate is false");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown[], size_t nUnknown,
                                        const fmi2ValueReference vKnown[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
  (void)vUnknown, (void)nUnknown, (void)vKnown, (void)nKnown, (void)dvKnown, (void)dvUnknown;
  return stub(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false");
}

#ifdef TEST_FMU_ME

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

fmi2Status fmi2EnterEventMode(fmi2Component c) {
  if (!fmu_allowed(c, kContinuousTimeMode, "fmi2EnterEventMode")) return fmi2Error;
  ((Instance*)c)->mode = kEventMode;
  return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
  if (!fmu_allowed(c, kEventMode, "fmi2NewDiscreteStates")) return fmi2Error;
  Instance* in = c;
  if (!info) return (fmi2Status)fmu_error(in, "fmi2NewDiscreteStates: a NULL fmi2EventInfo");
  EventUpdate u = {0};
  fmu_calculate(in);
  if (kModel.event) kModel.event(in, &u);
  info->newDiscreteStatesNeeded = fmi2False; /* one update reaches the new discrete states */
  info->terminateSimulation = u.terminate;
  info->nominalsOfContinuousStatesChanged = fmi2False;
  info->valuesOfContinuousStatesChanged = u.values_changed;
  info->nextEventTimeDefined = u.next_event_defined;
  info->nextEventTime = u.next_event_defined ? u.next_event_time : 0.0;
  return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  if (!fmu_allowed(c, kEventMode, "fmi2EnterContinuousTimeMode")) return fmi2Error;
  ((Instance*)c)->mode = kContinuousTimeMode;
  return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean* enterEventMode, fmi2Boolean* terminateSimulation) {
  (void)noSetFMUStatePriorToCurrentPoint;
  if (!fmu_allowed(c, kContinuousTimeMode, "fmi2CompletedIntegratorStep")) return fmi2Error;
  if (!enterEventMode || !terminateSimulation)
    return (fmi2Status)fmu_error(c, "fmi2CompletedIntegratorStep: a NULL argument");
  *enterEventMode = fmi2False; /* no step events: every event is a state or time event */
  *terminateSimulation = fmi2False;
  return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
  if (!fmu_allowed(c, kEventMode | kContinuousTimeMode, "fmi2SetTime")) return fmi2Error;
  if (!isfinite(time)) return (fmi2Status)fmu_error(c, "fmi2SetTime: time %g", time);
  ((Instance*)c)->time = time;
  return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
  if (!fmu_allowed(c, kContinuousTimeMode, "fmi2SetContinuousStates")) return fmi2Error;
  if (!sized(c, nx, kModel.n_states, x, "fmi2SetContinuousStates")) return fmi2Error;
  if (nx > 0) kModel.set_states(c, x);
  return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t nx) {
  if (!fmu_allowed(c, kAnyMode, "fmi2GetDerivatives")) return fmi2Error;
  if (!sized(c, nx, kModel.n_states, dx, "fmi2GetDerivatives")) return fmi2Error;
  fmu_calculate(c);
  if (nx > 0) kModel.get_derivatives(c, dx);
  return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t nz) {
  if (!fmu_allowed(c, kAnyMode, "fmi2GetEventIndicators")) return fmi2Error;
  if (!sized(c, nz, kModel.n_event_indicators, z, "fmi2GetEventIndicators")) return fmi2Error;
  fmu_calculate(c);
  if (nz > 0) kModel.get_event_indicators(c, z);
  return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
  if (!fmu_allowed(c, kAnyMode, "fmi2GetContinuousStates")) return fmi2Error;
  if (!sized(c, nx, kModel.n_states, x, "fmi2GetContinuousStates")) return fmi2Error;
  fmu_calculate(c); /* until initialisation ends, the states follow their initial equations */
  if (nx > 0) kModel.get_states(c, x);
  return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
  if (!fmu_allowed(c, kAnyMode, "fmi2GetNominalsOfContinuousStates")) return fmi2Error;
  if (!sized(c, nx, kModel.n_states, x_nominal, "fmi2GetNominalsOfContinuousStates")) return fmi2Error;
  for (size_t i = 0; i < nx; ++i) x_nominal[i] = 1.0; /* every state is of order one in SI */
  return fmi2OK;
}

#else /* TEST_FMU_CS */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real value[]) {
  (void)vr, (void)n, (void)order, (void)value;
  return stub(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real value[]) {
  (void)vr, (void)n, (void)order, (void)value;
  return stub(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
  (void)noSetFMUStatePriorToCurrentPoint;
  if (!fmu_allowed(c, kStepMode, "fmi2DoStep")) return fmi2Error;
  Instance* in = c;
  const double t = currentCommunicationPoint, h = communicationStepSize;
  if (!isfinite(h) || h < 0.0) return (fmi2Status)fmu_error(in, "fmi2DoStep: communicationStepSize %g", h);
  /* a step starts where the last one ended (FMI 2.0 chapter 4); 1e-9 relative admits the
   * importer's own sum of periods, a skipped or repeated step is far beyond it */
  if (!(fabs(t - in->time) <= 1e-9 * fmax(1.0, fabs(t))))
    return (fmi2Status)fmu_error(in, "fmi2DoStep: currentCommunicationPoint %.17g, but the FMU is at %.17g",
                                 t, in->time);
  if (kModel.do_step) kModel.do_step(in, h);
  in->time = t + h;
  return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return stub(c, "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending");
}
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  (void)s, (void)value;
  return stub(c, "fmi2GetStatus", "fmi2DoStep never returns fmi2Pending");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  if (!fmu_allowed(c, kAnyMode, "fmi2GetRealStatus")) return fmi2Error;
  if (s != fmi2LastSuccessfulTime || !value)
    return stub(c, "fmi2GetRealStatus", "only fmi2LastSuccessfulTime is known");
  *value = ((Instance*)c)->time;
  return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
  (void)s, (void)value;
  return stub(c, "fmi2GetIntegerStatus", "no integer status is defined");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  if (!fmu_allowed(c, kAnyMode, "fmi2GetBooleanStatus")) return fmi2Error;
  if (s != fmi2Terminated || !value) return stub(c, "fmi2GetBooleanStatus", "only fmi2Terminated is known");
  *value = fmi2False; /* a test FMU never ends the simulation */
  return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
  (void)s, (void)value;
  return stub(c, "fmi2GetStringStatus", "fmi2DoStep never returns fmi2Pending");
}

#endif
