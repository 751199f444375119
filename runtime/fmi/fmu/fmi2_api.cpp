// The FMI 2.0 C functions of a vmsim FMU (Model Exchange and Co-Simulation) over FmuCore. An FMU
// of one interface only is built with VMSIM_FMI2_NO_ME or VMSIM_FMI2_NO_CS: it exports exactly the
// functions the standard requires for what it offers.
// No exception leaves these functions; errors go to the importer's logger.
#include <cstring>
#include <new>
#include <vector>

#include "runtime/fmi/abi/fmi2.h"
#include "runtime/fmi/fmu/fmu_core.h"
#include "runtime/fmi/layout.h"

#define VMSIM_FMI_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

using vmsim::fmi::FmuCore;
using vmsim::fmi::Status;

struct Instance {
  fmi2CallbackFunctions cb;
  char name[128];
  double start_time = 0.0;
  FmuCore core;
  Instance(const fmi2CallbackFunctions& c, const char* n, vmsim::fmi::Interface iface, bool logging)
      : cb(c), core(vmsim::fmi::fmu_model(), iface, n, &Instance::log, this, logging) {
    std::snprintf(name, sizeof name, "%s", n);
  }
  static void log(void* self, Status s, const char* category, const char* message) {
    auto* in = static_cast<Instance*>(self);
    if (in->cb.logger)
      in->cb.logger(in->cb.componentEnvironment, in->name, static_cast<fmi2Status>(s), category, "%s",
                    message);
  }
};

fmi2Status st(Status s) { return static_cast<fmi2Status>(s); }

Instance* inst(fmi2Component c) { return static_cast<Instance*>(c); }

template <class F>
fmi2Status guarded(fmi2Component c, F&& f) noexcept {
  if (!c) return fmi2Error;
  try {
    return f(*inst(c));
  } catch (...) {
    inst(c)->core.error("unexpected C++ exception inside the FMU");
    return fmi2Fatal;
  }
}

}  // namespace

VMSIM_FMI_EXPORT const char* fmi2GetTypesPlatform(void) { return "default"; }
VMSIM_FMI_EXPORT const char* fmi2GetVersion(void) { return "2.0"; }

VMSIM_FMI_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t, const fmi2String[]) {
  return guarded(c, [&](Instance& i) {
    i.core.set_logging(on != fmi2False);
    return fmi2OK;
  });
}

VMSIM_FMI_EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String,
                                               const fmi2CallbackFunctions* functions, fmi2Boolean,
                                               fmi2Boolean logging_on) {
  if (!functions || !name) return nullptr;
  const auto& m = vmsim::fmi::fmu_model();
  auto fail = [&](const char* msg) -> fmi2Component {
    if (functions->logger)
      functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError", "%s", msg);
    return nullptr;
  };
  const std::string token = vmsim::fmi::instantiation_token(m, 2);
  if (!guid || token != guid) return fail("fmi2Instantiate: the GUID does not match this FMU's binary");
  if (type != fmi2ModelExchange && type != fmi2CoSimulation) return fail("fmi2Instantiate: unknown fmuType");
  try {
    return new Instance(*functions, name,
                        type == fmi2CoSimulation ? vmsim::fmi::Interface::kCoSimulation
                                                 : vmsim::fmi::Interface::kModelExchange,
                        logging_on != fmi2False);
  } catch (...) {
    return fail("fmi2Instantiate: out of memory");
  }
}

VMSIM_FMI_EXPORT void fmi2FreeInstance(fmi2Component c) { delete inst(c); }

VMSIM_FMI_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start,
                                                fmi2Boolean, fmi2Real) {
  return guarded(c, [&](Instance& i) {
    if (i.core.mode() != vmsim::fmi::Mode::kInstantiated)
      return st(i.core.error("fmi2SetupExperiment: only before initialisation"));
    i.start_time = start;
    return fmi2OK;
  });
}

VMSIM_FMI_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_initialization(i.start_time)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, [&](Instance& i) { return st(i.core.exit_initialization()); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, [&](Instance& i) { return st(i.core.terminate()); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, [&](Instance& i) {
    i.start_time = 0.0;
    return st(i.core.reset());
  });
}

VMSIM_FMI_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        fmi2Real v[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_float64(vr, n, v)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Real v[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.set_float64(vr, n, v)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                           fmi2Integer v[]) {
  return guarded(c, [&](Instance& i) {
    for (size_t k = 0; k < n; ++k) {
      std::int64_t x = 0;
      if (Status s = i.core.get_int(vr + k, 1, &x); s != Status::kOk) return st(s);
      v[k] = static_cast<fmi2Integer>(x);
    }
    return fmi2OK;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                           const fmi2Integer v[]) {
  return guarded(c, [&](Instance& i) {
    for (size_t k = 0; k < n; ++k) {
      const std::int64_t x = v[k];
      if (Status s = i.core.set_int(vr + k, 1, &x); s != Status::kOk) return st(s);
    }
    return fmi2OK;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                           fmi2Boolean[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi2GetBoolean", vr, n)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                           const fmi2Boolean[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi2SetBoolean", vr, n)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                          fmi2String[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi2GetString", vr, n)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                          const fmi2String[]) {
  return guarded(c, [&](Instance& i) { return st(i.core.no_variables_of_type("fmi2SetString", vr, n)); });
}

VMSIM_FMI_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
  return guarded(c, [&](Instance& i) {
    if (!s) return st(i.core.error("fmi2GetFMUstate: null pointer"));
    if (*s) {  // reuse a state got before
      FmuCore::free_state(static_cast<FmuCore::Snapshot*>(*s));
    }
    *s = i.core.get_state();
    return *s ? fmi2OK : fmi2Error;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
  return guarded(c,
                 [&](Instance& i) { return st(i.core.set_state(static_cast<const FmuCore::Snapshot*>(s))); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
  return guarded(c, [&](Instance&) {
    if (s) {
      FmuCore::free_state(static_cast<FmuCore::Snapshot*>(*s));
      *s = nullptr;
    }
    return fmi2OK;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t* size) {
  return guarded(c, [&](Instance& i) {
    *size = i.core.serialized_size();
    return fmi2OK;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte out[],
                                                  size_t size) {
  return guarded(c, [&](Instance& i) {
    return st(i.core.serialize(static_cast<const FmuCore::Snapshot*>(s), reinterpret_cast<std::uint8_t*>(out),
                               size));
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte in[], size_t size,
                                                    fmi2FMUstate* s) {
  return guarded(c, [&](Instance& i) {
    FmuCore::Snapshot* snap = i.core.deserialize(reinterpret_cast<const std::uint8_t*>(in), size);
    if (!snap) return fmi2Error;
    if (*s) FmuCore::free_state(static_cast<FmuCore::Snapshot*>(*s));
    *s = snap;
    return fmi2OK;
  });
}

VMSIM_FMI_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknowns[],
                                                         size_t nu, const fmi2ValueReference knowns[],
                                                         size_t nk, const fmi2Real dv_known[],
                                                         fmi2Real dv_unknown[]) {
  return guarded(c, [&](Instance& i) {
    return st(i.core.directional_derivative(unknowns, nu, knowns, nk, dv_known, dv_unknown));
  });
}

#ifndef VMSIM_FMI2_NO_ME
// ---------------------------------------------------------------------------- Model Exchange

VMSIM_FMI_EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_event_mode()); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* e) {
  return guarded(c, [&](Instance& i) {
    bool defined = false;
    double next = 0.0;
    const Status s = i.core.update_discrete_states(&defined, &next);
    e->newDiscreteStatesNeeded = fmi2False;
    e->terminateSimulation = fmi2False;
    e->nominalsOfContinuousStatesChanged = fmi2False;
    e->valuesOfContinuousStatesChanged = fmi2False;
    e->nextEventTimeDefined = defined ? fmi2True : fmi2False;
    e->nextEventTime = next;
    return st(s);
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  return guarded(c, [&](Instance& i) { return st(i.core.enter_continuous_mode()); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean,
                                                        fmi2Boolean* enter_event, fmi2Boolean* terminate) {
  return guarded(c, [&](Instance&) {
    *enter_event = fmi2False;
    *terminate = fmi2False;
    return fmi2OK;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) {
  return guarded(c, [&](Instance& i) { return st(i.core.set_time(t)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.set_continuous_states(x, n)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_derivatives(dx, n)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_event_indicators(z, n)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_continuous_states(x, n)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  return guarded(c, [&](Instance& i) { return st(i.core.get_nominals(x, n)); });
}

#endif

#ifndef VMSIM_FMI2_NO_CS
// ---------------------------------------------------------------------------- Co-Simulation

VMSIM_FMI_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t n,
                                                        const fmi2Integer[], const fmi2Real[]) {
  return guarded(c, [&](Instance& i) {
    return n == 0 ? fmi2OK : st(i.core.error("fmi2SetRealInputDerivatives: canInterpolateInputs is false"));
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[],
                                                         size_t n, const fmi2Integer[], fmi2Real[]) {
  return guarded(c, [&](Instance& i) {
    return n == 0 ? fmi2OK : st(i.core.error("fmi2GetRealOutputDerivatives: maxOutputDerivativeOrder is 0"));
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  return guarded(c, [&](Instance& i) { return st(i.core.do_step(t, h)); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(
      c, [&](Instance& i) { return st(i.core.error("fmi2CancelStep: steps never run asynchronously")); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return guarded(
      c, [&](Instance& i) { return st(i.core.error("fmi2GetStatus: steps never run asynchronously")); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real* v) {
  return guarded(c, [&](Instance& i) {
    if (k != fmi2LastSuccessfulTime)
      return st(i.core.error("fmi2GetRealStatus: only fmi2LastSuccessfulTime"));
    *v = i.core.time();
    return fmi2OK;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, [&](Instance& i) { return st(i.core.error("fmi2GetIntegerStatus: no integer status")); });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean* v) {
  return guarded(c, [&](Instance& i) {
    if (k != fmi2Terminated) return st(i.core.error("fmi2GetBooleanStatus: only fmi2Terminated"));
    *v = fmi2False;
    return fmi2OK;
  });
}
VMSIM_FMI_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, [&](Instance& i) { return st(i.core.error("fmi2GetStringStatus: no string status")); });
}
#endif
