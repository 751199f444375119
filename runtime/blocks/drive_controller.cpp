#include "runtime/blocks/drive_controller.h"

#include <algorithm>

namespace vmsim {

void DriveController::connect(const SignalBus& bus) {
  steer_in_ = bus.require("operator.steering_wheel_angle_rad", "drive");
  throttle_ = bus.require("operator.throttle", "drive");
  brake_ = bus.require("operator.brake", "drive");
  if (cfg_.mode == Mode::kSpeed) {
    ref_ = bus.require("ref." + cfg_.reference, "drive (speed mode)");
    speed_ = bus.require(cfg_.speed_signal, "drive (speed mode)");
  } else if (cfg_.mode == Mode::kAutomation) {
    steer_in_ = bus.require("automation.steering_wheel_angle_rad", "drive (automation mode)");
    ref_ = bus.require("automation.speed_mps", "drive (automation mode)");
    speed_ = bus.require(cfg_.speed_signal, "drive (automation mode)");
  }
}

void DriveController::declare(SignalBus& bus) {
  steer_out_ = bus.add("cmd.steering_wheel_angle_rad", "rad", "drive");
  const char* wheels[4] = {"fl", "fr", "rl", "rr"};
  for (size_t w = 0; w < 4; ++w) {
    drive_[w] = bus.add(std::string("cmd.drive_torque_") + wheels[w] + "_Nm", "N m", "drive");
    brake_out_[w] = bus.add(std::string("cmd.brake_torque_") + wheels[w] + "_Nm", "N m", "drive");
  }
}

void DriveController::step(TaskIo& io) noexcept {
  const double pedal = std::clamp(io.read(brake_), 0.0, 1.0);
  double total = 0.0;
  if (cfg_.mode == Mode::kPedals) {
    total = std::clamp(io.read(throttle_), 0.0, 1.0) * cfg_.max_drive_torque_Nm;
  } else if (pedal > 0.0) {
    integral_m_ = 0.0;  // braking: the speed loop lets go
  } else {
    const double e = io.read(ref_) - io.read(speed_);
    integral_m_ = std::clamp(integral_m_ + e * io.period_s(), -cfg_.integral_limit_m, cfg_.integral_limit_m);
    total = std::clamp(cfg_.kp_Nm_per_mps * e + cfg_.ki_Nm_per_m * integral_m_, cfg_.min_drive_torque_Nm,
                       cfg_.max_drive_torque_Nm);
  }
  if (pedal > 0.0 && cfg_.mode != Mode::kPedals) total = 0.0;
  const int driven = (cfg_.front_drive ? 2 : 0) + (cfg_.rear_drive ? 2 : 0);
  const double per_wheel = driven > 0 ? total / driven : 0.0;
  io.write(steer_out_, io.read(steer_in_));
  for (size_t w = 0; w < 4; ++w) {
    const bool front = w < 2;
    io.write(drive_[w], (front ? cfg_.front_drive : cfg_.rear_drive) ? per_wheel : 0.0);
    io.write(brake_out_[w], pedal * cfg_.max_brake_torque_Nm);
  }
}

bool DriveController::save(StateWriter& w) const {
  w.f64(integral_m_);
  return true;
}

void DriveController::restore(StateReader& r) { integral_m_ = r.f64(); }

}  // namespace vmsim
