"""vmsim: the vehicle-manipulator simulator as a Python module (docs/python.md).

    import vmsim
    sim = vmsim.Simulation("scenarios/validation.yaml", set={"duration_s": 20})
    sim.run_until(10.0)
    print(sim["plant.chassis_x_W_m"])
"""

import io as _io
import os as _os

import numpy as _np

from . import _vmsim
from ._vmsim import ScenarioError, arm_game_gains, build_id, model_info, models

__all__ = ["Simulation", "ScenarioError", "Log", "read_log", "models", "model_info", "arm_game_gains",
           "build_id", "run_lockstep"]


class Log(dict):
    """A log as arrays: ``log["t"]`` (time [s]) and one array per signal by name; ``log.units``
    maps each name to its unit and ``log.path`` is the file read."""

    def __init__(self, columns, units, path):
        super().__init__(columns)
        self.units = units
        self.path = path


def _read_columns(reader, path):
    """A MAT log or MCAP recording through the reader runtime/tools/log_formats.py has for both."""
    from . import log_formats

    try:
        cols, units, names = reader(log_formats)(path)
    except log_formats.LogError as e:
        raise ValueError(str(e)) from None
    return Log({n: _np.asarray(cols[n], dtype=_np.float64) for n in names}, units, path)


def read_log(path):
    """Reads a vmsim log into a :class:`Log`: ``t`` then one float64 array per signal, the values
    exactly as the run had them. A CSV log (a finished ``.csv``, or a run's ``.csv.part``, whose
    last line without its newline, cut off by a crash, is left out), a MAT log (``.mat``, read
    with scipy; it is written at the end of the run) or the ``/vmsim/signals`` channel of an MCAP
    recording (``.mcap``, also a ``.part``)."""
    if str(path).endswith((".mat", ".mat.part")):
        return _read_columns(lambda f: f.read_mat, path)
    if str(path).endswith((".mcap", ".mcap.part")):
        return _read_columns(lambda f: f.read_mcap, path)
    with open(path, "r", encoding="utf-8") as f:
        text = f.read()
    if str(path).endswith(".part") and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    with _io.StringIO(text) as f:
        header = f.readline().rstrip("\n")
        if not header:
            raise ValueError(f"{path}: empty file, not a vmsim log")
        names, units = [], {}
        for column in header.split(","):
            name, sep, unit = column.rpartition(" [")
            if not sep or not unit.endswith("]"):
                raise ValueError(f"{path}:1: column '{column}' is not 'NAME [UNIT]'")
            name = "t" if name == "t" else name
            names.append(name)
            units[name] = unit[:-1]
        data = _np.loadtxt(f, delimiter=",", dtype=_np.float64, ndmin=2)
    if data.size == 0:
        data = _np.zeros((0, len(names)))
    if data.shape[1] != len(names):
        raise ValueError(f"{path}: {data.shape[1]} values per row for {len(names)} columns")
    return Log({n: data[:, i].copy() for i, n in enumerate(names)}, units, path)


class Simulation(_vmsim.Simulation):
    """A scenario loaded and ready to step (docs/python.md).

    ``Simulation(path, set={"duration_s": 20, "model[0].params.boom_mass_kg": 2000})`` loads the
    scenario with ``--set`` overrides; a fault in it raises :class:`ScenarioError` with ``file``,
    ``line``, ``column``, ``key`` and ``message``."""

    def log(self, which=0):
        """What a log of this run recorded so far (flushed first), as a :class:`Log`. ``which`` is
        the log's position in ``outputs.logs`` or its task name ("log", "log2" ...)."""
        files = self._log_files()
        if not files:
            raise LookupError("this scenario has no log (outputs.logs)")
        if isinstance(which, str):
            match = [p for n, p in files if n == which]
            if not match:
                raise LookupError(f"no log '{which}' (logs: {', '.join(n for n, _ in files)})")
            return read_log(match[0])
        return read_log(files[which][1])

    def log_paths(self):
        """The run's log files as they stand (``.part`` while the run goes on)."""
        return [p for _, p in self._log_files()]

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.ticks > 0:
            self.finish()
        return False


def run_lockstep(simulations):
    """Runs up to four loaded, never stepped SIL simulations to their ends together in this thread,
    tick by tick: a model they share (same model, solver and rate) is advanced for all of them by
    its batched forms, four instances per vector instruction. Each simulation's logs and summary
    are those it gives run alone (``sim.run()``), bit for bit but for wall-clock figures. Returns
    each one's report, as ``run()`` returns it; a simulation that fails stops alone. Raises
    ValueError for a simulation that cannot run in lockstep (real time, a Python task, a device or
    a DDS task), naming it; the simulations are then left as they were."""
    return _vmsim.run_lockstep(list(simulations))
