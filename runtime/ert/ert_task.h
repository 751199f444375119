#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/ert/ert_model.h"
#include "runtime/scenario/kinds.h"
#include "runtime/sched/task.h"

namespace vmsim::ert {

/// An Embedded Coder model as a scheduler task, like a ModelTask: each run reads its inputs from
/// the bus into ExtU, runs the model's base step `substeps()` times (period / base step; slower
/// rates at their hits), and writes the outputs of the first base step (the outputs at the tick's
/// time, as ModelTask does) to the bus under their signal names (prefix + signal).
///
/// Input wiring, in this order: the bus signal connect_input() named (gain * signal + offset),
/// else `cmd.<signal>` when it exists, else a signal of the input's own name written by another
/// task, else the value held (hold_input(), or 0).
///
/// The model is initialized in start() and terminated in finish(). A non-finite double or single
/// output fails the run; failure() names it and the time.
class ErtTask final : public Task {
 public:
  /// Throws std::invalid_argument when the model's base step does not divide `period_s` (or is
  /// longer than it): the message names both and what to choose instead (with `base_rate_hz`, the
  /// `rate:` that would run it).
  ErtTask(std::unique_ptr<ErtModel> model, std::string name, std::string prefix, double period_s,
          double base_rate_hz = 0.0);

  std::string_view name() const noexcept override { return name_; }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override;
  void start() override;
  void step(TaskIo& io) noexcept override;
  void finish() noexcept override;
  std::string failure() const override;
  /// The wiring (what `vmsim validate -v` prints).
  std::string describe() const override { return wiring(); }

  /// Feeds input `input` (field or signal name) from gain * `signal` + offset. Throws
  /// std::invalid_argument for an unknown input.
  void connect_input(const std::string& input, const std::string& signal, double gain = 1.0,
                     double offset = 0.0);
  /// Holds input `input` at `value`: nothing else drives it then (not a signal of its name, not
  /// cmd.<name>), unless connect_input() wires it.
  void hold_input(const std::string& input, double value);
  /// Model base steps per task run.
  int substeps() const noexcept { return substeps_; }
  ErtModel& model() noexcept { return *model_; }
  /// "input <- signal" / "input = value" lines and the solver note (for validate and tests).
  std::string wiring() const;

 private:
  int require_input(const std::string& input) const;
  void put(TaskIo& io, int output, double value) noexcept;  // writes, and guards floating outputs

  std::unique_ptr<ErtModel> model_;
  std::string name_, prefix_;
  int substeps_ = 1;
  struct Wire {
    int input;
    std::string signal;
    double gain, offset;
  };
  std::vector<Wire> wires_;
  std::vector<double> held_;
  std::vector<bool> held_given_;  // held by hold_input(): no default wiring
  std::vector<SignalId> in_ids_;
  std::vector<std::string> in_names_;
  std::vector<double> in_gain_, in_offset_;
  std::vector<SignalId> out_ids_;
  std::vector<int> tick_outputs_, step_end_outputs_;  // by Field::timing
  std::vector<double> step_end_values_;               // read after the last step, written at the next run
  std::vector<char> floating_;                        // per output: of a floating type (the non-finite guard)
  int bad_output_ = -1;
  double bad_value_ = 0.0, bad_t_ = 0.0;
};

/// The `rate:` value (YAML: "1000", "{period_s: 0.0015}") of the fastest rate of the base rate
/// `base_hz` at which a model with the fixed step `step_s` runs, or "" when there is none.
std::string rate_for_step(double step_s, double base_hz);

/// The schema of the `ert` task kind.
Schema ert_task_schema();
/// The scenario task kind `ert` (docs/ert.md): `{kind: ert, config: model.yaml, name, prefix, rate,
/// inputs}`.
BuiltTask make_ert_task(const ConfigNode& config, const BuildContext& context);

}  // namespace vmsim::ert
