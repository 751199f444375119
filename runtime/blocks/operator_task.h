#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hal/operator.h"
#include "runtime/core/channel_function.h"
#include "runtime/sched/task.h"

namespace vmsim {

/// Where one operator channel comes from.
struct ChannelAssignment {
  int source = -1;          ///< index into the sources, or -1 for `function`
  int source_channel = -1;  ///< channel of that source to take
  ChannelFunction function = ChannelFunction::constant(0.0);
};

/// Operator input: polls every operator source (hal::OperatorSource: devices, the simulated human,
/// replay) and writes the channels `operator.steering_wheel_angle_rad`, `operator.throttle`, ...
/// `operator.axis0..7`, `operator.buttons`, `operator.valid`, each from its assigned source or
/// function. A channel taken from a source whose inputs are not valid goes neutral (0), as
/// hal/operator.h asks. After polling it sends every source the feedback: the automation's
/// shared-control wheel torque `automation.steering_torque_Nm` [N m] when some task writes it, to
/// which a rig adds its centring feel (hal::Rig).
class OperatorTask final : public Task {
 public:
  struct NamedSource {
    std::string name;
    std::string kind;  ///< the scenario's `kind:` of the source
    std::unique_ptr<hal::OperatorSource> source;
  };
  using Channels = std::array<ChannelAssignment, hal::kOperatorChannels.size()>;
  OperatorTask(std::vector<NamedSource> sources, Channels channels);

  std::string_view name() const noexcept override { return "operator"; }
  void declare(SignalBus& bus) override;
  /// Looks up the signals the sources observe (hal::OperatorSource::observed_signals).
  void connect(const SignalBus& bus) override;
  /// Opens the sources (non-RT); a source that fails to open keeps trying through poll().
  void start() override;
  void step(TaskIo& io) noexcept override;
  void finish() noexcept override;
  /// The sources' states, the channel functions and what was polled last; refused when a source
  /// cannot save its state (a device, a DDS reader).
  bool save(StateWriter& w) const override;
  void restore(StateReader& r) override;
  /// Names the first source that cannot save its state.
  std::string save_refusal() const override;
  /// When every source can save its state: a simulated human or a replay, none of them a device or
  /// a network reader.
  bool lockstep_safe() const override;
  /// `operator.<channel>`: the channel holds that value from now on, whatever its source was.
  bool set_value(std::string_view name, double value) override;
  /// An entry of "operator_sources" per source: its health and counters.
  void summarize(nlohmann::json& summary) const override;

  const std::vector<NamedSource>& sources() const noexcept { return sources_; }

 private:
  std::vector<NamedSource> sources_;
  std::vector<hal::OperatorInputs> polled_;
  std::vector<char> valid_;
  Channels channels_;
  std::array<SignalId, hal::kOperatorChannels.size()> ids_{};
  std::vector<std::vector<SignalId>> observed_;  // per source; -1: optional and absent
  std::vector<double> observed_values_;
  SignalId automation_torque_ = -1;  // optional input
};

/// Scripted references (`ref.<name>`), e.g. a speed profile for a controller.
class ReferenceTask final : public Task {
 public:
  struct Reference {
    std::string name;
    std::string unit;
    ChannelFunction function;
  };
  explicit ReferenceTask(std::vector<Reference> refs) : refs_(std::move(refs)) {}
  std::string_view name() const noexcept override { return "reference"; }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus&) override {}
  void step(TaskIo& io) noexcept override;
  bool save(StateWriter& w) const override;
  bool lockstep_safe() const override { return true; }
  void restore(StateReader& r) override;
  /// `ref.<name>`: the reference holds that value from now on.
  bool set_value(std::string_view name, double value) override;

 private:
  std::vector<Reference> refs_;
  std::vector<SignalId> ids_;
};

}  // namespace vmsim
