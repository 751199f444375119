"""A Gymnasium-style environment for learning and optimisation of the automation (docs/python.md).

It follows the Gymnasium API (``reset(seed=...)`` -> ``(observation, info)``, ``step(action)`` ->
``(observation, reward, terminated, truncated, info)``, ``observation_space`` and ``action_space``
with ``shape``, ``low`` and ``high``) without importing gymnasium.
"""

import math

import numpy as np

import vmsim

OBSERVATION = ("err.vehicle_lateral_m", "err.heading_rad", "err.ee_lateral_m", "road.kappa_1pm",
               "chassis_vx_B_mps", "road_wheel_angle_rad")
ACTION = ("road_wheel_angle_rad", "speed_mps")
_READS = ["road.active", "err.vehicle_lateral_m", "err.heading_rad", "err.ee_lateral_m", "road.kappa_1pm",
          "chassis_vx_B_mps"]
_WRITES = {"automation.steering_wheel_angle_rad": "rad", "automation.speed_mps": "m/s",
           "automation.design": "1", "automation.steer_rate_radps": "rad/s"}


class Box:
    """A box of float64 values: ``shape``, ``low``, ``high`` (as gymnasium.spaces.Box has them)."""

    def __init__(self, low, high):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.float64

    def sample(self, rng=None):
        rng = rng or np.random.default_rng()
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        return rng.uniform(lo, hi)

    def contains(self, x):
        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box(low={self.low.tolist()}, high={self.high.tolist()})"


def _game_of(path):
    import yaml  # Debian's python3-yaml

    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    game = (doc.get("automation") or {}).get("game")
    if game is None:
        raise ValueError(f"{path}: automation.game is needed for the reward (the LQ game's weights)")
    return game


class SharedControlEnv:
    """The automation as the agent, in a shared-control scenario (``scenarios/validation.yaml``):
    the simulated human works the arm, the agent steers the vehicle and sets its speed.

    - action: ``[road_wheel_angle_rad, speed_mps]``, applied for one automation period (100 Hz);
    - observation: ``[e1, e_psi, e_E, kappa, v, delta]``: the road-frame errors (vehicle lateral
      [m], heading [rad], end effector lateral [m]), the road's curvature [1/m], the speed [m/s]
      and the road-wheel angle [rad] applied;
    - reward: minus the automation's LQ stage cost of the scenario's game times the period,
      ``-(1/2)(q_v e1^2 + q_psi e_psi^2 + q_delta (delta - l kappa)^2 + q_ee e_E^2 + r_aa u_a^2) dt``
      with ``u_a`` the road-wheel angle's rate, weights of ``design`` ("non_cooperative" or
      "cooperative");
    - terminated when the vehicle leaves the road (``|e1| > max_lateral_m``) or the run fails;
      truncated at ``episode_s`` after the automation's start (a pause ``settle_s`` of the road task,
      if the scenario has one, is skipped in reset()).
    """

    def __init__(self, scenario, set=None, episode_s=20.0, design="non_cooperative", max_lateral_m=3.0,
                 steering_ratio=20.0, max_road_wheel_rad=0.5, max_speed_mps=3.0):
        self.scenario = scenario
        self.overrides = dict(set or {})
        self.episode_s = float(episode_s)
        self.max_lateral_m = float(max_lateral_m)
        self.steering_ratio = float(steering_ratio)
        game = _game_of(scenario)
        self.weights = dict(game.get(design) or {})
        self.wheelbase_m = float(game.get("wheelbase_m", 4.5))
        self.observation_space = Box([-np.inf, -math.pi, -np.inf, -np.inf, -np.inf, -max_road_wheel_rad],
                                     [np.inf, math.pi, np.inf, np.inf, np.inf, max_road_wheel_rad])
        self.action_space = Box([-max_road_wheel_rad, 0.0], [max_road_wheel_rad, max_speed_mps])
        self.sim = None
        self._action = np.zeros(2)
        self._inputs = {}

    # the automation task: writes the agent's action, keeps what it read
    def _task(self, t_s, s):
        self._inputs = s
        delta, speed = self._action
        if s["road.active"] < 0.5:
            delta, speed = 0.0, 0.0
        return [self.steering_ratio * delta, speed, 1.0, (delta - self._delta_prev) / self.period_s]

    def _observe(self):
        s = self._inputs
        return np.array([s["err.vehicle_lateral_m"], s["err.heading_rad"], s["err.ee_lateral_m"],
                         s["road.kappa_1pm"], s["chassis_vx_B_mps"], self._action[0]])

    def reset(self, seed=None, options=None):
        """Starts an episode (a new run of the scenario, seeded by ``seed`` when given) once the road
        task is active. Returns ``(observation, info)``."""
        overrides = dict(self.overrides)
        overrides["automation"] = {"mode": "none"}
        overrides.setdefault("duration_s", 1e6)
        overrides.setdefault("outputs.logs", [])
        overrides.setdefault("outputs.summary", False)
        if seed is not None:
            overrides["seed"] = int(seed)
        self._action = np.zeros(2)
        self._delta_prev = 0.0
        self.period_s = 0.01
        task = {"fn": self._task, "rate": "automation", "reads": _READS, "writes": _WRITES, "name": "automation"}
        self.sim = vmsim.Simulation(self.scenario, set=overrides, tasks=[task])
        self.period_s = 1.0 / self.sim.rate_hz("automation")
        self._ticks = round(self.sim.base_rate_hz * self.period_s)
        while self.sim["road.active"] < 0.5 and not self.sim.done:
            self.sim.step(self._ticks)
        self._start_s = self.sim.time_s
        self.sim.step(self._ticks)
        return self._observe(), {"time_s": self.sim.time_s}

    def step(self, action):
        """Applies ``action`` for one automation period. Returns ``(observation, reward, terminated,
        truncated, info)``."""
        if self.sim is None:
            raise RuntimeError("call reset() first")
        a = np.clip(np.asarray(action, dtype=np.float64), self.action_space.low, self.action_space.high)
        self._delta_prev = self._action[0]
        self._action = a
        outcome = self.sim.step(self._ticks)
        obs = self._observe()
        e1, epsi, e_ee, kappa = obs[0], obs[1], obs[2], obs[3]
        w = self.weights
        u_a = (a[0] - self._delta_prev) / self.period_s
        cost = 0.5 * (w.get("q_v", 0.0) * e1 * e1 + w.get("q_psi", 0.0) * epsi * epsi
                      + w.get("q_delta", 0.0) * (a[0] - self.wheelbase_m * kappa) ** 2
                      + w.get("q_ee", 0.0) * e_ee * e_ee + w.get("r_aa", 0.0) * u_a * u_a) * self.period_s
        terminated = bool(abs(e1) > self.max_lateral_m or outcome not in ("running", "completed")
                          or not np.all(np.isfinite(obs)))
        truncated = bool(not terminated and (self.sim.time_s - self._start_s >= self.episode_s or self.sim.done))
        return obs, -float(cost), terminated, truncated, {"time_s": self.sim.time_s, "cost": float(cost)}

    def close(self):
        self.sim = None
