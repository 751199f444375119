#pragma once

#include <cstdint>

/// What the driver feels on the wheel: the centring spring and damping the runtime synthesises
/// (mainline hid-lg4ff has only a constant force and a coarse auto-centre, no spring or damper)
/// plus the automation's shared-control torque. Pure functions, allocation-free.
namespace vmsim::hal {

/// Parameters of the steering feel. Defaults are [A] assumptions for a Logitech G29 class wheel;
/// tune them on the rig.
struct SteeringFeel {
  double stiffness_Nm_per_rad = 0.35;  ///< [N m/rad] centring spring [A]
  double damping_Nm_s_per_rad = 0.04;  ///< [N m s/rad] viscous damping [A]
  double device_max_torque_Nm = 2.2;   ///< [N m] the wheel's full force (G29 about 2.2 N m [A])
  double max_command = 1.0;            ///< [1] clamp of the normalised command, 0..1
};

/// Total wheel torque as a command for OperatorFeedback::steering_torque, normalised to -1..1 of
/// the device's full force, positive turning the wheel left:
///   tau = -k (theta - theta0) - c theta_dot + tau_automation,   command = tau / tau_max (clamped).
/// wheel_angle_rad and wheel_rate_radps positive to the left; automation_torque_Nm is what the
/// shared controller wants the driver to feel (positive to the left). Non-finite inputs give 0.
double steering_torque_command(const SteeringFeel& p, double wheel_angle_rad, double wheel_rate_radps,
                               double automation_torque_Nm, double centre_angle_rad = 0.0) noexcept;

/// A wheel-rate estimate from successive wheel angles: finite difference through a first-order
/// low-pass (time constant tau_s), so the damping term does not amplify 16-bit encoder steps.
class WheelRateEstimator {
 public:
  explicit WheelRateEstimator(double tau_s = 0.01) : tau_s_(tau_s) {}
  /// Returns the rate [rad/s] after the sample (angle [rad] at time now_s [s]).
  double update(double angle_rad, double now_s) noexcept;
  void reset() noexcept {
    primed_ = false;
    rate_ = 0.0;
  }

 private:
  double tau_s_;
  double last_angle_ = 0.0;
  double last_s_ = 0.0;
  double rate_ = 0.0;
  bool primed_ = false;
};

/// An FF_CONSTANT effect's level and direction for a normalised command (-1..1, + left).
/// ff-memless applies x = sin(direction) * level, so direction 0 would give no force at all:
/// the direction is 0x4000 (90 degrees, +X) or 0xC000 with `invert` [S: ff-memless.c].
struct ConstantForce {
  std::int16_t level = 0;
  std::uint16_t direction = 0x4000;
};
ConstantForce constant_force(double command, bool invert) noexcept;

/// 0..1 -> 0..0xFFFF (FF_GAIN, FF_AUTOCENTER, rumble magnitudes), clamped.
std::uint16_t ff_magnitude(double x01) noexcept;

}  // namespace vmsim::hal
