// FMI 2.0 C types and function signatures, declared for vmsim from the standard's specification
// (Functional Mock-up Interface 2.0, chapters 2-4). Usable from C and C++.
#ifndef VMSIM_FMI_ABI_FMI2_H
#define VMSIM_FMI_ABI_FMI2_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef void* fmi2Component;
typedef void* fmi2ComponentEnvironment;
typedef void* fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status status,
                                   fmi2String category, fmi2String message, ...);
typedef void* (*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void*);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
  fmi2Boolean newDiscreteStatesNeeded;
  fmi2Boolean terminateSimulation;
  fmi2Boolean nominalsOfContinuousStatesChanged;
  fmi2Boolean valuesOfContinuousStatesChanged;
  fmi2Boolean nextEventTimeDefined;
  fmi2Real nextEventTime;
} fmi2EventInfo;

/* Function types (for an importer's dlsym) and, with VMSIM_FMI2_DECLARE_FUNCTIONS, the functions. */
#define VMSIM_FMI2_FUNCTIONS(X)                                                                             \
  X(const char*, fmi2GetTypesPlatform, (void))                                                              \
  X(const char*, fmi2GetVersion, (void))                                                                    \
  X(fmi2Status, fmi2SetDebugLogging, (fmi2Component, fmi2Boolean, size_t, const fmi2String[]))              \
  X(fmi2Component, fmi2Instantiate,                                                                         \
    (fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions*, fmi2Boolean, fmi2Boolean)) \
  X(void, fmi2FreeInstance, (fmi2Component))                                                                \
  X(fmi2Status, fmi2SetupExperiment,                                                                        \
    (fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real))                                \
  X(fmi2Status, fmi2EnterInitializationMode, (fmi2Component))                                               \
  X(fmi2Status, fmi2ExitInitializationMode, (fmi2Component))                                                \
  X(fmi2Status, fmi2Terminate, (fmi2Component))                                                             \
  X(fmi2Status, fmi2Reset, (fmi2Component))                                                                 \
  X(fmi2Status, fmi2GetReal, (fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]))               \
  X(fmi2Status, fmi2GetInteger, (fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[]))         \
  X(fmi2Status, fmi2GetBoolean, (fmi2Component, const fmi2ValueReference[], size_t, fmi2Boolean[]))         \
  X(fmi2Status, fmi2GetString, (fmi2Component, const fmi2ValueReference[], size_t, fmi2String[]))           \
  X(fmi2Status, fmi2SetReal, (fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]))         \
  X(fmi2Status, fmi2SetInteger, (fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[]))   \
  X(fmi2Status, fmi2SetBoolean, (fmi2Component, const fmi2ValueReference[], size_t, const fmi2Boolean[]))   \
  X(fmi2Status, fmi2SetString, (fmi2Component, const fmi2ValueReference[], size_t, const fmi2String[]))     \
  X(fmi2Status, fmi2GetFMUstate, (fmi2Component, fmi2FMUstate*))                                            \
  X(fmi2Status, fmi2SetFMUstate, (fmi2Component, fmi2FMUstate))                                             \
  X(fmi2Status, fmi2FreeFMUstate, (fmi2Component, fmi2FMUstate*))                                           \
  X(fmi2Status, fmi2SerializedFMUstateSize, (fmi2Component, fmi2FMUstate, size_t*))                         \
  X(fmi2Status, fmi2SerializeFMUstate, (fmi2Component, fmi2FMUstate, fmi2Byte[], size_t))                   \
  X(fmi2Status, fmi2DeSerializeFMUstate, (fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate*))          \
  X(fmi2Status, fmi2GetDirectionalDerivative,                                                               \
    (fmi2Component, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t,                 \
     const fmi2Real[], fmi2Real[]))

#define VMSIM_FMI2_ME_FUNCTIONS(X)                                                                     \
  X(fmi2Status, fmi2EnterEventMode, (fmi2Component))                                                   \
  X(fmi2Status, fmi2NewDiscreteStates, (fmi2Component, fmi2EventInfo*))                                \
  X(fmi2Status, fmi2EnterContinuousTimeMode, (fmi2Component))                                          \
  X(fmi2Status, fmi2CompletedIntegratorStep, (fmi2Component, fmi2Boolean, fmi2Boolean*, fmi2Boolean*)) \
  X(fmi2Status, fmi2SetTime, (fmi2Component, fmi2Real))                                                \
  X(fmi2Status, fmi2SetContinuousStates, (fmi2Component, const fmi2Real[], size_t))                    \
  X(fmi2Status, fmi2GetDerivatives, (fmi2Component, fmi2Real[], size_t))                               \
  X(fmi2Status, fmi2GetEventIndicators, (fmi2Component, fmi2Real[], size_t))                           \
  X(fmi2Status, fmi2GetContinuousStates, (fmi2Component, fmi2Real[], size_t))                          \
  X(fmi2Status, fmi2GetNominalsOfContinuousStates, (fmi2Component, fmi2Real[], size_t))

#define VMSIM_FMI2_CS_FUNCTIONS(X)                                                              \
  X(fmi2Status, fmi2SetRealInputDerivatives,                                                    \
    (fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[])) \
  X(fmi2Status, fmi2GetRealOutputDerivatives,                                                   \
    (fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]))       \
  X(fmi2Status, fmi2DoStep, (fmi2Component, fmi2Real, fmi2Real, fmi2Boolean))                   \
  X(fmi2Status, fmi2CancelStep, (fmi2Component))                                                \
  X(fmi2Status, fmi2GetStatus, (fmi2Component, const fmi2StatusKind, fmi2Status*))              \
  X(fmi2Status, fmi2GetRealStatus, (fmi2Component, const fmi2StatusKind, fmi2Real*))            \
  X(fmi2Status, fmi2GetIntegerStatus, (fmi2Component, const fmi2StatusKind, fmi2Integer*))      \
  X(fmi2Status, fmi2GetBooleanStatus, (fmi2Component, const fmi2StatusKind, fmi2Boolean*))      \
  X(fmi2Status, fmi2GetStringStatus, (fmi2Component, const fmi2StatusKind, fmi2String*))

#define VMSIM_FMI_TYPEDEF(ret, name, args) typedef ret(*name##TYPE) args;
VMSIM_FMI2_FUNCTIONS(VMSIM_FMI_TYPEDEF)
VMSIM_FMI2_ME_FUNCTIONS(VMSIM_FMI_TYPEDEF)
VMSIM_FMI2_CS_FUNCTIONS(VMSIM_FMI_TYPEDEF)
#undef VMSIM_FMI_TYPEDEF

#ifdef __cplusplus
}
#endif

#endif
