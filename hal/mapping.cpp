#include "hal/mapping.h"

#include <algorithm>
#include <cmath>

namespace vmsim::hal {

namespace {
double apply_dead_zone(double x, double dz) noexcept {
  const double a = std::fabs(x);
  if (a <= dz) return 0.0;
  return std::copysign((a - dz) / (1.0 - dz), x);
}
}  // namespace

double normalise(const AxisMapping& m, double raw) noexcept {
  if (!std::isfinite(raw)) return 0.0;
  double x = 0.0;
  if (m.unipolar) {
    // A device that reports no range (absinfo minimum == maximum) gives no reading: neutral, also
    // for an inverted pedal.
    if (!(m.max > m.min)) return 0.0;
    x = std::clamp((raw - m.min) / (m.max - m.min), 0.0, 1.0);
    if (m.invert) x = 1.0 - x;
    x = x <= m.dead_zone ? 0.0 : (x - m.dead_zone) / (1.0 - m.dead_zone);
  } else {
    // Piecewise linear around the calibrated centre: devices are rarely symmetric.
    if (raw >= m.center) {
      x = m.max > m.center ? (raw - m.center) / (m.max - m.center) : 0.0;
    } else {
      x = m.center > m.min ? (raw - m.center) / (m.center - m.min) : 0.0;
    }
    x = std::clamp(x, -1.0, 1.0);
    if (m.invert) x = -x;
    x = apply_dead_zone(x, m.dead_zone);
  }
  return x;
}

double AxisFilter::apply(double tau_s, double x, double now_s) noexcept {
  if (tau_s <= 0.0 || !primed_) {
    y_ = x;
    t_ = now_s;
    primed_ = true;
    return y_;
  }
  const double dt = now_s - t_;
  t_ = now_s;
  if (dt > 0.0) y_ += (x - y_) * (1.0 - std::exp(-dt / tau_s));  // exact for a held input
  return y_;
}

ChannelSet SourceMapping::channels() const noexcept {
  ChannelSet s;
  for (const auto& a : axes) s.add(a.map.target);
  for (const auto& b : buttons) s.buttons |= 1u << b.map.bit;
  return s;
}

void set_neutral(OperatorInputs& out, const ChannelSet& set) noexcept {
  for (int c = 0; c < kNumChannels; ++c) {
    if ((set.analog >> c) & 1u) channel_ref(out, static_cast<Channel>(c)) = 0.0;
  }
  out.buttons &= ~set.buttons;
}

}  // namespace vmsim::hal
