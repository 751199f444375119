#include "hal/human/human_source.h"

#include <algorithm>
#include <cmath>

#include "generated/plant/plant_signals.h"

namespace vmsim::hal {

HumanSource::HumanSource(const Config& config) : cfg_(config), rng_(config.seed) {
  // Ring of the last delay/period observations (+1: the newest); sized here, never in poll().
  const auto n = static_cast<size_t>(std::lround(std::max(0.0, cfg_.delay_s) / cfg_.period_s)) + 1;
  fifo_.assign(n, {0, 0, 0, 0, 0});
}

bool HumanSource::open() {
  status_.connected = true;
  return true;
}

ChannelSet HumanSource::channels() const noexcept {
  ChannelSet c;
  for (int a = 0; a < 4; ++a) c.add(static_cast<Channel>(static_cast<int>(Channel::axis0) + a));
  return c;
}

std::vector<std::string> HumanSource::observed_signals() const {
  // Order of Obs. The preview reference: the hidden obstacle appears d_reveal ahead (road task).
  namespace out = gen::plant::signals::out;
  return {"road.active",
          "err.vehicle_lateral_m",
          "err.heading_rad",
          "err.steer_rad",
          "err.ee_lateral_preview_m",
          std::string(out::joint_slew_rad),
          std::string(out::tool_reach_m),
          "automation.design?"};
}

void HumanSource::observe(const double* values) noexcept {
  for (int i = 0; i < kNumObs; ++i) obs_[static_cast<size_t>(i)] = values[i];
}

const SourceStatus& HumanSource::poll(double now_s, OperatorInputs& out) noexcept {
  (void)now_s;
  ++status_.frames;
  out.valid = true;
  for (int a = 0; a < 4; ++a) out.axes[static_cast<size_t>(a)] = 0.0;

  // What it sees now goes into the delay line; it acts on the oldest entry.
  double e_ee = obs_[kEE];
  if (cfg_.observation_noise_m > 0) e_ee += cfg_.observation_noise_m * normal_(rng_);
  fifo_[head_] = {obs_[kActive], obs_[kE1], obs_[kEpsi], obs_[kDelta], e_ee};
  head_ = (head_ + 1) % fifo_.size();
  filled_ = std::min(filled_ + 1, fifo_.size());
  const auto& seen = fifo_[filled_ < fifo_.size() ? 0 : head_];
  const bool active = filled_ == fifo_.size() && seen[0] > 0.5 && obs_[kActive] > 0.5;
  for (double v : seen) {
    if (!std::isfinite(v)) {
      ++status_.rejected;
      return status_;  // a non-finite observation: hands off (neutral) this period
    }
  }

  double u = 0.0;
  if (active) {
    const double d = obs_[kDesign];
    const int partner = d == 1.0 ? kNonCooperative : d == 2.0 ? kCooperative : kNone;
    const auto& K = cfg_.gains[static_cast<size_t>(partner)];
    if (partner == kNone) {
      u = -K[0] * seen[4];
    } else {
      const double z = seen[4] - seen[1] - cfg_.ee_ahead_m * seen[2];
      u = -(K[0] * seen[1] + K[1] * seen[2] + K[2] * seen[3] + K[3] * z);
    }
    u = std::clamp(u, -cfg_.max_speed_mps, cfg_.max_speed_mps);
  }
  // Neuromuscular lag, then motor noise (only while it works).
  const double a = cfg_.lag_s > 0 ? 1.0 - std::exp(-cfg_.period_s / cfg_.lag_s) : 1.0;
  u_lag_ += a * (u - u_lag_);
  double u_out = u_lag_;
  if (active && cfg_.motor_noise_mps > 0) u_out += cfg_.motor_noise_mps * normal_(rng_);

  // Joystick: lateral speed (vehicle frame, + left) = reach speed * sin(slew) with the slew held.
  const double sin_slew = std::sin(obs_[kSlew]);
  if (!active || std::abs(sin_slew) < 0.2 || !std::isfinite(sin_slew)) return status_;
  double reach_rate = u_out / sin_slew;
  const double reach = obs_[kReach];
  if ((reach >= cfg_.reach_max_m && reach_rate > 0) || (reach <= cfg_.reach_min_m && reach_rate < 0)) {
    reach_rate = 0.0;  // it keeps the arm inside its working range
  }
  double axis = std::clamp(reach_rate / cfg_.reach_speed_mps, -cfg_.axis_max, cfg_.axis_max);
  if (std::abs(axis) < cfg_.dead_band) axis = 0.0;
  out.axes[static_cast<size_t>(cfg_.reach_axis)] = axis;
  return status_;
}

bool HumanSource::save(StateWriter& w) const {
  w.f64s(obs_);
  w.u64(fifo_.size());
  for (const auto& row : fifo_) w.f64s(row);
  w.u64(head_);
  w.u64(filled_);
  w.f64(u_lag_);
  w.random(rng_);
  w.random(normal_);
  save_status(w, status_);
  return true;
}

void HumanSource::restore(StateReader& r) {
  r.f64s(obs_, "the simulated human's observations");
  if (r.u64() != fifo_.size())
    throw CheckpointError("checkpoint: the simulated human has another delay here");
  for (auto& row : fifo_) r.f64s(row, "the simulated human's delay line");
  head_ = static_cast<size_t>(r.u64());
  filled_ = static_cast<size_t>(r.u64());
  u_lag_ = r.f64();
  r.random(rng_);
  r.random(normal_);
  restore_status(r, status_);
}

}  // namespace vmsim::hal
