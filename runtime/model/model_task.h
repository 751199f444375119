#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/integrate/integrator.h"
#include "runtime/model/equilibrium.h"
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

class BatchGroup;

/// A generated model as a scheduler task. Each run, in Embedded Coder's order: read its inputs
/// from the bus, compute and write its outputs at t, then advance the states to t + period
/// (continuous models: integrate; discrete models: their update, once per sample time). With the
/// baked solver the task calls the generated step (ModelInfo::step_raw) once per baked step, whose
/// first stage also gives the outputs; otherwise the outputs, then the runtime's integrator.
///
/// Outputs go on the bus under their own names (e.g. `chassis_vx_B_mps`). An input reads, in
/// this order: the bus signal connect_input() named (times a gain, plus an offset), else a signal
/// `cmd.<input name>` when one exists (what controllers write), else a signal of the input's own
/// name that another task writes (another model's output: the arm controller's `valve_cmd_boom`
/// feeds the plant's), else holds its value (the generated default or a value set before).
///
/// Non-finite guard: when a state turns NaN or Inf the task fails the run. failure() replays that
/// step from its saved start (same parameters and inputs) substep by substep and stage by stage,
/// and names the state that went non-finite first in time (its derivative in an integrator stage,
/// or its value when finite derivatives overflowed it), with the stage, the inputs of the step and
/// the largest derivatives there. The loop only copies the states at the start of each step and
/// checks the result for finiteness; the replay runs when the report is asked for.
class ModelTask final : public Task {
 public:
  /// `period_s` is the task's period (to check a baked step or a discrete sample time against).
  /// Throws std::invalid_argument when the baked step does not divide it, the baked solver is
  /// unknown, or a discrete model's sample time is not the period.
  ModelTask(const gen::ModelInfo& info, const SolverChoice& solver, double period_s);

  std::string_view name() const noexcept override { return model_.name(); }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override;
  void step(TaskIo& io) noexcept override;
  std::string failure() const override;
  /// States, inputs and time (the runtime's integrators keep nothing between steps).
  bool save(StateWriter& w) const override;
  /// Its model instance is its own (a BatchGroup may advance it with other lanes).
  bool lockstep_safe() const override { return true; }
  void restore(StateReader& r) override;
  /// "<model>.<input>" of a held input.
  bool set_value(std::string_view name, double value) override;
  /// Solver and the source of every input.
  std::string describe() const override;
  /// An entry of "models": name, solver, substeps.
  void summarize(nlohmann::json& summary) const override;

  /// The model's data: set parameters, states and held inputs here before connect().
  ModelInstance& model() noexcept { return model_; }
  const ModelInstance& model() const noexcept { return model_; }
  /// Feeds model input `input` from gain * `signal` + offset (the signal is checked at connect()).
  void connect_input(const std::string& input, const std::string& signal, double gain = 1.0,
                     double offset = 0.0);
  /// Holds model input `input` at `value`: nothing the scenario wires (a controller's `cmd.`
  /// signal, another model's output of the same name) replaces it.
  void hold_input(const std::string& input, double value);
  /// A discrete model (update at its sample time) rather than a continuous one.
  bool discrete() const noexcept { return discrete_; }
  /// Effective solver (after resolving `baked`); meaningless for discrete models.
  Method method() const noexcept { return method_; }
  /// "rk4", "baked ode4", "discrete".
  std::string solver_name() const;
  int substeps() const noexcept { return substeps_; }
  /// Where each input comes from, "input <- signal" or "input = value" lines (for validate).
  std::string wiring() const;
  /// Records the static-equilibrium solve that made the initial state (for describe() and the summary).
  void set_initial(const EquilibriumResult& result) { initial_ = result; }
  /// The solve that made the initial state; not converged (and empty text) when it is as given.
  const EquilibriumResult& initial() const noexcept { return initial_; }

 private:
  friend class BatchGroup;
  // step() in three parts, the middle one alone or shared with the lanes of a BatchGroup
  void begin_step(double t0_s) noexcept;  // inputs from the bus, time, the states at the start
  void advance_alone(double t0_s, double dt_s) noexcept;
  void end_step(TaskIo& io, double t0_s, double dt_s) noexcept;  // outputs, time, the finiteness check

  ModelInstance model_;
  const SignalBus* bus_ = nullptr;  // the bus of connect(), read by begin_step()
  BatchGroup* group_ = nullptr;     // advances this task with other lanes; null: alone
  int lane_ = -1;
  std::unique_ptr<Integrator> integrator_;  // the runtime's solver; none when baked or discrete
  int substeps_;
  bool baked_;
  bool discrete_;
  Method method_ = Method::kEuler;
  struct ExplicitInput {
    int input;
    std::string signal;
    double gain, offset;
  };
  std::vector<ExplicitInput> explicit_inputs_;
  std::vector<char> held_;        // per model input: held by hold_input()
  std::vector<SignalId> in_ids_;  // per model input, -1 = held
  std::vector<std::string> in_names_;
  std::vector<double> in_gain_, in_offset_;
  std::vector<double> x_next_;     // discrete update
  std::vector<SignalId> out_ids_;  // per model output
  // failure diagnosis, captured in step() without formatting; failure() replays the step
  std::string diagnose() const;
  std::vector<double> x_start_;  // the states at the start of the current step
  int bad_state_ = -1;
  double bad_t0_ = 0.0, bad_t1_ = 0.0, bad_dt_ = 0.0;
  std::vector<double> bad_inputs_;
  std::vector<double> bad_x0_;  // the states at the start of the failed step
  EquilibriumResult initial_;
};

}  // namespace vmsim
