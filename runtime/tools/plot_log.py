#!/usr/bin/env python3
"""Plot signals of a vmsim log against time or another signal: a CSV log (header "name [unit],..."),
a MAT log (`kind: mat`; read with scipy) or the /vmsim/signals channel of an MCAP recording
(`kind: mcap`, `vmsim run --record`).

Usage:
  plot_log.py LOG.csv -s 'chassis_roll_rad,chassis_pitch_rad' [-s 'p_*_Pa' ...] [-x t] -o out.png
              [--unit bar] [--unit deg] [--title T] [--note N]
  plot_log.py LOG.csv --list ['joint_*']
  plot_log.py LOG.mat ...   (the same options; signals by their bus names, as in the CSV)
  plot_log.py run.mcap ...  (the same, for the signals the recording has on /vmsim/signals)

Each -s makes one panel; its comma-separated names share it, and each name may be a glob
(`joint_*_rad`, `p_?_arm_Pa`, `operator.axis[0-3]`). An unknown name is refused with the closest
names the log has. --unit converts every plotted signal whose unit it applies to (bar, kPa, MPa,
psi for Pa; deg and mrad for rad, rad/s and rad/s^2; L/min for m^3/s; km/h for m/s; mm, cm for m;
kN, kN m for N, N m), and may be given several times. Writes PNG, SVG or PDF by the file's
extension; several -o may be given. Needs a python3 with matplotlib (Debian: python3-matplotlib).
"""

import argparse
import csv
import difflib
import fnmatch
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import log_formats  # noqa: E402  (beside this script: in runtime/tools and where it is installed)

PROG = "plot_log.py"

# --unit TARGET: (the unit it converts from, factor, whether "FROM/..." converts too, as rad/s to deg/s)
UNITS = {
    "bar": ("Pa", 1e-5, False),
    "kPa": ("Pa", 1e-3, False),
    "MPa": ("Pa", 1e-6, False),
    "psi": ("Pa", 1.0 / 6894.757293168, False),
    "deg": ("rad", 180.0 / math.pi, True),
    "mrad": ("rad", 1e3, True),
    "L/min": ("m^3/s", 6e4, False),
    "km/h": ("m/s", 3.6, False),
    "mm": ("m", 1e3, True),
    "cm": ("m", 1e2, True),
    "kN": ("N", 1e-3, False),
    "kN m": ("N m", 1e-3, False),
}


class Error(Exception):
    """A bad argument or log: the message says which and why."""


def read(path):
    """The log as ({name: [values]}, {name: unit}, [names in the log's order])."""
    if path.endswith((".mat", ".mat.part", ".mcap", ".mcap.part")):
        try:
            return (log_formats.read_mat if ".mat" in path else log_formats.read_mcap)(path)
        except log_formats.LogError as e:
            raise Error(str(e))
    try:
        with open(path, newline="") as f:
            text = f.read()
    except OSError as e:
        raise Error(f"cannot read {path}: {e.strerror}")
    if path.endswith(".part") and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]  # a row cut off by a crash during a write: not data
    r = csv.reader(text.splitlines())
    header = next(r, None)
    if not header:
        raise Error(f"{path}: empty file, no header")
    names, units = [], {}
    for h in header:
        name, _, unit = h.partition(" [")
        names.append(name)
        units[name] = unit.rstrip("]")
    cols = [[] for _ in header]
    for line, row in enumerate(r, start=2):
        if len(row) != len(header):
            raise Error(f"{path}:{line}: {len(row)} cells, the header has {len(header)}")
        for i, v in enumerate(row):
            try:
                cols[i].append(float(v))
            except ValueError:
                raise Error(f"{path}:{line}: column '{names[i]}': '{v}' is not a number")
    return dict(zip(names, cols)), units, names


def suggest(name, names):
    """' (did you mean a, b?)' with the log's closest names, or ''."""
    close = difflib.get_close_matches(name, names, n=4, cutoff=0.6)
    if not close and "*" not in name:
        close = [n for n in names if name.lower() in n.lower()][:4]
    return f" (did you mean {', '.join(close)}?)" if close else ""


def resolve(pattern, names, log="the log"):
    """The names a -s item stands for: itself, or every name its glob matches, in the log's order."""
    if pattern in names:
        return [pattern]
    if any(c in pattern for c in "*?["):
        hits = [n for n in names if fnmatch.fnmatchcase(n, pattern)]
        if hits:
            return hits
        raise Error(f"{log}: no signal matches '{pattern}'{suggest(pattern.replace('*', ''), names)}")
    raise Error(f"{log} has no signal '{pattern}'{suggest(pattern, names)}")


def convert(unit, targets):
    """(factor, new unit) for a signal in `unit` under the --unit targets; (1, unit) if none applies."""
    for t in targets:
        base, factor, suffix = UNITS[t]
        if unit == base:
            return factor, t
        if suffix and unit.startswith(base + "/"):
            return factor, t + unit[len(base):]
    return 1.0, unit


def import_pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        missing = getattr(e, "name", None) or "matplotlib"
        raise Error(f"{sys.executable} cannot import {missing} ({e}); plotting needs matplotlib and numpy for "
                    f"this python3: on Debian `apt install python3-matplotlib`, elsewhere `python3 -m pip install "
                    f"matplotlib`, or run the script with a python3 that has them")
    return plt


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0],
                                 epilog="\n\n".join(__doc__.split("\n\n")[1:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log")
    ap.add_argument("-s", "--signals", action="append", default=[],
                    help="comma-separated signals (or globs) for one panel; repeat for more panels")
    ap.add_argument("-x", default="t", help="signal on the x axis (default t)")
    ap.add_argument("-o", "--out", action="append", default=[], help="output file (.png, .svg, .pdf)")
    ap.add_argument("--unit", action="append", default=[], choices=sorted(UNITS), metavar="UNIT",
                    help="convert the signals it applies to: " + ", ".join(sorted(UNITS)))
    ap.add_argument("--list", nargs="?", const="*", metavar="GLOB",
                    help="print the log's signals (those matching GLOB) with their units, then exit")
    ap.add_argument("--title", default="")
    ap.add_argument("--note", default="", help="small print under the title (e.g. '[A] assumed parameters')")
    ap.add_argument("--dpi", type=float, default=110, help="raster resolution (default 110)")
    args = ap.parse_args(argv)
    try:
        data, units, names = read(args.log)
        if args.list is not None:
            for n in names:
                if fnmatch.fnmatchcase(n, args.list):
                    print(f"{n} [{units[n]}]")
            return 0
        if not args.signals or not args.out:
            ap.error("-s and -o are required (or --list)")
        panels = []
        for p in args.signals:
            sigs = []
            for item in p.split(","):
                if item.strip():
                    sigs += [s for s in resolve(item.strip(), names, args.log) if s not in sigs]
            if not sigs:
                raise Error(f"-s '{p}': no signal named")
            panels.append(sigs)
        x = resolve(args.x, names, args.log)
        if len(x) != 1:
            raise Error(f"-x '{args.x}' matches {len(x)} signals; the x axis takes one")
        x = x[0]
        plotted = {s for p in panels for s in p}
        for t in args.unit:
            if not any(convert(units[s], [t])[1] != units[s] for s in plotted):
                raise Error(f"--unit {t}: no plotted signal is in {UNITS[t][0]}"
                            + (f" or {UNITS[t][0]}/..." if UNITS[t][2] else ""))
        for o in args.out:
            if os.path.splitext(o)[1].lower() not in (".png", ".svg", ".pdf"):
                raise Error(f"-o {o}: the extension must be .png, .svg or .pdf")
        plt = import_pyplot()
    except Error as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2

    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.2 * len(panels) + 0.6), squeeze=False)
    for ax, p in zip(axes[:, 0], panels):
        shown = []
        for s in p:
            factor, unit = convert(units[s], args.unit)
            ax.plot(data[x], [v * factor for v in data[s]], label=s, linewidth=1.2)
            if unit not in shown:
                shown.append(unit)
        ax.set_ylabel(", ".join(f"[{u}]" for u in shown))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel(f"{x} [{units[x]}]")
    if args.title:
        fig.suptitle(args.title + (("\n" + args.note) if args.note else ""), fontsize=10)
    fig.tight_layout()
    for o in args.out:
        fig.savefig(o, dpi=args.dpi)
    return 0


if __name__ == "__main__":
    sys.exit(main())
