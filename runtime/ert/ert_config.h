#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "runtime/core/config_node.h"

/// Embedded Coder (ERT) models in the runtime: the description of one model's C interface.
namespace vmsim::ert {

/// C type of a root inport/outport field (Embedded Coder's rtwtypes.h names in brackets).
enum class FieldType {
  kDouble,   ///< real_T, real64_T
  kSingle,   ///< real32_T
  kInt8,     ///< int8_T
  kUint8,    ///< uint8_T
  kInt16,    ///< int16_T
  kUint16,   ///< uint16_T
  kInt32,    ///< int32_T
  kUint32,   ///< uint32_T
  kBoolean,  ///< boolean_T (unsigned char)
};

/// Size (= natural alignment) in bytes.
std::size_t type_size(FieldType t) noexcept;
/// The config spelling ("double", "int32" ...).
const char* type_name(FieldType t) noexcept;

/// When the value an output field holds after the model's step belongs to (docs/ert.md, "Timing").
enum class Timing {
  kTick,    ///< the tick's time: the split form's outputs, and ports computed at the major step
  kStepEnd  ///< the end of the step: a port the combined step leaves at the solver's last stage
};

/// One scalar field of ExtU/ExtY (or of the argument list of a custom step prototype).
struct Field {
  std::string name;    ///< C field name (Simulink's port name)
  std::string signal;  ///< bus name (default: the field name), the unit suffix included
  std::string unit;
  std::string description;
  FieldType type = FieldType::kDouble;
  std::size_t offset = 0;         ///< byte offset in the struct, natural C alignment
  Timing timing = Timing::kTick;  ///< outputs only
};

/// A root I/O structure: its fields in declaration order, and either a global of the library
/// (`symbol`, e.g. rtU) or, when empty, a buffer the adapter owns and passes to entry points.
struct StructLayout {
  std::string symbol;
  /// Optional: a `const size_t` of the library holding sizeof the struct (vmsim_ert_bridge.h's
  /// VMSIM_ERT_SIZEOF), checked against the fields' layout when the struct is not a global.
  std::string size_symbol;
  std::vector<Field> fields;
  std::size_t size = 0;  ///< sizeof the struct (padded to its alignment)
  /// Index of the field of that C name or bus signal name, or -1.
  int find(const std::string& name) const noexcept;
};

/// One argument of an entry point. All arguments are passed as C passes them (libffi).
struct Arg {
  enum class Kind {
    kInstance,    ///< the RT_MODEL pointer (reusable code), from instance.create
    kInputs,      ///< pointer to the ExtU structure
    kOutputs,     ///< pointer to the ExtY structure
    kTid,         ///< int_T task id: the rate's index (model_step(int_T tid))
    kInValue,     ///< an input field by value (function prototype control)
    kInPointer,   ///< pointer to an input field
    kOutPointer,  ///< pointer to an output field
  };
  Kind kind = Kind::kInstance;
  int field = -1;  ///< for the field kinds
};

/// What an entry point returns.
struct Return {
  enum class Kind { kVoid, kInstance, kOutField };
  Kind kind = Kind::kVoid;
  int field = -1;
};

/// A C entry point of the model library.
struct EntryPoint {
  std::string symbol;  ///< empty: absent
  std::vector<Arg> args;
  Return returns;
  std::string where;  ///< config location, for errors found when the library is loaded
  bool present() const noexcept { return !symbol.empty(); }
};

/// One rate of the model: its period and the step function that runs it.
struct Rate {
  double period_s = 0.0;
  EntryPoint step;  ///< for a single-rate model with output/update: absent
  int ratio = 1;    ///< period / base step
};

/// A model's configuration file (docs/ert.md, "Config reference").
struct Config {
  std::string file;           ///< the config file
  std::string name;           ///< the model's name: task name and writer of its signals
  std::string description;    ///< free text
  std::string library;        ///< absolute path of the shared library
  std::string library_where;  ///< "FILE:LINE:COLUMN: library" of the config, for errors found at load
  std::string solver;         ///< the solver baked in ("ode4", "discrete" ...), informational
  double base_step_s = 0.0;
  EntryPoint create;      ///< reusable code: returns the RT_MODEL pointer (optional)
  EntryPoint destroy;     ///< frees the instance after terminate (optional; e.g. a C++ object)
  EntryPoint initialize;  ///< required
  EntryPoint output;      ///< with update: "Single output/update function" off
  EntryPoint update;
  EntryPoint terminate;     ///< optional
  std::vector<Rate> rates;  ///< rates[0] is the base rate
  StructLayout inputs, outputs;
  /// True when the model keeps its data in globals (no instance): one instance per process.
  bool uses_globals() const noexcept { return !create.present(); }
};

/// The keys of a model config file (`vmsim schema ert-model`), which load_config() enforces.
const Schema& ert_model_schema();

/// Reads a model config file. `library` is relative to the file's folder and made absolute (a name
/// without a folder would send dlopen() to the system's library path). Throws ConfigError
/// ("FILE:LINE:COLUMN: KEY: message") for anything wrong.
Config load_config(const std::string& path);
/// The same from YAML text: `path` names the file in messages and is the folder `library` is
/// relative to; nothing is read from disk.
Config parse_config(const std::string& yaml_text, const std::string& path);

}  // namespace vmsim::ert
