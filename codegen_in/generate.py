#!/usr/bin/python3
"""Generate vmsim's model code: codegen_in/<model>/model.py -> generated/<model>/.

Usage:
  generate.py                 write generated/ from codegen_in/ (what the 'regenerate' target runs)
  generate.py --out DIR       write into DIR instead
  generate.py --check         generate into a temporary folder and compare with generated/;
                              exit 1 with a unified diff when they differ
  generate.py --list          list the models and their sources

Runs under Debian's /usr/bin/python3 with python3-sympy and python3-yaml (ci/setup installs them).
Output is byte-identical on every run: no dates, no host names, no SymPy version in it.
"""

import argparse
import difflib
import importlib
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)

from vmsimgen import GENERATOR, SYMPY_SERIES, emit  # noqa: E402


def model_dirs():
    return sorted(d for d in os.listdir(HERE)
                  if os.path.isfile(os.path.join(HERE, d, "model.py")) and d != "vmsimgen" and not d.startswith((".", "_")))


def build_models(names=None, verbose=True):
    models = []
    for d in model_dirs():
        if names and d not in names:
            continue
        t0 = time.monotonic()
        mod = importlib.import_module(f"{d}.model")
        m = mod.build(REPO)
        m.validate()
        if verbose:
            print(f"generate: {m.name}: {len(m.states)} states, {len(m.inputs)} inputs, "
                  f"{len(m.outputs)} outputs, {len(m.params)} parameters "
                  f"(built in {time.monotonic() - t0:.1f} s)", file=sys.stderr)
        models.append(m)
    return models


def render(models, verbose=True):
    files = {}
    for m in models:
        t0 = time.monotonic()
        files.update(emit.emit_model(m))
        if verbose:
            print(f"generate: {m.name}: emitted in {time.monotonic() - t0:.1f} s", file=sys.stderr)
            if m.batch_why:
                print(f"generate: {m.name}: no batched forms: {m.batch_why}", file=sys.stderr)
    files.update(emit.emit_common(models))
    return files


def write_tree(files, out):
    if os.path.isdir(out) and os.listdir(out) and not os.path.isfile(os.path.join(out, "vmsim_model.h")):
        raise SystemExit(f"generate: refusing to write into {out}: it is not empty and holds no generated tree")
    for rel, text in sorted(files.items()):
        path = os.path.join(out, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        old = None
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                old = f.read()
        if old != text:
            tmp = path + ".tmp"
            with open(tmp, "w", encoding="utf-8", newline="\n") as f:
                f.write(text)
            os.replace(tmp, path)
    # remove files that are no longer generated
    for root, _, names in os.walk(out):
        for n in names:
            rel = os.path.relpath(os.path.join(root, n), out)
            if rel not in files:
                os.remove(os.path.join(root, n))


def read_tree(root):
    out = {}
    if not os.path.isdir(root):
        return out
    for r, _, names in os.walk(root):
        for n in names:
            p = os.path.join(r, n)
            with open(p, encoding="utf-8", errors="replace") as f:
                out[os.path.relpath(p, root)] = f.read()
    return out


def check(files, generated):
    have = read_tree(generated)
    diffs = []
    for rel in sorted(set(files) | set(have)):
        a = have.get(rel)
        b = files.get(rel)
        if a == b:
            continue
        if a is None:
            diffs.append(f"missing in generated/: {rel}\n")
            continue
        if b is None:
            diffs.append(f"not generated from codegen_in/ (stale file): generated/{rel}\n")
            continue
        d = difflib.unified_diff(a.splitlines(True), b.splitlines(True), f"generated/{rel}",
                                 f"regenerated/{rel}", n=2)
        diffs.append("".join(d))
    return diffs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--out", default=os.path.join(REPO, "generated"), help="output folder (default: generated/)")
    ap.add_argument("--check", action="store_true", help="compare with generated/ instead of writing")
    ap.add_argument("--list", action="store_true", help="list the models")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)

    import sympy
    if sympy.__version__.split(".")[:2] != SYMPY_SERIES.split("."):
        print(f"generate.py: SymPy {sympy.__version__} ({sys.executable}); generated/ is written with Debian's "
              f"python3-sympy {SYMPY_SERIES}, whose code differs: run /usr/bin/python3 codegen_in/generate.py "
              "or cmake --build <build dir> --target regenerate", file=sys.stderr)
        return 2

    if args.list:
        for m in build_models(verbose=False):
            print(f"{m.name}: {m.description}\n  sources: {', '.join(m.source_files)}")
        return 0
    models = build_models(verbose=not args.quiet)
    files = render(models, verbose=not args.quiet)
    if args.check:
        with tempfile.TemporaryDirectory() as tmp:
            write_tree(files, tmp)  # the same path as a real run, then compare
            diffs = check(read_tree(tmp), args.out)
        if diffs:
            text = "".join(diffs)
            lines = text.splitlines()
            if len(lines) > 400:
                text = "\n".join(lines[:400]) + f"\n... ({len(lines) - 400} more diff lines)\n"
            sys.stdout.write(text)
            print(f"\ngenerated/ differs from codegen_in/ ({len(diffs)} file(s)).\n"
                  "Regenerate and commit:\n  cmake --build build --target regenerate\n"
                  "or:\n  /usr/bin/python3 codegen_in/generate.py", file=sys.stderr)
            return 1
        print(f"generated/ is current ({len(files)} files, {GENERATOR})", file=sys.stderr)
        return 0
    write_tree(files, args.out)
    if not args.quiet:
        print(f"generate: wrote {len(files)} files to {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
