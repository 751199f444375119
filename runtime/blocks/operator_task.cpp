#include "runtime/blocks/operator_task.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace vmsim {

OperatorTask::OperatorTask(std::vector<NamedSource> sources, Channels channels)
    : sources_(std::move(sources)), channels_(std::move(channels)) {
  polled_.resize(sources_.size());
  valid_.resize(sources_.size(), 0);
}

void OperatorTask::declare(SignalBus& bus) {
  for (size_t i = 0; i < hal::kOperatorChannels.size(); ++i) {
    ids_[i] = bus.add(std::string("operator.") + hal::kOperatorChannels[i].name,
                      hal::kOperatorChannels[i].unit, "operator");
  }
}

void OperatorTask::connect(const SignalBus& bus) {
  observed_.assign(sources_.size(), {});
  size_t most = 0;
  for (size_t s = 0; s < sources_.size(); ++s) {
    for (std::string name : sources_[s].source->observed_signals()) {
      const bool optional = !name.empty() && name.back() == '?';
      if (optional) name.pop_back();
      observed_[s].push_back(optional ? bus.find(name)
                                      : bus.require(name, "operator source '" + sources_[s].name + "'"));
    }
    most = std::max(most, observed_[s].size());
  }
  observed_values_.assign(most, 0.0);
  automation_torque_ = bus.find("automation.steering_torque_Nm");
}

void OperatorTask::start() {
  for (auto& s : sources_) {
    if (!s.source->open()) {
      std::fprintf(
          stderr, "vmsim: operator source '%s' (%s) did not open: %s; it keeps retrying\n", s.name.c_str(),
          std::string(s.source->name()).c_str(),
          *s.source->status().last_fault != '\0' ? s.source->status().last_fault : "no reason reported");
    }
  }
}

void OperatorTask::step(TaskIo& io) noexcept {
  const double t = io.t_s();
  bool all_valid = true;
  for (size_t s = 0; s < sources_.size(); ++s) {
    if (!observed_[s].empty()) {
      for (size_t k = 0; k < observed_[s].size(); ++k) {
        const SignalId id = observed_[s][k];
        observed_values_[k] = id >= 0 ? io.read(id) : std::nan("");
      }
      sources_[s].source->observe(observed_values_.data());
    }
    sources_[s].source->poll(t, polled_[s]);
    valid_[s] = polled_[s].valid ? 1 : 0;
  }
  for (int i = 0; i < hal::kValidChannel; ++i) {
    ChannelAssignment& c = channels_[static_cast<size_t>(i)];
    double v;
    if (c.source >= 0) {
      const auto s = static_cast<size_t>(c.source);
      v = valid_[s] ? hal::operator_channel(polled_[s], c.source_channel) : 0.0;
      all_valid = all_valid && valid_[s];
    } else {
      v = c.function.value(t);
    }
    io.write(ids_[static_cast<size_t>(i)], v);
  }
  io.write(ids_[hal::kValidChannel], all_valid ? 1.0 : 0.0);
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

namespace {

void save_inputs(StateWriter& w, const hal::OperatorInputs& in) {
  for (size_t c = 0; c < hal::kOperatorChannels.size(); ++c)
    w.f64(hal::operator_channel(in, static_cast<int>(c)));
}

void restore_inputs(StateReader& r, hal::OperatorInputs& in) {
  for (size_t c = 0; c < hal::kOperatorChannels.size(); ++c)
    hal::set_operator_channel(in, static_cast<int>(c), r.f64());
}

}  // namespace

bool OperatorTask::save(StateWriter& w) const {
  for (size_t s = 0; s < sources_.size(); ++s) {
    w.tag(sources_[s].name);
    if (!sources_[s].source->save(w)) return false;
    save_inputs(w, polled_[s]);
  }
  for (const auto& c : channels_) c.function.save(w);
  return true;
}

void OperatorTask::restore(StateReader& r) {
  for (size_t s = 0; s < sources_.size(); ++s) {
    r.tag(sources_[s].name);
    sources_[s].source->restore(r);
    restore_inputs(r, polled_[s]);
  }
  for (auto& c : channels_) c.function.restore(r);
}

std::string OperatorTask::save_refusal() const {
  StateWriter w;
  for (const auto& s : sources_) {
    if (!s.source->save(w)) {
      return "operator source '" + s.name + "' (" +
             (s.kind.empty() ? std::string(s.source->name()) : s.kind) +
             ") cannot be rewound: a device or a network peer has no state to restore";
    }
  }
  return Task::save_refusal();
}

bool OperatorTask::lockstep_safe() const {
  StateWriter w;
  for (const auto& s : sources_)
    if (!s.source->save(w)) return false;
  return true;
}

bool OperatorTask::set_value(std::string_view name, double value) {
  constexpr std::string_view prefix = "operator.";
  if (name.substr(0, prefix.size()) != prefix) return false;
  const int i = hal::operator_channel_index(name.substr(prefix.size()));
  if (i < 0) return false;
  if (i == hal::kValidChannel)
    throw std::invalid_argument("set operator.valid: it is computed from the sources");
  const auto& info = hal::kOperatorChannels[static_cast<size_t>(i)];
  if (value < info.lo || value > info.hi) {
    throw std::invalid_argument("set " + std::string(name) + ": " + std::to_string(value) + " is outside [" +
                                std::to_string(info.lo) + ", " + std::to_string(info.hi) + "]");
  }
  ChannelAssignment& c = channels_[static_cast<size_t>(i)];
  c.source = -1;
  c.function = ChannelFunction::constant(value);
  return true;
}

void OperatorTask::summarize(nlohmann::json& summary) const {
  for (const auto& s : sources_) {
    const auto& st = s.source->status();
    summary["operator_sources"].push_back({{"name", s.name},
                                           {"kind", s.kind.empty() ? std::string(s.source->name()) : s.kind},
                                           {"connected", st.connected},
                                           {"fault", st.fault},
                                           {"frames", st.frames},
                                           {"rejected", st.rejected},
                                           {"timeouts", st.timeouts},
                                           {"reconnects", st.reconnects},
                                           {"last_fault", st.last_fault}});
  }
}

bool ReferenceTask::save(StateWriter& w) const {
  for (const auto& r : refs_) r.function.save(w);
  return true;
}

void ReferenceTask::restore(StateReader& r) {
  for (auto& ref : refs_) ref.function.restore(r);
}

bool ReferenceTask::set_value(std::string_view name, double value) {
  for (auto& r : refs_) {
    if (name.size() == r.name.size() + 4 && name.substr(0, 4) == "ref." && name.substr(4) == r.name) {
      r.function = ChannelFunction::constant(value);
      return true;
    }
  }
  return false;
}

}  // namespace vmsim
