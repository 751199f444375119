#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "vmsim_model.h"

/// How vmsim's generated models appear as FMUs: value references, variable names, the solver
/// enumeration and the instantiation token. Shared by the FMU binaries and `vmsim fmu export`,
/// so the model description and the binary agree by construction.
namespace vmsim::fmi {

/// Value references: one range per kind of variable, index within the model's table added.
inline constexpr std::uint32_t kVrTime = 0;
inline constexpr std::uint32_t kVrState = 100000;
inline constexpr std::uint32_t kVrDerivative = 200000;
inline constexpr std::uint32_t kVrInput = 300000;
inline constexpr std::uint32_t kVrOutput = 400000;
inline constexpr std::uint32_t kVrParam = 500000;
inline constexpr std::uint32_t kVrSolver = 600000;      ///< structural: the Co-Simulation integrator
inline constexpr std::uint32_t kVrSolverStep = 600001;  ///< structural: its fixed step [s]
inline constexpr std::uint32_t kVrRange = 100000;

/// The Co-Simulation solvers, as the values of the enumeration type "Solver" (1-based).
inline constexpr const char* kSolverNames[] = {"euler", "heun", "rk3", "rk4", "dopri5", "rosenbrock"};
inline constexpr int kNumSolvers = 6;
inline constexpr int kDefaultSolver = 4;            ///< rk4
inline constexpr double kDefaultSolverStep = 5e-4;  ///< [s] the runtime's base period

/// A state is "state.<name>" (states and outputs may share names), its derivative "der(state.<name>)".
inline std::string state_variable_name(const char* name) { return std::string("state.") + name; }
inline std::string derivative_variable_name(const char* name) {
  return "der(state." + std::string(name) + ")";
}

namespace detail {
inline std::uint64_t fnv(std::uint64_t h, const char* s) noexcept {
  for (; *s; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 1099511628211ull;
  return (h ^ 0xffu) * 1099511628211ull;
}
inline std::uint64_t fnv(std::uint64_t h, double v) noexcept {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return fnv(h, buf);
}
}  // namespace detail

/// The FMU's GUID (FMI 2.0) / instantiation token (FMI 3.0): a hash of the model's tables (names,
/// units, defaults, ranges) and the FMI version, so a model description fits only its own binary.
inline std::string instantiation_token(const gen::ModelInfo& m, int fmi_version) {
  std::uint64_t a = 14695981039346656037ull, b = 1099511628211ull * 7u;
  auto add = [&](const char* s) {
    a = detail::fnv(a, s);
    b = detail::fnv(b ^ a, s);
  };
  add(m.name);
  add(fmi_version == 2 ? "fmi2" : "fmi3");
  for (int i = 0; i < m.num_states; ++i) add(m.states[i].name), add(m.states[i].unit);
  for (int i = 0; i < m.num_inputs; ++i) add(m.inputs[i].name), add(m.inputs[i].unit);
  for (int i = 0; i < m.num_outputs; ++i) add(m.outputs[i].name), add(m.outputs[i].unit);
  for (int i = 0; i < m.num_params; ++i) {
    add(m.params[i].name), add(m.params[i].unit);
    a = detail::fnv(a, m.params[i].default_value);
    b = detail::fnv(b, m.params[i].min_value);
    b = detail::fnv(b, m.params[i].max_value);
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>((a >> 16) & 0xffffu), static_cast<unsigned>(a & 0xffffu),
                static_cast<unsigned>(b >> 48), static_cast<unsigned long long>(b & 0xffffffffffffull));
  return buf;
}

}  // namespace vmsim::fmi
