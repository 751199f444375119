#!/usr/bin/env python3
"""Worked example (docs/python.md): improve a simple steering policy for the shared-control scenario
by random search on vmsim.env.SharedControlEnv.

The policy: road-wheel angle = l kappa - k_e1 e1 - k_psi e_psi (curvature feed-forward plus
feedback on the road-frame errors), speed 1 m/s. Random search perturbs (k_e1, k_psi) and keeps
the better one (higher return: lower LQ cost). Run from the source tree:

    PYTHONPATH=build/release/python /usr/bin/python3 runtime/python/examples/random_search.py
"""
import argparse
import pathlib
import time

import numpy as np

from vmsim.env import SharedControlEnv

ROOT = pathlib.Path(__file__).resolve().parents[3]


def episode(env, gains, seed):
    obs, _ = env.reset(seed=seed)
    total, done = 0.0, False
    while not done:
        e1, epsi, _, kappa = obs[0], obs[1], obs[2], obs[3]
        delta = env.wheelbase_m * kappa - gains[0] * e1 - gains[1] * epsi
        obs, reward, terminated, truncated, _ = env.step([delta, 1.0])
        total += reward
        done = terminated or truncated
    return total


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(ROOT / "scenarios" / "validation.yaml"))
    p.add_argument("--iterations", type=int, default=20)
    p.add_argument("--episode-s", type=float, default=20.0)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args(argv)
    # the vehicle reference's step at s = 20 m falls into the first 20 s
    env = SharedControlEnv(a.scenario, episode_s=a.episode_s)
    rng = np.random.default_rng(a.seed)
    best = np.array([0.01, 0.05])  # a weak start
    best_return = episode(env, best, a.seed)
    first = best_return
    start = time.monotonic()
    print(f"start: gains {best.round(4).tolist()} return {best_return:.6f}")
    for i in range(a.iterations):
        trial = np.maximum(best * np.exp(rng.normal(0.0, 0.5, size=2)), 0.0)
        r = episode(env, trial, a.seed)
        if r > best_return:
            best, best_return = trial, r
        print(f"iteration {i + 1}: trial {trial.round(4).tolist()} return {r:.6f}, best {best_return:.6f}")
    print(f"best gains {best.round(4).tolist()} return {best_return:.6f} (start {first:.6f}) "
          f"in {time.monotonic() - start:.1f} s")
    return first, best_return


if __name__ == "__main__":
    main()
