"""Python tasks: the non-cooperative automation written in Python reproduces vmsim's C++ one, and
the task's contract (SIL only, errors, rates)."""
import numpy as np
import pytest
import yaml

import vmsim
from automation import READS, WRITES, NonCooperative

DURATION_S = 40  # through the vehicle reference's step at s = 20 m and the end effector's at 45 m


def game_of(path):
    with open(path) as f:
        return yaml.safe_load(f)["automation"]["game"]


def run_cpp(path, out):
    sim = vmsim.Simulation(path, set={"duration_s": DURATION_S, "outputs.folder": out,
                                      "automation.mode": "non-cooperative"})
    report = sim.run()
    return vmsim.read_log(report["logs"][0])


def run_python(path, out):
    # The drive controller needs the automation's signals when the scenario loads: the task comes
    # with the Simulation (add_task would come too late).
    task = {"fn": NonCooperative(game_of(path), period_s=0.01), "rate": "automation", "reads": READS,
            "writes": WRITES, "name": "automation"}
    sim = vmsim.Simulation(path, set={"duration_s": DURATION_S, "outputs.folder": out,
                                      "automation": {"mode": "none"}}, tasks=[task])
    assert sim.rate_hz("automation") == 100.0
    report = sim.run()
    return vmsim.read_log(report["logs"][0])


def test_python_non_cooperative_automation_reproduces_the_cpp_one(scenario, tmp_path):
    path = scenario("validation.yaml")
    cpp = run_cpp(path, str(tmp_path / "cpp"))
    py = run_python(path, str(tmp_path / "py"))
    assert set(cpp) == set(py)
    assert len(cpp["t"]) == len(py["t"]) > 100
    moved = np.max(np.abs(cpp["automation.steering_wheel_angle_rad"]))
    assert moved > 0.01  # the automation steered
    worst = max(float(np.max(np.abs(cpp[n] - py[n]))) for n in cpp)
    assert worst <= 1e-12, worst
    # the same arithmetic in the same order: bit for bit
    assert all(np.array_equal(cpp[n], py[n]) for n in cpp)


def test_a_realtime_run_refuses_python_tasks(scenario):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"mode": "realtime"})
    with pytest.raises(RuntimeError) as info:
        sim.add_task(lambda t, s: [], reads=[], writes=[])
    assert "SIL only" in str(info.value) and "external" in str(info.value)
    with pytest.raises(vmsim.ScenarioError) as info:
        vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"mode": "realtime"},
                         tasks=[{"fn": lambda t, s: [], "writes": ["python.x"]}])
    assert "SIL only" in str(info.value)


def test_task_reads_writes_and_rate(scenario, out):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 1, "outputs.folder": out})
    calls = []

    def fn(t_s, s):
        calls.append((t_s, s["operator.throttle"]))
        return {"python.twice_throttle": 2 * s["operator.throttle"]}

    sim.add_task(fn, rate="controller", reads=["operator.throttle"], writes={"python.twice_throttle": "1"})
    assert sim.signal_names()["python.twice_throttle"] == "1"
    sim["operator.throttle"] = 0.3
    sim.step(200)
    hz = sim.rate_hz("python")
    assert len(calls) == round(200 * hz / sim.base_rate_hz)
    assert sim["python.twice_throttle"] == 0.6
    with pytest.raises(RuntimeError):
        sim.add_task(fn, reads=[], writes=[], name="late")  # after the first step


def test_task_errors(scenario, out):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 1, "outputs.folder": out})
    with pytest.raises(vmsim.ScenarioError) as info:
        sim.add_task(lambda t, s: None, reads=["operator.throtle"], writes=[])
    assert "operator.throttle" in str(info.value)
    sim.add_task(lambda t, s: 1 / 0, reads=[], writes=["python.x"])
    with pytest.raises(ZeroDivisionError):
        sim.step(100)
    assert sim.done


def test_python_task_checkpoints(scenario, out):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 2, "outputs.folder": out})
    sim.add_task(lambda t, s: [t], reads=[], writes=["python.t_s"])
    sim.step(500)
    blob = sim.checkpoint()
    sim.step(500)
    a = sim["python.t_s"]
    sim.restore(blob)
    sim.step(500)
    assert sim["python.t_s"] == a
