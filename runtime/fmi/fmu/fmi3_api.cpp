// The FMI 3.0 C functions of a vmsim FMU over FmuCore: Model Exchange and Co-Simulation; the
// functions of what a vmsim FMU does not have (scheduled execution, clocks, Boolean, String,
// Binary and the narrower numeric types) exist, as the standard requires, and refuse with an error.
#include <cstring>
#include <new>

#include "runtime/fmi/abi/fmi3.h"
#include "runtime/fmi/fmu/fmu_core.h"
#include "runtime/fmi/layout.h"

#define VMSIM_FMI_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

using vmsim::fmi::FmuCore;
using vmsim::fmi::Status;

struct Instance {
  fmi3InstanceEnvironment env;
  fmi3LogMessageCallback logger;
  FmuCore core;
  Instance(fmi3InstanceEnvironment e, fmi3LogMessageCallback l, const char* n, vmsim::fmi::Interface iface,
           bool logging)
      : env(e), logger(l), core(vmsim::fmi::fmu_model(), iface, n, &Instance::log, this, logging) {}
  static void log(void* self, Status s, const char* category, const char* message) {
    auto* in = static_cast<Instance*>(self);
    if (in->logger)
      in->logger(in->env, static_cast<fmi3Status>(s == Status::kFatal ? Status::kFatal : s), category,
                 message);
  }
};

fmi3Status st(Status s) { return static_cast<fmi3Status>(s); }
Instance* inst(fmi3Instance c) { return static_cast<Instance*>(c); }

template <class F>
fmi3Status guarded(fmi3Instance c, F&& f) noexcept {
  if (!c) return fmi3Error;
  try {
    return f(*inst(c));
  } catch (...) {
    inst(c)->core.error("unexpected C++ exception inside the FMU");
    return fmi3Fatal;
  }
}

fmi3Instance instantiate(fmi3String name, fmi3String token, fmi3InstanceEnvironment env,
                         fmi3LogMessageCallback log, vmsim::fmi::Interface iface, bool logging) noexcept {
  const char* n = name ? name : "";
  auto fail = [&](const char* msg) -> fmi3Instance {
    if (log) log(env, fmi3Error, "logStatusError", msg);
    return nullptr;
  };
  try {
    if (!token || vmsim::fmi::instantiation_token(vmsim::fmi::fmu_model(), 3) != token)
      return fail("fmi3Instantiate: the instantiation token does not match this FMU's binary");
    return new Instance(env, log, n, iface, logging);
  } catch (...) {
    return fail("fmi3Instantiate: out of memory");
  }
}

}  // namespace

VMSIM_FMI_EXPORT const char* fmi3GetVersion(void) { return "3.0"; }

VMSIM_FMI_EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean on, size_t, const fmi3String[]) {
  return guarded(c, [&](Instance& i) {
    i.core.set_logging(on);
    return fmi3OK;
  });
}

VMSIM_FMI_EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String,
                                                           fmi3Boolean, fmi3Boolean logging,
                                                           fmi3InstanceEnvironment env,
                                                           fmi3LogMessageCallback log) {
  return instantiate(name, token, env, log, vmsim::fmi::Interface::kModelExchange, logging);
}

VMSIM_FMI_EXPORT fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String name, fmi3String token, fmi3String, fmi3Boolean, fmi3Boolean logging,
    fmi3Boolean event_mode_used, fmi3Boolean early_return, const fmi3ValueReference[], size_t n_intermediate,
    fmi3InstanceEnvironment env, fmi3LogMessageCallback log, fmi3IntermediateUpdateCallback) {
  if (event_mode_used || early_return || n_intermediate) {
    if (log)
      log(env, fmi3Error, "logStatusError",
          "fmi3InstantiateCoSimulation: event mode, early return and intermediate variables are not "
          "supported "
          "(hasEventMode, canReturnEarlyAfterIntermediateUpdate are false)");
    return nullptr;
  }
  return instantiate(name, token, env, log, vmsim::fmi::Interface::kCoSimulation, logging);
}

VMSIM_FMI_EXPORT fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment env,
    fmi3LogMessageCallback log, fmi3ClockUpdateCallback, fmi3LockPreemptionCallback,
    fmi3UnlockPreemptionCallback) {
  if (log)
    log(env, fmi3Error, "logStatusError", "fmi3InstantiateScheduledExecution: not supported by this FMU");
  return nullptr;
}

VMSIM_FMI_EXPORT void fmi3FreeInstance(fmi3Instance c) { delete inst(c); }

VMSIM_FMI_EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean, fmi3Float64,
                                                        fmi3Float64 start, fmi3Boolean, fmi3Float64) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_initialization(start)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.exit_initialization()); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_event_mode()); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3Terminate(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.terminate()); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3Reset(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.reset()); });
}

VMSIM_FMI_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                           fmi3Float64 v[], size_t nv) {
  return guarded(c, [&](Instance& i) {
    if (nv != n) return st(i.core.error("fmi3GetFloat64: %zu values for %zu scalar variables", nv, n));
    return st(i.core.get_float64(vr, n, v));
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                           const fmi3Float64 v[], size_t nv) {
  return guarded(c, [&](Instance& i) {
    if (nv != n) return st(i.core.error("fmi3SetFloat64: %zu values for %zu scalar variables", nv, n));
    return st(i.core.set_float64(vr, n, v));
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                         fmi3Int64 v[], size_t nv) {
  return guarded(c, [&](Instance& i) {
    if (nv != n) return st(i.core.error("fmi3GetInt64: %zu values for %zu variables", nv, n));
    return st(i.core.get_int(vr, n, v));
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SetInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                         const fmi3Int64 v[], size_t nv) {
  return guarded(c, [&](Instance& i) {
    if (nv != n) return st(i.core.error("fmi3SetInt64: %zu values for %zu variables", nv, n));
    return st(i.core.set_int(vr, n, v));
  });
}

#define VMSIM_NO_TYPE(T)                                                                                     \
  VMSIM_FMI_EXPORT fmi3Status fmi3Get##T(fmi3Instance c, const fmi3ValueReference vr[], size_t n, fmi3##T[], \
                                         size_t) {                                                           \
    return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi3Get" #T, vr, n)); });    \
  }                                                                                                          \
  VMSIM_FMI_EXPORT fmi3Status fmi3Set##T(fmi3Instance c, const fmi3ValueReference vr[], size_t n,            \
                                         const fmi3##T[], size_t) {                                          \
    return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi3Set" #T, vr, n)); });    \
  }
VMSIM_NO_TYPE(Float32)
VMSIM_NO_TYPE(Int8)
VMSIM_NO_TYPE(UInt8)
VMSIM_NO_TYPE(Int16)
VMSIM_NO_TYPE(UInt16)
VMSIM_NO_TYPE(Int32)
VMSIM_NO_TYPE(UInt32)
VMSIM_NO_TYPE(UInt64)
VMSIM_NO_TYPE(Boolean)
VMSIM_NO_TYPE(String)
#undef VMSIM_NO_TYPE

VMSIM_FMI_EXPORT fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t n, size_t[],
                                          fmi3Binary[], size_t) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi3GetBinary", vr, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                          const size_t[], const fmi3Binary[], size_t) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi3SetBinary", vr, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                         fmi3Clock[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi3GetClock", vr, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                         const fmi3Clock[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi3SetClock", vr, n)); });
}

VMSIM_FMI_EXPORT fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t*) {
  return guarded(c, [&](Instance& i) {
    return st(i.core.error("fmi3GetNumberOfVariableDependencies: providesPerElementDependencies is false"));
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t[],
                                                        fmi3ValueReference[], size_t[], fmi3DependencyKind[],
                                                        size_t) {
  return guarded(c, [&](Instance& i) {
    return st(i.core.error("fmi3GetVariableDependencies: providesPerElementDependencies is false"));
  });
}

VMSIM_FMI_EXPORT fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState* s) {
  return guarded(c, [&](Instance& i) {
    if (!s) return st(i.core.error("fmi3GetFMUState: null pointer"));
    if (*s) FmuCore::free_state(static_cast<FmuCore::Snapshot*>(*s));
    *s = i.core.get_state();
    return *s ? fmi3OK : fmi3Error;
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState s) {
  return guarded(c,
                 [&](Instance& i) { return st(i.core.set_state(static_cast<const FmuCore::Snapshot*>(s))); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState* s) {
  return guarded(c, [&](Instance&) {
    if (s) {
      FmuCore::free_state(static_cast<FmuCore::Snapshot*>(*s));
      *s = nullptr;
    }
    return fmi3OK;
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState, size_t* size) {
  return guarded(c, [&](Instance& i) {
    *size = i.core.serialized_size();
    return fmi3OK;
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState s, fmi3Byte out[],
                                                  size_t size) {
  return guarded(c, [&](Instance& i) {
    return st(i.core.serialize(static_cast<const FmuCore::Snapshot*>(s), out, size));
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte in[], size_t size,
                                                    fmi3FMUState* s) {
  return guarded(c, [&](Instance& i) {
    FmuCore::Snapshot* snap = i.core.deserialize(in, size);
    if (!snap) return fmi3Error;
    if (*s) FmuCore::free_state(static_cast<FmuCore::Snapshot*>(*s));
    *s = snap;
    return fmi3OK;
  });
}

VMSIM_FMI_EXPORT fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference unknowns[],
                                                         size_t nu, const fmi3ValueReference knowns[],
                                                         size_t nk, const fmi3Float64 seed[], size_t ns,
                                                         fmi3Float64 sensitivity[], size_t nsens) {
  return guarded(c, [&](Instance& i) {
    if (ns != nk || nsens != nu)
      return st(
          i.core.error("fmi3GetDirectionalDerivative: %zu seeds for %zu knowns, %zu sensitivities for %zu "
                       "unknowns",
                       ns, nk, nsens, nu));
    return st(i.core.directional_derivative(unknowns, nu, knowns, nk, seed, sensitivity));
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference unknowns[],
                                                     size_t nu, const fmi3ValueReference knowns[], size_t nk,
                                                     const fmi3Float64 seed[], size_t ns,
                                                     fmi3Float64 sensitivity[], size_t nsens) {
  return guarded(c, [&](Instance& i) {
    if (ns != nu || nsens != nk)
      return st(
          i.core.error("fmi3GetAdjointDerivative: %zu seeds for %zu unknowns, %zu sensitivities for %zu "
                       "knowns",
                       ns, nu, nsens, nk));
    return st(i.core.directional_derivative(unknowns, nu, knowns, nk, seed, sensitivity, true));
  });
}

VMSIM_FMI_EXPORT fmi3Status fmi3EnterConfigurationMode(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_configuration()); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3ExitConfigurationMode(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.exit_configuration()); });
}

#define VMSIM_NO_CLOCKS(name, ...)                                                                     \
  VMSIM_FMI_EXPORT fmi3Status name(fmi3Instance c, const fmi3ValueReference[], size_t, __VA_ARGS__) {  \
    return guarded(c, [&](Instance& i) { return st(i.core.error(#name ": the FMU has no clocks")); }); \
  }
VMSIM_NO_CLOCKS(fmi3GetIntervalDecimal, fmi3Float64[], fmi3IntervalQualifier[])
VMSIM_NO_CLOCKS(fmi3GetIntervalFraction, fmi3UInt64[], fmi3UInt64[], fmi3IntervalQualifier[])
VMSIM_NO_CLOCKS(fmi3GetShiftDecimal, fmi3Float64[])
VMSIM_NO_CLOCKS(fmi3GetShiftFraction, fmi3UInt64[], fmi3UInt64[])
VMSIM_NO_CLOCKS(fmi3SetIntervalDecimal, const fmi3Float64[])
VMSIM_NO_CLOCKS(fmi3SetIntervalFraction, const fmi3UInt64[], const fmi3UInt64[])
VMSIM_NO_CLOCKS(fmi3SetShiftDecimal, const fmi3Float64[])
VMSIM_NO_CLOCKS(fmi3SetShiftFraction, const fmi3UInt64[], const fmi3UInt64[])
#undef VMSIM_NO_CLOCKS

VMSIM_FMI_EXPORT fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c) {
  return guarded(c, [&](Instance&) { return fmi3OK; });
}
VMSIM_FMI_EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean* need_update,
                                                     fmi3Boolean* terminate, fmi3Boolean* nominals_changed,
                                                     fmi3Boolean* values_changed, fmi3Boolean* next_defined,
                                                     fmi3Float64* next_time) {
  return guarded(c, [&](Instance& i) {
    bool defined = false;
    double next = 0.0;
    const Status s = i.core.update_discrete_states(&defined, &next);
    if (need_update) *need_update = false;
    if (terminate) *terminate = false;
    if (nominals_changed) *nominals_changed = false;
    if (values_changed) *values_changed = false;
    if (next_defined) *next_defined = defined;
    if (next_time) *next_time = next;
    return st(s);
  });
}

VMSIM_FMI_EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_continuous_mode()); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean, fmi3Boolean* enter_event,
                                                        fmi3Boolean* terminate) {
  return guarded(c, [&](Instance&) {
    *enter_event = false;
    *terminate = false;
    return fmi3OK;
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64 t) {
  return guarded(c, [&](Instance& i) { return st(i.core.set_time(t)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 x[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.set_continuous_states(x, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 dx[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_derivatives(dx, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 z[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_event_indicators(z, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 x[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_continuous_states(x, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64 v[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_nominals(v, n)); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t* n) {
  return guarded(c, [&](Instance&) {
    *n = 0;
    return fmi3OK;
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t* n) {
  return guarded(c, [&](Instance& i) {
    *n = i.core.num_continuous_states();
    return fmi3OK;
  });
}

VMSIM_FMI_EXPORT fmi3Status fmi3EnterStepMode(fmi3Instance c) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_step_mode()); });
}
VMSIM_FMI_EXPORT fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference[], size_t n,
                                                     const fmi3Int32[], fmi3Float64[], size_t) {
  return guarded(c, [&](Instance& i) {
    return n == 0 ? fmi3OK : st(i.core.error("fmi3GetOutputDerivatives: maxOutputDerivativeOrder is 0"));
  });
}
VMSIM_FMI_EXPORT fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 t, fmi3Float64 h, fmi3Boolean,
                                       fmi3Boolean* event_needed, fmi3Boolean* terminate,
                                       fmi3Boolean* early_return, fmi3Float64* last_successful) {
  return guarded(c, [&](Instance& i) {
    const Status s = i.core.do_step(t, h);
    if (event_needed) *event_needed = false;
    if (terminate) *terminate = false;
    if (early_return) *early_return = false;
    if (last_successful) *last_successful = i.core.time();
    return st(s);
  });
}

VMSIM_FMI_EXPORT fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference, fmi3Float64) {
  return guarded(c, [&](Instance& i) {
    return st(i.core.error("fmi3ActivateModelPartition: scheduled execution is not supported"));
  });
}
