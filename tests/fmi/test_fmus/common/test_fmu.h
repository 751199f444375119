/* The frame of the hand-written test FMUs (tests/fmi/test_fmus): an FMU's NAME.c describes its
 * variables and equations as a ModelInfo named kModel; fmi2_frame.c or fmi3_frame.c implement the
 * standard's functions over it, with the state-machine checks an importer has to pass. Written from
 * the FMI 2.0 and 3.0 specifications; C, so that nothing but libc is linked into the FMUs. */
#ifndef VMSIM_TEST_FMU_H
#define VMSIM_TEST_FMU_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* The value types. An FMI 2.0 model stores Real as double, Integer and Enumeration as int (kInt32)
 * and Boolean as int (fmi2Boolean); an FMI 3.0 model stores each type as its C type, Boolean as bool
 * and Enumeration as int64_t (kInt64, read with fmi3GetInt64). */
typedef enum {
  kFloat32,
  kFloat64,
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kInt64,
  kUInt64,
  kBoolean,
  kString,
  kBinary
} VarType;

/* Who may set a variable, and when (the state machines of chapters 3 and 4 of FMI 2.0 and 3.0). */
typedef enum {
  kIndependent,      /* time: read only */
  kParameterFixed,   /* until ExitInitializationMode */
  kParameterTunable, /* also in Event Mode (ME) and Step Mode (CS) */
  kInput,            /* a continuous input: in every mode but Terminated */
  kDiscreteInput,    /* not in Continuous-Time Mode (ME) */
  kExact,            /* a state or output with initial="exact": until ExitInitializationMode */
  kCalculated        /* outputs, derivatives, initial="calculated" states: read only */
} VarKind;

typedef struct {
  uint32_t vr;
  const char* name;
  VarType type;
  VarKind kind;
  size_t offset;      /* of the value in the model's struct */
  size_t capacity;    /* kString, kBinary: bytes of the buffer at offset (a string with its '\0') */
  size_t size_offset; /* kBinary: of its size_t length */
  bool ranged;        /* integer types: min and max are checked when set (enumerations) */
  int64_t min, max;
} Var;

typedef enum { kOK, kWarning, kDiscard, kError, kFatal } Status; /* as fmi2Status and fmi3Status */

typedef enum {
  kInstantiated = 1 << 0,
  kInitializationMode = 1 << 1,
  kEventMode = 1 << 2,
  kContinuousTimeMode = 1 << 3,
  kStepMode = 1 << 4,
  kTerminated = 1 << 5
} Mode;

typedef struct Instance {
  char name[128];
  int fmi;             /* 2 or 3 */
  bool model_exchange; /* the interface it was instantiated for; else Co-Simulation */
  bool logging;
  Mode mode;
  double time;
  double start_time;
  /* the resource folder as an absolute path ending in '/', "" when the importer gave none usable;
   * resource_location: what the importer gave, for messages */
  char resources[4096];
  char resource_location[4096];
  void (*log)(struct Instance*, Status, const char* category, const char* message); /* the frame's */
  void* host;  /* the frame's callbacks */
  void* model; /* kModel.model_size zeroed bytes */
} Instance;

/* What a discrete update in Event Mode (ME) reports (fmi2EventInfo, fmi3UpdateDiscreteStates). */
typedef struct {
  bool values_changed;
  bool terminate;
  bool next_event_defined;
  double next_event_time;
} EventUpdate;

typedef struct {
  const char* token; /* the guid / instantiationToken of the model description */
  const Var* vars;
  size_t n_vars;
  size_t model_size;
  bool model_exchange, co_simulation; /* the interfaces the model description declares */
  size_t n_states, n_event_indicators;
  /* Every hook may be NULL where the model has nothing to do. */
  void (*start)(Instance*);       /* start values: at instantiation and reset */
  bool (*instantiate)(Instance*); /* after start, e.g. reading resources; false refuses (logged) */
  void (*initialize)(Instance*);  /* the initial equations, until ExitInitializationMode */
  void (*calculate)(Instance*);   /* outputs and derivatives from states, inputs and parameters */
  void (*get_states)(Instance*, double*);
  void (*set_states)(Instance*, const double*);
  void (*get_derivatives)(Instance*, double*);
  void (*get_event_indicators)(Instance*, double*);
  void (*event)(Instance*, EventUpdate*); /* ME, Event Mode: the discrete update at inst->time */
  void (*do_step)(Instance*, double h);   /* CS: from inst->time to inst->time + h */
} ModelInfo;

extern const ModelInfo kModel;

#define TEST_FMU_EXPORT __attribute__((visibility("default")))

/* test_fmu.c: what both frames share. */
void fmu_log(Instance* in, Status s, const char* category, const char* fmt, ...)
    __attribute__((format(printf, 4, 5)));
Status fmu_error(Instance* in, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
/* NULL-safe check of the instance and its mode against a mask of Modes, logged when wrong. */
bool fmu_allowed(Instance* in, unsigned modes, const char* function);
const char* fmu_mode_name(Mode m);
/* start values and the instantiate hook (at instantiation and reset) */
bool fmu_start(Instance* in);
/* the initial equations (until ExitInitializationMode), then the model's calculate */
void fmu_calculate(Instance* in);
/* Get and set of scalars of one type; values point to the API's element type (fmi2Real[], ...). */
Status fmu_get(Instance* in, const uint32_t vr[], size_t n, VarType t, void* values, const char* function);
Status fmu_set(Instance* in, const uint32_t vr[], size_t n, VarType t, const void* values,
               const char* function);
Status fmu_get_binary(Instance* in, const uint32_t vr[], size_t n, size_t sizes[], const uint8_t* values[]);
Status fmu_set_binary(Instance* in, const uint32_t vr[], size_t n, const size_t sizes[],
                      const uint8_t* const values[]);
/* FMI 2.0's fmuResourceLocation, a file: URI (file:///abs/dir, file:/abs/dir, file://localhost/abs/dir,
 * percent-encoded), as a folder path in in->resources; false (resources "") when it is no file URI. */
bool fmu_resources_from_uri(Instance* in, const char* uri);
/* FMI 3.0's resourcePath, a folder path (the standard has it end in '/'). */
void fmu_resources_from_path(Instance* in, const char* path);
/* The contents of resources/FILE into buf ('\0'-terminated); false, logged, when it cannot be read. */
bool fmu_read_resource(Instance* in, const char* file, char* buf, size_t capacity);

#endif
