"""The vmsim module's API on the shipped scenarios: loading, errors, stepping, signals,
checkpoints, logs and the models' tables."""
import os
import threading

import numpy as np
import pytest

import vmsim


def test_scenario_error_carries_file_line_column_key_and_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenario: bad\nduration_s: 5\nseed: -3\n")
    with pytest.raises(vmsim.ScenarioError) as info:
        vmsim.Simulation(str(bad))
    e = info.value
    assert e.file == str(bad)
    assert (e.line, e.column) == (3, 7)
    assert e.key == "seed"
    assert e.message and e.message in str(e)
    assert str(e).startswith(f"{bad}:3:7: seed: ")
    assert isinstance(e, ValueError)


def test_a_bad_set_value_names_the_override(scenario):
    with pytest.raises(vmsim.ScenarioError) as info:
        vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": "long"})
    assert info.value.key == "duration_s"
    assert info.value.origin == "--set duration_s=long"
    assert info.value.line is None


def test_parameter_out_of_range_is_a_scenario_error(scenario):
    with pytest.raises(vmsim.ScenarioError) as info:
        vmsim.Simulation(scenario("plant_demo.yaml"), set={"model[0].params.boom_mass_kg": -5})
    assert "boom_mass_kg" in str(info.value)


def test_step_run_until_run_and_done(scenario, out):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 2, "outputs.folder": out})
    assert sim.time_s == 0.0 and not sim.done and sim.mode == "sil"
    assert sim.step() == "running"
    assert sim.ticks == 1
    sim.step(1999)
    assert sim.time_s == pytest.approx(1.0)
    sim.run_until(1.5)
    assert sim.time_s == pytest.approx(1.5)
    report = sim.run()
    assert sim.done and sim.time_s == pytest.approx(2.0)
    assert report["status"] == "completed"
    assert all(os.path.exists(p) for p in report["logs"])
    with pytest.raises(RuntimeError):
        sim.step()


def test_set_overrides_reach_the_model(scenario, out):
    a = vmsim.Simulation(scenario("plant_demo.yaml"), set={"duration_s": 1, "outputs.folder": out})
    b = vmsim.Simulation(scenario("plant_demo.yaml"),
                         set={"duration_s": 1, "outputs.folder": out + "2", "model[0].params.boom_mass_kg": 2000})
    a.step(400)
    b.step(400)
    names = list(a.signal_names())
    assert not np.array_equal(a.get_many(names), b.get_many(names))


def test_signals_with_units_get_many_and_set(scenario, out):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 5, "outputs.folder": out})
    names = sim.signal_names()
    assert names["operator.throttle"] == "1"
    assert all(isinstance(u, str) for u in names.values())
    sim.step(10)
    values = sim.get_many(list(names))
    assert isinstance(values, np.ndarray) and values.dtype == np.float64 and values.shape == (len(names),)
    for i, n in enumerate(names):
        assert values[i] == sim.get(n) == sim[n]
    with pytest.raises(Exception) as info:
        sim.get("operator.throtle")
    assert "operator.throttle" in str(info.value)  # the closest name
    sim.set("operator.throttle", 0.5)
    sim.step(40)  # the operator task's next run
    assert sim["operator.throttle"] == 0.5
    sim["operator.throttle"] = 0.25
    sim.step(40)
    assert sim["operator.throttle"] == 0.25
    with pytest.raises(Exception):
        sim.set("no.such_signal", 1.0)


def test_checkpoint_restore_reproduces_bit_for_bit(scenario, out):
    sim = vmsim.Simulation(scenario("validation.yaml"), set={"duration_s": 12, "outputs.folder": out})
    names = list(sim.signal_names())
    sim.run_until(6.0)
    blob = sim.checkpoint()
    assert isinstance(blob, bytes) and b"VMSIMCKP" in blob[:16]
    trace_a = []
    for _ in range(10):
        sim.step(200)
        trace_a.append(sim.get_many(names))
    sim.restore(blob)
    assert sim.time_s == pytest.approx(6.0)
    trace_b = []
    for _ in range(10):
        sim.step(200)
        trace_b.append(sim.get_many(names))
    assert np.array_equal(np.array(trace_a), np.array(trace_b))
    # another Simulation of the same scenario continues from it too
    other = vmsim.Simulation(scenario("validation.yaml"), set={"duration_s": 12, "outputs.folder": out + "b"})
    other.restore(blob)
    other.step(2000)
    assert np.array_equal(other.get_many(names), trace_a[-1])
    with pytest.raises(ValueError):
        sim.restore(b"not a checkpoint")


def test_the_gil_is_released_while_stepping(scenario, out):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 20, "outputs.folder": out})
    counted = []
    stop = threading.Event()

    def count():
        n = 0
        while not stop.is_set():
            n += 1
        counted.append(n)

    t = threading.Thread(target=count)
    t.start()
    sim.step(20000)  # long enough for the thread to run if the GIL is free
    stop.set()
    t.join()
    assert counted[0] > 1000


def test_log_so_far_and_read_log(scenario, out):
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 2, "outputs.folder": out})
    sim.step(1000)
    log = sim.log()
    assert log.path.endswith(".part")
    assert len(log["t"]) > 0 and log["t"][-1] <= sim.time_s
    assert log.units["t"] == "s"
    logged = [n for n in log if n != "t"]
    assert logged and all(len(log[n]) == len(log["t"]) for n in logged)
    report = sim.run()
    final = vmsim.read_log(report["logs"][0])
    assert len(final["t"]) > len(log["t"])
    n = len(log["t"])
    for name in logged:
        assert np.array_equal(final[name][:n], log[name])  # %.17g: exact values


def test_read_log_reads_a_mat_log_as_its_csv_and_a_cut_off_part_line_is_no_row(scenario, out):
    logs = [{"file": "a.csv", "signals": ["operator.*", "chassis_*"]},
            {"file": "a.mat", "signals": ["operator.*", "chassis_*"]}]
    sim = vmsim.Simulation(scenario("vehicle_demo.yaml"), set={"duration_s": 0.5, "outputs.folder": out,
                                                                "outputs.logs": logs})
    sim.step(100)
    with pytest.raises(ValueError) as info:
        sim.log(1)
    assert "a MAT log is written when the run ends" in str(info.value)
    report = sim.run()
    csv_log, mat_log = vmsim.read_log(report["logs"][0]), vmsim.read_log(report["logs"][1])
    assert list(mat_log) == list(csv_log) and mat_log.units == csv_log.units
    assert "operator.steering_wheel_angle_rad" in mat_log
    for name in csv_log:
        assert np.array_equal(mat_log[name], csv_log[name], equal_nan=True), name
    part = os.path.join(out, "cut.csv.part")
    with open(report["logs"][0]) as src, open(part, "w") as dst:
        dst.write(src.read() + "1.5,0.2")  # a row cut off by a crash inside a write
    assert len(vmsim.read_log(part)["t"]) == len(csv_log["t"])


def test_read_log_rejects_a_file_that_is_not_a_log(tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("a,b\n1,2\n")
    with pytest.raises(ValueError) as info:
        vmsim.read_log(str(p))
    assert "x.csv:1" in str(info.value)


def test_models_and_model_info():
    assert set(vmsim.models()) == {"plant", "vehicle", "arm_controller"}
    info = vmsim.model_info("plant")
    assert info["states"] and info["inputs"] and info["outputs"] and info["params"]
    p = {q["name"]: q for q in info["params"]}["boom_mass_kg"]
    assert p["unit"] == "kg" and p["source"] and p["min"] <= p["default"] <= p["max"]
    assert p["range"].startswith(("[", "("))
    assert all({"name", "unit", "description"} <= set(s) for s in info["states"])
    with pytest.raises(KeyError) as e:
        vmsim.model_info("tractor")
    assert "plant" in str(e.value)


def test_run_lockstep_gives_each_lane_its_run_alone(scenario, tmp_path):
    sets = [{"seed": 1}, {"seed": 2, "model[0].params.tool_mass_kg": 520}, {"model[0].solver": "heun"}]
    alone = []
    for k, s in enumerate(sets):
        sim = vmsim.Simulation(scenario("plant_demo.yaml"),
                               set=dict(s, duration_s=2, **{"outputs.folder": str(tmp_path / f"alone{k}")}))
        alone.append(sim.run())
    lanes = [vmsim.Simulation(scenario("plant_demo.yaml"),
                              set=dict(s, duration_s=2, **{"outputs.folder": str(tmp_path / f"lane{k}")}))
             for k, s in enumerate(sets)]
    reports = vmsim.run_lockstep(lanes)
    assert [r["status"] for r in reports] == ["completed"] * 3
    for a, b in zip(alone, reports):
        assert [open(p, "rb").read() for p in a["logs"]] == [open(p, "rb").read() for p in b["logs"]]
    assert all(s.done for s in lanes)
    assert lanes[0].finish() == reports[0]  # finished: the report stays
    with pytest.raises(RuntimeError):
        vmsim.run_lockstep(lanes)  # already run


def test_run_lockstep_refuses_a_python_task_and_leaves_the_simulations_as_they_were(scenario, out):
    sims = [vmsim.Simulation(scenario("plant_demo.yaml"), set={"duration_s": 0.1, "outputs.folder": out + str(k)})
            for k in range(2)]
    sims[1].add_task(lambda t, r: {}, name="mine")
    with pytest.raises(ValueError, match="lane 1 .*task 'mine'"):
        vmsim.run_lockstep(sims)
    assert sims[0].step() == "running"
