"""vmsim.env.SharedControlEnv keeps the Gymnasium API contract."""
import numpy as np
import pytest

from vmsim.env import Box, SharedControlEnv


@pytest.fixture
def env(scenario):
    return SharedControlEnv(scenario("validation.yaml"), episode_s=2.0)


def test_spaces(env):
    for space, n in ((env.observation_space, 6), (env.action_space, 2)):
        assert isinstance(space, Box) and space.shape == (n,)
        assert space.low.shape == space.high.shape == (n,) and np.all(space.low <= space.high)
    a = env.action_space.sample(np.random.default_rng(0))
    assert env.action_space.contains(a)
    assert not env.action_space.contains([10.0, 1.0])


def test_reset_and_step_contract(env):
    obs, info = env.reset(seed=3)
    assert isinstance(obs, np.ndarray) and obs.shape == env.observation_space.shape
    assert isinstance(info, dict) and info["time_s"] > 0.0  # after the first automation period
    steps, total = 0, 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step([0.0, 1.0])
        assert obs.shape == (6,) and np.all(np.isfinite(obs))
        assert isinstance(reward, float) and reward <= 0.0
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        steps += 1
        total += reward
        if terminated or truncated:
            break
    assert truncated and not terminated
    assert steps == pytest.approx(2.0 / 0.01, abs=1)
    assert obs[4] > 0.0  # the vehicle drives


def test_same_seed_same_episode(env):
    def run(seed):
        env.reset(seed=seed)
        return [env.step([0.01, 1.0])[0] for _ in range(50)]

    assert np.array_equal(run(5), run(5))


def test_leaving_the_road_terminates(scenario):
    env = SharedControlEnv(scenario("validation.yaml"), episode_s=60.0, max_lateral_m=0.5)
    env.reset(seed=1)
    for _ in range(6000):
        _, _, terminated, truncated, _ = env.step([0.3, 2.0])  # hard left
        if terminated or truncated:
            break
    assert terminated


def test_step_before_reset_is_an_error(env):
    with pytest.raises(RuntimeError):
        env.step([0.0, 1.0])
