#pragma once

#include <array>
#include <string>
#include <vector>

#include "runtime/control/arm_game.h"
#include "runtime/sched/task.h"
#include "runtime/shared/road.h"

/// The tasks of shared control (issue 5): the road task turns plant outputs into road-frame
/// errors, the automations steer the vehicle. Signal names: docs/shared-control.md.
namespace vmsim::shared {

/// Computes road (Frenet) coordinates and errors from plant outputs and the road/reference
/// geometry, and publishes them for the human, the automation, the logs, the viewer and DDS.
///
/// Reads wheel_centre_{rl,rr}_{x,y}_W_m (the vehicle's reference point is the rear axle's centre,
/// which does not swing with the chassis' roll), chassis_yaw_rad, tool_tip_x_W_m, tool_tip_y_W_m,
/// road_wheel_angle_fl_rad, road_wheel_angle_fr_rad. Writes road.active (1 once the pause settle_s
/// is over), road.s_m, road.kappa_1pm, road.dkappa_1pm2, road.vehicle_lateral_m,
/// road.ee_s_m, road.ee_lateral_m, road.ee_ahead_m, ref.vehicle_lateral_m, ref.ee_lateral_m,
/// ref.ee_lateral_preview_m, err.vehicle_lateral_m, err.heading_rad, err.steer_rad,
/// err.ee_lateral_m, err.ee_lateral_preview_m; with obstacles configured also obstacle.x_W_m,
/// obstacle.y_W_m (world, on the ground) and obstacle.radius_m of nearest_obstacle() for the rear
/// axle and the end effector (radius 0 when none is ahead; the position then stays as it was).
class RoadTask final : public Task {
 public:
  struct Config {
    RoadShape shape;
    LateralProfile vehicle_ref;       ///< r_v(s), road frame, + left
    LateralProfile ee_ref;            ///< r_E(s), road frame, + left
    double settle_s = 0.0;            ///< [s] road.active is 0 before (nobody acts yet)
    double preview_m = 4.0;           ///< [m] d_reveal: what the human sees ahead of the end effector
    double wheelbase_m = 4.5;         ///< [m] for delta~ = delta - l kappa
    std::vector<Obstacle> obstacles;  ///< shown by the viewer; no effect on the run
  };
  explicit RoadTask(const Config& config) : cfg_(config), road_(config.shape) {}
  std::string_view name() const noexcept override { return "road"; }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override;
  void step(TaskIo& io) noexcept override;
  /// The projection's search hints.
  bool save(StateWriter& w) const override;
  bool lockstep_safe() const override { return true; }
  void restore(StateReader& r) override;

 private:
  enum In { kXl, kYl, kXr, kYr, kYaw, kTx, kTy, kDfl, kDfr, kNumIn };
  enum Out {
    kActive,
    kS,
    kKappa,
    kDkappa,
    kVeh,
    kEeS,
    kEe,
    kEeAhead,
    kRefV,
    kRefE,
    kRefEp,
    kErrV,
    kErrPsi,
    kErrSteer,
    kErrE,
    kErrEp,
    kNumOut
  };
  Config cfg_;
  Road road_;
  std::array<SignalId, kNumIn> in_{};
  std::array<SignalId, kNumOut> out_{};
  SignalId obstacle_x_ = -1, obstacle_y_ = -1, obstacle_r_ = -1;  // declared with obstacles only
  int hint_vehicle_ = 0, hint_ee_ = 0;
};

/// The automation: drives the vehicle (steering and speed) by the feedback-Nash gain of the
/// linear game, computed at construction. Non-cooperative: its cost has only the vehicle's own
/// reference; cooperative: also the end effector's task, so the vehicle leaves its reference to
/// help. Writes automation.steering_wheel_angle_rad, automation.speed_mps, automation.design
/// (1 non-cooperative, 2 cooperative) and automation.steer_rate_radps (u_a).
class AutomationTask final : public Task {
 public:
  struct Config {
    bool cooperative = false;
    control::ArmGameModel model;
    control::HumanWeights human;  ///< the nominal human it plays against
    control::AutomationWeights weights;
    double speed_mps = 1.0;           ///< [m/s] speed once active
    double accel_mps2 = 0.3;          ///< [m/s^2] speed ramp once road.active
    double steering_ratio = 20.0;     ///< steering-wheel angle per road-wheel angle
    double max_road_wheel_rad = 0.5;  ///< [rad]
  };
  /// Solves the game; throws std::runtime_error when it has no stabilising equilibrium.
  explicit AutomationTask(const Config& config);
  /// The game's solution this automation steers by: the non-cooperative design leaves the end
  /// effector out of its cost (q_ee = 0), the cooperative one keeps it. Throws as the constructor.
  static control::ArmGameGains design(const control::ArmGameModel& model, const control::HumanWeights& human,
                                      control::AutomationWeights weights, bool cooperative);
  std::string_view name() const noexcept override { return "automation"; }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override;
  void step(TaskIo& io) noexcept override;
  /// The commanded road-wheel angle and the speed ramp.
  bool save(StateWriter& w) const override;
  bool lockstep_safe() const override { return true; }
  void restore(StateReader& r) override;

  const control::ArmGameGains& gains() const noexcept { return gains_; }

 private:
  Config cfg_;
  control::ArmGameGains gains_;
  SignalId active_ = -1, e1_ = -1, epsi_ = -1, kappa_ = -1, dkappa_ = -1, ee_ = -1, speed_in_ = -1;
  SignalId steer_ = -1, speed_ = -1, design_ = -1, rate_ = -1;
  double delta_rad_ = 0.0;  // commanded road-wheel angle (integrates u_a)
  double v_ref_ = 0.0;
};

}  // namespace vmsim::shared
