"""The non-cooperative automation written in Python: the same law, in the same arithmetic order,
as vmsim's C++ one (runtime/shared/shared_tasks.cpp, AutomationTask::step), on the gains of the
same LQ game (vmsim.arm_game_gains)."""

READS = ["road.active", "err.vehicle_lateral_m", "err.heading_rad", "road.kappa_1pm", "road.dkappa_1pm2",
         "err.ee_lateral_m", "chassis_vx_B_mps"]
WRITES = {"automation.steering_wheel_angle_rad": "rad", "automation.speed_mps": "m/s",
          "automation.design": "1", "automation.steer_rate_radps": "rad/s"}


class NonCooperative:
    """Call with (t_s, signals) at the automation's rate; returns the automation's signals."""

    def __init__(self, game, period_s, speed_mps=None, accel_mps2=0.3, steering_ratio=20.0,
                 max_road_wheel_rad=0.5):
        import vmsim
        self.K = vmsim.arm_game_gains(game, cooperative=False)
        self.l = float(game["wheelbase_m"])
        self.x_m0 = float(game["ee_ahead_m"])
        self.speed_mps = float(game["speed_mps"] if speed_mps is None else speed_mps)
        self.accel_mps2, self.steering_ratio, self.max_rw = accel_mps2, steering_ratio, max_road_wheel_rad
        self.dt = period_s
        self.delta = 0.0
        self.v_ref = 0.0

    def __call__(self, t_s, s):
        if s["road.active"] < 0.5:
            return [0.0, 0.0, 1.0, 0.0]
        self.v_ref = min(self.speed_mps, self.v_ref + self.accel_mps2 * self.dt)
        l = self.l
        e1, epsi = s["err.vehicle_lateral_m"], s["err.heading_rad"]
        delta_t = self.delta - l * s["road.kappa_1pm"]
        z = s["err.ee_lateral_m"] - e1 - self.x_m0 * epsi
        K = self.K
        u = -(K[0] * e1 + K[1] * epsi + K[2] * delta_t + K[3] * z)
        v = max(0.0, s["chassis_vx_B_mps"])
        self.delta = min(max(self.delta + (u + l * s["road.dkappa_1pm2"] * v) * self.dt, -self.max_rw),
                         self.max_rw)
        return [self.steering_ratio * self.delta, self.v_ref, 1.0, u]
