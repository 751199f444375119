#include "runtime/shared/shared_tasks.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "generated/plant/plant_signals.h"

namespace vmsim::shared {

void RoadTask::declare(SignalBus& bus) {
  const char* names[kNumOut][2] = {{"road.active", "1"},
                                   {"road.s_m", "m"},
                                   {"road.kappa_1pm", "1/m"},
                                   {"road.dkappa_1pm2", "1/m^2"},
                                   {"road.vehicle_lateral_m", "m"},
                                   {"road.ee_s_m", "m"},
                                   {"road.ee_lateral_m", "m"},
                                   {"road.ee_ahead_m", "m"},
                                   {"ref.vehicle_lateral_m", "m"},
                                   {"ref.ee_lateral_m", "m"},
                                   {"ref.ee_lateral_preview_m", "m"},
                                   {"err.vehicle_lateral_m", "m"},
                                   {"err.heading_rad", "rad"},
                                   {"err.steer_rad", "rad"},
                                   {"err.ee_lateral_m", "m"},
                                   {"err.ee_lateral_preview_m", "m"}};
  for (int i = 0; i < kNumOut; ++i) out_[static_cast<size_t>(i)] = bus.add(names[i][0], names[i][1], "road");
  if (!cfg_.obstacles.empty()) {
    obstacle_x_ = bus.add("obstacle.x_W_m", "m", "road");
    obstacle_y_ = bus.add("obstacle.y_W_m", "m", "road");
    obstacle_r_ = bus.add("obstacle.radius_m", "m", "road");
  }
}

void RoadTask::connect(const SignalBus& bus) {
  namespace out = gen::plant::signals::out;
  const std::string_view names[kNumIn] = {
      out::wheel_centre_rl_x_W_m, out::wheel_centre_rl_y_W_m,   out::wheel_centre_rr_x_W_m,
      out::wheel_centre_rr_y_W_m, out::chassis_yaw_rad,         out::tool_tip_x_W_m,
      out::tool_tip_y_W_m,        out::road_wheel_angle_fl_rad, out::road_wheel_angle_fr_rad};
  for (int i = 0; i < kNumIn; ++i) in_[static_cast<size_t>(i)] = bus.require(names[i], "road task");
}

void RoadTask::step(TaskIo& io) noexcept {
  auto in = [&](In i) { return io.read(in_[static_cast<size_t>(i)]); };
  auto out = [&](Out o, double v) { io.write(out_[static_cast<size_t>(o)], v); };
  const double yaw = in(kYaw);
  const double xr = 0.5 * (in(kXl) + in(kXr));
  const double yr = 0.5 * (in(kYl) + in(kYr));
  const Frenet v = road_.project(xr, yr, hint_vehicle_);
  const Frenet e = road_.project(in(kTx), in(kTy), hint_ee_);
  const double kappa = road_.curvature(v.s_m);
  const double e_psi = std::remainder(yaw - v.heading_rad, 2.0 * M_PI);
  const double delta = 0.5 * (in(kDfl) + in(kDfr));
  const double r_v = cfg_.vehicle_ref.at(v.s_m), r_e = cfg_.ee_ref.at(e.s_m);
  const double r_ep = cfg_.ee_ref.at(e.s_m + cfg_.preview_m);
  out(kActive, io.t_s() >= cfg_.settle_s ? 1.0 : 0.0);
  out(kS, v.s_m);
  out(kKappa, kappa);
  out(kDkappa, road_.curvature_slope(v.s_m));
  out(kVeh, v.lateral_m);
  out(kEeS, e.s_m);
  out(kEe, e.lateral_m);
  out(kEeAhead, (in(kTx)-xr) * std::cos(yaw) + (in(kTy)-yr) * std::sin(yaw));
  out(kRefV, r_v);
  out(kRefE, r_e);
  out(kRefEp, r_ep);
  out(kErrV, v.lateral_m - r_v);
  out(kErrPsi, e_psi);
  out(kErrSteer, delta - cfg_.wheelbase_m * kappa);
  out(kErrE, e.lateral_m - r_e);
  out(kErrEp, e.lateral_m - r_ep);
  if (obstacle_r_ >= 0) {
    const ObstacleView o = nearest_obstacle(road_, cfg_.obstacles, v.s_m, e.s_m);
    if (o.present) {
      io.write(obstacle_x_, o.x_W_m);
      io.write(obstacle_y_, o.y_W_m);
    }
    io.write(obstacle_r_, o.radius_m);
  }
}

control::ArmGameGains AutomationTask::design(const control::ArmGameModel& model,
                                             const control::HumanWeights& human,
                                             control::AutomationWeights weights, bool cooperative) {
  if (!cooperative) weights.q_ee = 0.0;  // non-cooperative: only its own reference
  return control::solve_arm_game(model, human, weights);
}

AutomationTask::AutomationTask(const Config& config)
    : cfg_(config), gains_(design(cfg_.model, cfg_.human, cfg_.weights, cfg_.cooperative)) {}

void AutomationTask::declare(SignalBus& bus) {
  steer_ = bus.add("automation.steering_wheel_angle_rad", "rad", "automation");
  speed_ = bus.add("automation.speed_mps", "m/s", "automation");
  design_ = bus.add("automation.design", "1", "automation", cfg_.cooperative ? 2.0 : 1.0);
  rate_ = bus.add("automation.steer_rate_radps", "rad/s", "automation");
}

void AutomationTask::connect(const SignalBus& bus) {
  active_ = bus.require("road.active", "automation");
  e1_ = bus.require("err.vehicle_lateral_m", "automation");
  epsi_ = bus.require("err.heading_rad", "automation");
  kappa_ = bus.require("road.kappa_1pm", "automation");
  dkappa_ = bus.require("road.dkappa_1pm2", "automation");
  ee_ = bus.require("err.ee_lateral_m", "automation");
  speed_in_ = bus.require(gen::plant::signals::out::chassis_vx_B_mps, "automation");
}

void AutomationTask::step(TaskIo& io) noexcept {
  const double dt = io.period_s();
  io.write(design_, cfg_.cooperative ? 2.0 : 1.0);
  if (io.read(active_) < 0.5) {
    io.write(steer_, 0.0);
    io.write(speed_, 0.0);
    io.write(rate_, 0.0);
    return;
  }
  v_ref_ = std::min(cfg_.speed_mps, v_ref_ + cfg_.accel_mps2 * dt);
  const double l = cfg_.model.wheelbase_m;
  const double e1 = io.read(e1_), epsi = io.read(epsi_);
  const double delta_t = delta_rad_ - l * io.read(kappa_);
  // z = e_E - e1 - x_m0 e_psi (the non-cooperative gain on z is zero).
  const double z = io.read(ee_) - e1 - cfg_.model.ee_ahead_m * epsi;
  const auto& K = gains_.K_automation;
  const double u = -(K(0) * e1 + K(1) * epsi + K(2) * delta_t + K(3) * z);
  // The feed-forward l dkappa/ds v keeps delta~ = 0 through the clothoids.
  const double v = std::max(0.0, io.read(speed_in_));
  delta_rad_ = std::clamp(delta_rad_ + (u + l * io.read(dkappa_) * v) * dt, -cfg_.max_road_wheel_rad,
                          cfg_.max_road_wheel_rad);
  io.write(steer_, cfg_.steering_ratio * delta_rad_);
  io.write(speed_, v_ref_);
  io.write(rate_, u);
}

bool RoadTask::save(StateWriter& w) const {
  w.i64(hint_vehicle_);
  w.i64(hint_ee_);
  return true;
}

void RoadTask::restore(StateReader& r) {
  hint_vehicle_ = static_cast<int>(r.i64());
  hint_ee_ = static_cast<int>(r.i64());
}

bool AutomationTask::save(StateWriter& w) const {
  w.f64(delta_rad_);
  w.f64(v_ref_);
  return true;
}

void AutomationTask::restore(StateReader& r) {
  delta_rad_ = r.f64();
  v_ref_ = r.f64();
}

}  // namespace vmsim::shared
