"""What two runs' summary.json files must share when the runs computed the same thing: everything
but wall-clock figures (the run's and each task's times, budget overruns, the loop's statistics,
the equilibrium solve's duration) and file paths (the scenario's, the logs')."""


def comparable(summary):
    """The summary without its wall-clock figures and file paths."""
    s = {k: v for k, v in summary.items() if k not in ("wall_time_s", "real_time_factor", "loop", "file")}
    s["tasks"] = [{k: v for k, v in t.items() if k not in ("exec", "budget_overruns")}
                  for t in summary.get("tasks", [])]
    s["logs"] = [{k: v for k, v in lg.items() if k != "file"} for lg in summary.get("logs", [])]
    models = []
    for m in summary.get("models", []):
        m = dict(m)
        if "equilibrium" in m:
            m["equilibrium"] = {k: v for k, v in m["equilibrium"].items() if k != "solve_s"}
        models.append(m)
    s["models"] = models
    return s


def differences(a, b):
    """The top-level keys in which two summaries differ, wall-clock figures and paths aside."""
    ca, cb = comparable(a), comparable(b)
    return sorted(k for k in set(ca) | set(cb) if ca.get(k) != cb.get(k))
