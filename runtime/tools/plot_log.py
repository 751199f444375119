#!/usr/bin/python3
"""Plot signals of a vmsim CSV log (header "name [unit],...") against time or another signal.

Usage:
  plot_log.py LOG.csv -s chassis_roll_rad,chassis_pitch_rad [-s speed...] [-x t] -o out.png [--title T]

Each -s makes one panel (comma-separated signals share it). Writes PNG or SVG by the extension;
several -o may be given. Uses Debian's python3-matplotlib (ci/setup installs it).
"""

import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r)
        cols = [[] for _ in header]
        for row in r:
            for i, v in enumerate(row):
                cols[i].append(float(v))
    names, units = [], {}
    for h in header:
        name, _, unit = h.partition(" [")
        names.append(name)
        units[name] = unit.rstrip("]")
    return dict(zip(names, cols)), units


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("log")
    ap.add_argument("-s", "--signals", action="append", required=True, help="comma-separated signals for one panel")
    ap.add_argument("-x", default="t", help="signal on the x axis (default t)")
    ap.add_argument("-o", "--out", action="append", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--note", default="", help="small print under the title (e.g. '[A] assumed parameters')")
    args = ap.parse_args(argv)
    data, units = read(args.log)
    panels = [p.split(",") for p in args.signals]
    for p in panels:
        for s in p:
            if s not in data:
                sys.exit(f"plot_log.py: {args.log} has no signal '{s}'")
    if args.x not in data:
        sys.exit(f"plot_log.py: {args.log} has no signal '{args.x}'")
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.2 * len(panels) + 0.6), squeeze=False)
    for ax, p in zip(axes[:, 0], panels):
        for s in p:
            ax.plot(data[args.x], data[s], label=s, linewidth=1.2)
        us = sorted({units[s] for s in p})
        ax.set_ylabel(", ".join(f"[{u}]" for u in us))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel(f"{args.x} [{units[args.x]}]")
    if args.title:
        fig.suptitle(args.title + (("\n" + args.note) if args.note else ""), fontsize=10)
    fig.tight_layout()
    for o in args.out:
        fig.savefig(o, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
