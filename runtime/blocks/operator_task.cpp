#include "runtime/blocks/operator_task.h"

#include <cstdio>

namespace vmsim {

OperatorTask::OperatorTask(std::vector<NamedSource> sources,
                           std::array<ChannelAssignment, kOperatorChannels> channels)
    : sources_(std::move(sources)), channels_(std::move(channels)) {
  polled_.resize(sources_.size());
  valid_.resize(sources_.size(), 0);
}

void OperatorTask::declare(SignalBus& bus) {
  for (int i = 0; i < kOperatorChannels; ++i) {
    ids_[static_cast<size_t>(i)] =
        bus.add(std::string("operator.") + operator_channel_name(i), operator_channel_unit(i), "operator");
  }
}

void OperatorTask::connect(const SignalBus& bus) {
  automation_torque_ = bus.find("automation.steering_torque_Nm");
}

void OperatorTask::start() {
  for (auto& s : sources_) {
    if (!s.source->open()) {
      std::fprintf(stderr, "vmsim: operator source '%s' (%s) did not open: %s; it keeps retrying\n",
                   s.name.c_str(), std::string(s.source->name()).c_str(), s.source->status().last_fault);
    }
  }
}

void OperatorTask::step(TaskIo& io) noexcept {
  const double t = io.t_s();
  bool all_valid = true;
  for (size_t s = 0; s < sources_.size(); ++s) {
    sources_[s].source->poll(t, polled_[s]);
    valid_[s] = polled_[s].valid ? 1 : 0;
  }
  for (int i = 0; i < kOperatorChannels - 1; ++i) {
    ChannelAssignment& c = channels_[static_cast<size_t>(i)];
    double v;
    if (c.source >= 0) {
      const auto s = static_cast<size_t>(c.source);
      v = valid_[s] ? get_operator_channel(polled_[s], c.source_channel) : 0.0;
      all_valid = all_valid && valid_[s];
    } else {
      v = c.function.value(t);
    }
    io.write(ids_[static_cast<size_t>(i)], v);
  }
  io.write(ids_[kOperatorChannels - 1], all_valid ? 1.0 : 0.0);
  hal::OperatorFeedback fb;
  if (automation_torque_ >= 0) fb.automation_torque_Nm = io.read(automation_torque_);
  for (auto& s : sources_) s.source->apply_feedback(fb);
}

void OperatorTask::finish() noexcept {
  for (auto& s : sources_) s.source->close();
}

void ReferenceTask::declare(SignalBus& bus) {
  ids_.clear();
  for (const auto& r : refs_) ids_.push_back(bus.add("ref." + r.name, r.unit, "reference"));
}

void ReferenceTask::step(TaskIo& io) noexcept {
  for (size_t i = 0; i < refs_.size(); ++i) io.write(ids_[i], refs_[i].function.value(io.t_s()));
}

}  // namespace vmsim
