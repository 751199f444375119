#include "hal/feedback.h"

#include <algorithm>
#include <cmath>

namespace vmsim::hal {

double steering_torque_command(const SteeringFeel& p, double wheel_angle_rad, double wheel_rate_radps,
                               double automation_torque_Nm, double centre_angle_rad) noexcept {
  const double tau = -p.stiffness_Nm_per_rad * (wheel_angle_rad - centre_angle_rad) -
                     p.damping_Nm_s_per_rad * wheel_rate_radps + automation_torque_Nm;
  if (!std::isfinite(tau) || !(p.device_max_torque_Nm > 0.0)) return 0.0;
  const double lim = std::clamp(p.max_command, 0.0, 1.0);
  return std::clamp(tau / p.device_max_torque_Nm, -lim, lim);
}

double WheelRateEstimator::update(double angle_rad, double now_s) noexcept {
  if (!std::isfinite(angle_rad)) return rate_;
  if (!primed_) {
    primed_ = true;
    last_angle_ = angle_rad;
    last_s_ = now_s;
    rate_ = 0.0;
    return rate_;
  }
  const double dt = now_s - last_s_;
  if (dt <= 0.0) return rate_;
  const double raw = (angle_rad - last_angle_) / dt;
  rate_ += (raw - rate_) * (tau_s_ > 0.0 ? 1.0 - std::exp(-dt / tau_s_) : 1.0);
  last_angle_ = angle_rad;
  last_s_ = now_s;
  return rate_;
}

ConstantForce constant_force(double command, bool invert) noexcept {
  ConstantForce f;
  const double c = std::isfinite(command) ? std::clamp(command, -1.0, 1.0) : 0.0;
  f.level = static_cast<std::int16_t>(std::lround(c * 32767.0));
  f.direction = invert ? 0xC000 : 0x4000;
  return f;
}

std::uint16_t ff_magnitude(double x01) noexcept {
  const double x = std::isfinite(x01) ? std::clamp(x01, 0.0, 1.0) : 0.0;
  return static_cast<std::uint16_t>(std::lround(x * 65535.0));
}

}  // namespace vmsim::hal
