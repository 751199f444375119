#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/integrate/integrator.h"
#include "vmsim_model.h"

/// Wrapping generated models: their data as arrays, their signals by name.
namespace vmsim {

/// One instance of a generated model: parameters, inputs, states, outputs and time, with the
/// model's signal tables for lookup by name. Inputs are held constant over a step.
///
/// Storage is allocated once by the constructor; nothing on the step path allocates.
class ModelInstance final : public OdeRhs {
 public:
  /// Parameters and inputs take their generated defaults, states their initial values.
  explicit ModelInstance(const gen::ModelInfo& info);

  const gen::ModelInfo& info() const noexcept { return *info_; }
  std::string_view name() const noexcept { return info_->name; }

  std::span<double> states() noexcept { return x_; }
  std::span<const double> states() const noexcept { return x_; }
  std::span<double> inputs() noexcept { return u_; }
  std::span<const double> inputs() const noexcept { return u_; }
  /// The tunable parameters. After writing into them call params_changed() (set_param() does).
  std::span<double> params() noexcept {
    return std::span<double>(p_).first(static_cast<size_t>(info_->num_params));
  }
  std::span<const double> params() const noexcept {
    return std::span<const double>(p_).first(static_cast<size_t>(info_->num_params));
  }
  /// All parameter slots (the tunable values, then the derived ones) as the generated code reads them.
  std::span<const double> param_slots() const noexcept { return p_; }
  /// Recomputes the derived parameter values the generated code uses (non-RT).
  void params_changed() noexcept;
  /// Outputs as of the last compute_outputs().
  std::span<const double> outputs() const noexcept { return y_; }
  std::span<double> outputs() noexcept { return y_; }

  double time() const noexcept { return t_; }
  void set_time(double t_s) noexcept { t_ = t_s; }

  /// States to their initial values from the current parameters, time to 0, outputs computed.
  void reset() noexcept;
  /// Outputs from the current states, inputs and parameters.
  void compute_outputs() noexcept;
  /// Continuous models: n base steps of the solver baked into the generated code
  /// (ModelInfo::step_raw, baked_step_s each) from time(), with the outputs at time() from the first
  /// step's first stage (no separate outputs call); time advances by n * baked_step_s.
  void baked_steps(int n) noexcept;

  // OdeRhs: the model's own derivatives with the current inputs and parameters.
  int size() const noexcept override { return info_->num_states; }
  void derivatives(double t, const double* x, double* dx) noexcept override;
  /// The generated Jacobian d dx / d x (row-major), false for a model without one.
  bool jacobian(double t, const double* x, double* jx) noexcept override;

  /// Index of a signal by name, or -1.
  int state_index(std::string_view name) const noexcept;
  int input_index(std::string_view name) const noexcept;
  int output_index(std::string_view name) const noexcept;
  int param_index(std::string_view name) const noexcept;

  /// Index by name; throws std::invalid_argument naming the model, the kind and close matches.
  int require_state(std::string_view name) const;
  int require_input(std::string_view name) const;
  int require_output(std::string_view name) const;
  int require_param(std::string_view name) const;

  double output(std::string_view name) const { return y_[static_cast<size_t>(require_output(name))]; }
  double state(std::string_view name) const { return x_[static_cast<size_t>(require_state(name))]; }
  void set_input(std::string_view name, double v) { u_[static_cast<size_t>(require_input(name))] = v; }
  /// Sets a parameter by name; throws std::invalid_argument for an unknown name or a value outside
  /// the parameter's range (the message names both, see param_range_error()).
  void set_param(std::string_view name, double v);
  /// "" when `value` lies in the range of parameter `index`, else a message naming the parameter,
  /// the value and the range, e.g. "boom_mass_kg = 0 kg is outside its range (0, inf) kg".
  std::string param_range_error(int index, double value) const;
  void set_state(std::string_view name, double v) { x_[static_cast<size_t>(require_state(name))] = v; }

  /// Index of the first non-finite state, or -1.
  int first_nonfinite_state() const noexcept;

 private:
  const gen::ModelInfo* info_;
  std::vector<double> x_, u_, p_, y_;
  std::vector<double> ju_;  // d dx / d u, which jacobian() computes alongside
  double t_ = 0.0;
};

/// A parameter's range in interval notation: "(0, inf)", "[0, 1]", "[-3.1416, 3.1416]" (in its unit).
std::string format_range(const gen::ParamInfo& p);
/// "" when `value` lies in p's range, else "<name> = <value> <unit> is outside its range <range> <unit>".
std::string param_range_error(const gen::ParamInfo& p, double value);

/// Lists "name [unit]  description" lines of a signal table (for `vmsim models`).
std::string describe_signals(const gen::SignalInfo* s, int n);

/// The generated models linked into this build.
std::span<const gen::ModelInfo* const> builtin_models() noexcept;
/// A built-in model by name, or nullptr.
const gen::ModelInfo* find_model(std::string_view name) noexcept;

}  // namespace vmsim
