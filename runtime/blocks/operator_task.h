#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hal/operator.h"
#include "runtime/blocks/operator_channels.h"
#include "runtime/scenario/channel.h"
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
    std::unique_ptr<hal::OperatorSource> source;
  };
  OperatorTask(std::vector<NamedSource> sources, std::array<ChannelAssignment, kOperatorChannels> channels);

  std::string_view name() const noexcept override { return "operator"; }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override;
  /// Opens the sources (non-RT); a source that fails to open keeps trying through poll().
  void start() override;
  void step(TaskIo& io) noexcept override;
  void finish() noexcept override;

  const std::vector<NamedSource>& sources() const noexcept { return sources_; }

 private:
  std::vector<NamedSource> sources_;
  std::vector<hal::OperatorInputs> polled_;
  std::vector<char> valid_;
  std::array<ChannelAssignment, kOperatorChannels> channels_;
  std::array<SignalId, kOperatorChannels> ids_{};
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

 private:
  std::vector<Reference> refs_;
  std::vector<SignalId> ids_;
};

}  // namespace vmsim
