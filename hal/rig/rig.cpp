#include "hal/rig/rig.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "hal/mapping.h"

namespace vmsim::hal {

std::unique_ptr<OperatorSource> make_source(const SourceConfig& config) {
  return std::visit(
      [](const auto& c) -> std::unique_ptr<OperatorSource> {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, evdev::EvdevSourceConfig>) {
          return std::make_unique<evdev::EvdevSource>(c);
        } else if constexpr (std::is_same_v<T, can::CanSourceConfig>) {
          return std::make_unique<can::CanSource>(c);
        } else {
          return std::make_unique<replay::ReplaySource>(c);
        }
      },
      config);
}

const std::string& source_name(const SourceConfig& config) noexcept {
  return std::visit([](const auto& c) -> const std::string& { return c.name; }, config);
}

Rig::Rig(std::vector<std::unique_ptr<OperatorSource>> sources, std::optional<SteeringFeel> steering_feel)
    : sources_(std::move(sources)), feel_(steering_feel) {
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    const ChannelSet s = sources_[i]->channels();
    for (std::size_t j = 0; j < i; ++j) {
      const ChannelSet o = sources_[j]->channels();
      if ((s.analog & o.analog) || (s.buttons & o.buttons)) {
        throw std::invalid_argument("rig: sources '" + std::string(sources_[j]->name()) + "' and '" +
                                    std::string(sources_[i]->name()) +
                                    "' provide the same channel or button bit");
      }
    }
    channels_.analog |= s.analog;
    channels_.buttons |= s.buttons;
    observed_counts_.push_back(sources_[i]->observed_signals().size());
  }
}

std::vector<std::string> Rig::observed_signals() const {
  std::vector<std::string> all;
  for (const auto& src : sources_) {
    std::vector<std::string> names = src->observed_signals();
    all.insert(all.end(), std::make_move_iterator(names.begin()), std::make_move_iterator(names.end()));
  }
  return all;
}

void Rig::observe(const double* values) noexcept {
  std::size_t offset = 0;
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    if (observed_counts_[i] == 0) continue;
    sources_[i]->observe(values + offset);
    offset += observed_counts_[i];
  }
}

bool Rig::open() {
  bool all = true;
  status_ = SourceStatus{};
  for (auto& s : sources_) {
    if (s->open()) continue;
    // The first source that did not open says why (a rig's own status is empty before a poll).
    if (all) {
      status_.fault = true;
      status_.last_fault = s->status().last_fault;
    }
    all = false;
  }
  return all;
}

const SourceStatus& Rig::poll(double now_s, OperatorInputs& out) noexcept {
  SourceStatus agg;
  agg.connected = true;
  out.valid = true;
  bool steering_valid = false;
  for (auto& s : sources_) {
    OperatorInputs scratch;
    const SourceStatus& st = s->poll(now_s, scratch);
    const ChannelSet set = s->channels();
    if (set.has(Channel::steering_wheel_angle)) steering_valid = scratch.valid;
    for (int c = 0; c < kNumChannels; ++c) {
      const auto ch = static_cast<Channel>(c);
      if (set.has(ch)) channel_ref(out, ch) = scratch.valid ? channel_ref(scratch, ch) : 0.0;
    }
    out.buttons = (out.buttons & ~set.buttons) | (scratch.valid ? scratch.buttons & set.buttons : 0u);
    out.valid = out.valid && scratch.valid;
    agg.connected = agg.connected && st.connected;
    if (st.fault && !agg.fault) agg.last_fault = st.last_fault;
    agg.fault = agg.fault || st.fault;
    agg.frames += st.frames;
    agg.rejected += st.rejected;
    agg.timeouts += st.timeouts;
    agg.reconnects += st.reconnects;
    agg.error_frames += st.error_frames;
    agg.resyncs += st.resyncs;
  }
  status_ = agg;
  if (steering_valid) {
    wheel_angle_rad_ = out.steering_wheel_angle_rad;
    wheel_rate_radps_ = wheel_rate_.update(wheel_angle_rad_, now_s);
  } else {  // no trustworthy angle: no centring force pulling on a wheel we cannot see
    wheel_rate_.reset();
    wheel_angle_rad_ = wheel_rate_radps_ = 0.0;
  }
  return status_;
}

void Rig::apply_feedback(const OperatorFeedback& fb) noexcept {
  OperatorFeedback device = fb;
  if (feel_ && channels_.has(Channel::steering_wheel_angle)) {
    const double feel =
        steering_torque_command(*feel_, wheel_angle_rad_, wheel_rate_radps_, fb.automation_torque_Nm);
    device.steering_torque = std::clamp(fb.steering_torque + feel, -1.0, 1.0);
    device.centring_gain = 0.0;  // the runtime centres the wheel itself
  }
  for (auto& s : sources_) s->apply_feedback(device);
}

void Rig::close() noexcept {
  for (auto& s : sources_) s->close();
}

std::unique_ptr<Rig> make_rig(const RigConfig& config) {
  std::vector<std::unique_ptr<OperatorSource>> v;
  for (const auto& c : config.sources) v.push_back(make_source(c));
  return std::make_unique<Rig>(std::move(v), config.steering_feel);
}

bool Rig::save(StateWriter& w) const {
  for (const auto& s : sources_) {
    if (!s->save(w)) return false;
  }
  w.f64(wheel_angle_rad_);
  w.f64(wheel_rate_radps_);
  save_status(w, status_);
  return true;
}

void Rig::restore(StateReader& r) {
  for (auto& s : sources_) s->restore(r);
  wheel_angle_rad_ = r.f64();
  wheel_rate_radps_ = r.f64();
  restore_status(r, status_);
}

}  // namespace vmsim::hal
