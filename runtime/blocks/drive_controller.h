#pragma once

#include <array>
#include <string>

#include "generated/plant/plant_signals.h"
#include "runtime/sched/task.h"

namespace vmsim {

/// The vehicle's drive controller (a machine controller, 1 kHz by default): turns the operator's
/// pedals, or a speed reference, into wheel torques, and passes the steering wheel through.
///
/// Reads `operator.steering_wheel_angle_rad`, `operator.throttle`, `operator.brake` and, in speed
/// mode, `ref.<reference>` and the measured speed signal; in automation mode the automation's
/// `automation.steering_wheel_angle_rad` and `automation.speed_mps` instead of the wheel and the
/// reference. Writes `cmd.steering_wheel_angle_rad`,
/// `cmd.drive_torque_{fl,fr,rl,rr}_Nm` and `cmd.brake_torque_{fl,fr,rl,rr}_Nm`, which a model with
/// inputs of those names picks up (see ModelTask).
class DriveController final : public Task {
 public:
  enum class Mode {
    kPedals,     ///< drive torque = throttle * max_drive_torque_Nm
    kSpeed,      ///< PI on the speed reference; the brake pedal overrides it
    kAutomation  ///< steering from automation.steering_wheel_angle_rad, PI on automation.speed_mps
  };
  struct Config {
    Mode mode = Mode::kPedals;
    std::string reference = "speed_mps";  ///< reference name (ref.<name>) in speed mode
    std::string speed_signal{gen::plant::signals::out::chassis_vx_B_mps};  ///< measured forward speed
    double kp_Nm_per_mps = 4000.0;         ///< [N m/(m/s)] total over the driven wheels
    double ki_Nm_per_m = 800.0;            ///< [N m/m]
    double integral_limit_m = 20.0;        ///< [m] anti-windup clamp of the integral
    double max_drive_torque_Nm = 6000.0;   ///< [N m] total, split over the driven wheels
    double min_drive_torque_Nm = -3000.0;  ///< [N m] total (engine braking)
    double max_brake_torque_Nm = 4000.0;   ///< [N m] per wheel at full pedal
    bool front_drive = false, rear_drive = true;
  };

  explicit DriveController(const Config& config) : cfg_(config) {}
  std::string_view name() const noexcept override { return "drive"; }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override;
  void step(TaskIo& io) noexcept override;
  bool save(StateWriter& w) const override;
  bool lockstep_safe() const override { return true; }
  void restore(StateReader& r) override;

 private:
  Config cfg_;
  SignalId steer_in_ = -1, throttle_ = -1, brake_ = -1, ref_ = -1, speed_ = -1;
  SignalId steer_out_ = -1;
  std::array<SignalId, 4> drive_{}, brake_out_{};
  double integral_m_ = 0.0;
};

}  // namespace vmsim
