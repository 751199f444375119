#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

/// What an importer needs from an FMU's modelDescription.xml (FMI 2.0 and 3.0), read with libxml2.
namespace vmsim::fmi {

/// A variable's type as the importer moves it. FMI 2.0's Real, Integer, Enumeration and Boolean
/// are kFloat64, kInt32, kInt32 and kBoolean (an int); FMI 3.0's enumerations are kInt64.
enum class VarType {
  kFloat64,
  kFloat32,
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
  kBinary,
  kClock
};
/// The element name of the type in FMI 3.0 ("Float64" ...).
const char* var_type_name(VarType t) noexcept;
/// Whether values of the type travel on the bus (as doubles): every type but String, Binary and Clock.
bool on_bus(VarType t) noexcept;

enum class Causality {
  kParameter,
  kCalculatedParameter,
  kStructuralParameter,
  kInput,
  kOutput,
  kLocal,
  kIndependent
};
const char* causality_name(Causality c) noexcept;

/// One scalar variable.
struct Variable {
  std::string name;
  std::uint32_t vr = 0;  ///< value reference
  VarType type = VarType::kFloat64;
  bool enumeration = false;  ///< an Enumeration (FMI 2.0: of type kInt32; 3.0: kInt64)
  Causality causality = Causality::kLocal;
  std::string variability;           ///< constant, fixed, tunable, discrete, continuous
  std::optional<std::string> start;  ///< the start value as written (Binary: hex)
  std::string unit;                  ///< from the variable or its declared type; "" when none
  std::optional<double> min, max;    ///< the range of a numeric variable, where given
  std::string description;
  int line = 0;  ///< in modelDescription.xml
};

/// The model description.
struct Description {
  int fmi_major = 0;  ///< 2 or 3
  std::string fmi_version, model_name, token, generation_tool, description;
  std::string cs_identifier, me_identifier;  ///< the interfaces' modelIdentifier ("" when absent)
  bool cs_needs_execution_tool = false, me_needs_execution_tool = false;
  bool cs_variable_step = false;  ///< canHandleVariableCommunicationStepSize
  std::vector<Variable> variables;
  std::vector<std::string> state_names;  ///< the continuous states, in the FMU's order
  std::size_t event_indicators = 0;
  std::optional<double> default_step_s;  ///< DefaultExperiment stepSize

  /// The variable of that name, or nullptr.
  const Variable* find(const std::string& name) const noexcept;
};

/// Parses the text of a modelDescription.xml; `where` names it in errors, which are
/// std::runtime_error naming the line and attribute at fault.
Description parse_description(const std::string& xml, const std::string& where);

}  // namespace vmsim::fmi
