#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/integrate/integrator.h"
#include "runtime/model/model_instance.h"
#include "runtime/sched/task.h"

namespace vmsim {

/// How a model is advanced: the runtime's own integrator with N inner steps per tick, or the
/// solver the model's code generation baked in (its baked_solver at its baked_step_s).
struct SolverChoice {
  bool baked = false;  ///< true: the model's baked-in solver and step; method/substeps unused
  Method method = Method::kRk4;
  int substeps = 1;  ///< inner steps per task period (>= 1)
};

/// A generated model as a scheduler task. Each run, in Embedded Coder's order: read its inputs
/// from the bus, compute and write its outputs at t, then advance the states to t + period.
///
/// Outputs go on the bus under their own names (e.g. `chassis_vx_B_mps`). An input reads, in
/// this order: the bus signal connect_input() named, else a signal `cmd.<input name>` when one
/// exists (what controllers write), else holds its value (the generated default or set_input()).
///
/// Non-finite guard: when a state turns NaN or Inf the task fails the run; failure() names the
/// state, the time and the inputs of that step.
class ModelTask final : public Task {
 public:
  /// `period_s` is the task's period (to check a baked step against). Throws std::invalid_argument
  /// when the baked step does not divide it or the baked solver is unknown.
  ModelTask(const gen::ModelInfo& info, const SolverChoice& solver, double period_s);

  std::string_view name() const noexcept override { return model_.name(); }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override;
  void step(TaskIo& io) noexcept override;
  std::string failure() const override;

  /// The model's data: set parameters, states and held inputs here before connect().
  ModelInstance& model() noexcept { return model_; }
  /// Feeds model input `input` from bus signal `signal` (checked at connect()).
  void connect_input(const std::string& input, const std::string& signal);
  /// Effective solver (after resolving `baked`).
  Method method() const noexcept { return integrator_->method(); }
  int substeps() const noexcept { return substeps_; }
  /// Where each input comes from, "input <- signal" or "input = value" lines (for validate).
  std::string wiring() const;

 private:
  ModelInstance model_;
  std::unique_ptr<Integrator> integrator_;
  int substeps_;
  bool baked_;
  std::vector<std::pair<int, std::string>> explicit_inputs_;
  std::vector<SignalId> in_ids_;  // per model input, -1 = held
  std::vector<std::string> in_names_;
  std::vector<SignalId> out_ids_;  // per model output
  // failure diagnosis, captured in step() without formatting
  int bad_state_ = -1;
  double bad_t0_ = 0.0, bad_t1_ = 0.0;
  std::vector<double> bad_inputs_;
};

}  // namespace vmsim
