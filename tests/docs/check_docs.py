#!/usr/bin/env python3
"""Checks of the user-facing documents that need nothing built (tests/docs, label `script`):

- every relative link and image in README.md, docs/*.md and codegen_in/README.md resolves to a file
  in the repository, and a link's #anchor to a heading of its target; no link leaves the repository
  (../shared/..., /work/...);
- the README's scenario table lists every shipped scenario (scenarios/*.yaml) once, and nothing else;
- no user-facing text (those documents, the scenario and rig files) speaks of issues by number or
  names files outside the repository;
- with --vmsim, the sizes in the README's model table (states, inputs, outputs, parameters) are
  those `vmsim models` prints, and no `--help` of vmsim or its subcommands has such wording.

  check_docs.py [--root DIR] [--vmsim BIN]   exit 0 when all hold; else 1, naming file, line and fault
"""

import argparse
import glob
import os
import re
import subprocess
import sys

LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
FENCE = re.compile(r"^\s*(```|~~~)")
HISTORY = re.compile(r"\bissues? #?\d+|\bkept until\b", re.IGNORECASE)
OUTSIDE = re.compile(r"\.\./shared/|/work/")


def documents(root):
    docs = [os.path.join(root, "README.md"), os.path.join(root, "codegen_in", "README.md")]
    docs += sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    return [d for d in docs if os.path.exists(d)]


def prose_lines(path):
    """(line number, text) of the lines outside fenced code blocks, inline code removed."""
    inside = False
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, start=1):
            if FENCE.match(line):
                inside = not inside
                continue
            if not inside:
                yield n, re.sub(r"`[^`]*`", "", line)


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"`([^`]*)`", r"\1", heading.strip().lower())
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path):
    out, seen = set(), {}
    for _, line in prose_lines(path):
        m = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m:
            s = slug(m.group(2))
            n = seen.get(s, 0)
            seen[s] = n + 1
            out.add(s if n == 0 else f"{s}-{n}")
    return out


def check_links(root):
    bad = []
    root_real = os.path.realpath(root)
    for doc in documents(root):
        rel_doc = os.path.relpath(doc, root)
        for n, line in prose_lines(doc):
            for target in LINK.findall(line):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.IGNORECASE):  # http:, https:, mailto:
                    continue
                path, _, anchor = target.partition("#")
                where = f"{rel_doc}:{n}: link '{target}'"
                if path.startswith("/"):
                    bad.append(f"{where}: an absolute path; link to a file in the repository, relatively")
                    continue
                dest = os.path.realpath(os.path.join(os.path.dirname(doc), path)) if path else doc
                if os.path.commonpath([root_real, dest]) != root_real:
                    bad.append(f"{where}: points outside the repository")
                elif not os.path.exists(dest):
                    bad.append(f"{where}: no such file {os.path.relpath(dest, root_real)}")
                elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                    bad.append(f"{where}: {os.path.relpath(dest, root_real)} has no heading with the anchor "
                               f"#{anchor}")
    return bad


def check_scenario_table(root):
    """The README table whose first column is headed `Scenario` lists each scenarios/*.yaml once."""
    readme = os.path.join(root, "README.md")
    shipped = sorted(os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(root, "scenarios", "*.yaml")))
    listed, in_table, found = [], False, False
    with open(readme, encoding="utf-8") as f:
        for n, line in enumerate(f, start=1):
            cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.lstrip().startswith("|") else None
            if cells is None:
                in_table = False
                continue
            if cells[0] == "Scenario":
                in_table = found = True
                continue
            if in_table and not set(cells[0]) <= set("-: "):
                m = re.search(r"scenarios/([\w.-]+)\.yaml", cells[0])
                listed.append((m.group(1) if m else cells[0], n))
    if not found:
        return ["README.md: no scenario table (a table whose first column is headed 'Scenario')"]
    bad = []
    names = [name for name, _ in listed]
    for name in shipped:
        if name not in names:
            bad.append(f"README.md: the scenario table lacks scenarios/{name}.yaml")
    for name, n in listed:
        if name not in shipped:
            bad.append(f"README.md:{n}: the scenario table lists '{name}', which is not a file scenarios/*.yaml")
        elif names.count(name) > 1:
            bad.append(f"README.md:{n}: the scenario table lists {name} more than once")
    return bad


def check_history(root):
    files = documents(root) + sorted(glob.glob(os.path.join(root, "scenarios", "**", "*.yaml"), recursive=True))
    files.append(os.path.join(root, "hal", "rig_example.yaml"))
    bad = []
    for path in files:
        if not os.path.exists(path):
            continue
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, start=1):
                m = HISTORY.search(line)
                if m:
                    bad.append(f"{os.path.relpath(path, root)}:{n}: '{m.group(0)}': user-facing text speaks of the "
                               f"software, not of how it was built")
                m = OUTSIDE.search(line)
                if m:
                    bad.append(f"{os.path.relpath(path, root)}:{n}: '{m.group(0)}': names a file outside the "
                               f"repository")
    return bad


SIZE = re.compile(r"(\d+) (states|inputs|outputs|parameters)\b")


def check_models(root, vmsim):
    """The README's model table (first column headed `Model`) against `vmsim models`."""
    p = subprocess.run([vmsim, "models"], capture_output=True, text=True)
    if p.returncode != 0:
        return [f"{vmsim} models exited with {p.returncode}: {p.stderr.strip()}"]
    sizes, name = {}, None
    for line in p.stdout.splitlines():
        m = re.match(r"^([\w-]+): ", line)
        if m:
            name = m.group(1)
        elif name and SIZE.search(line):
            sizes[name] = {kind: int(n) for n, kind in SIZE.findall(line)}
    bad, in_table, rows = [], False, 0
    with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
        for n, line in enumerate(f, start=1):
            if not line.lstrip().startswith("|"):
                in_table = False
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if cells[0] == "Model":
                in_table = True
                continue
            m = re.match(r"^`([\w-]+)`$", cells[0])
            if not in_table or not m:
                continue
            rows += 1
            model = m.group(1)
            if model not in sizes:
                bad.append(f"README.md:{n}: model '{model}' is not one that `vmsim models` lists ({', '.join(sizes)})")
                continue
            for num, kind in SIZE.findall(cells[-1]):
                if int(num) != sizes[model].get(kind):
                    bad.append(f"README.md:{n}: {model} has {sizes[model].get(kind)} {kind}, the table says {num}")
    if rows == 0:
        bad.append("README.md: no model table (a table whose first column is headed 'Model')")
    return bad


def check_help(vmsim):
    top = subprocess.run([vmsim, "--help"], capture_output=True, text=True).stdout
    subs = re.findall(r"^  ([a-z][\w-]*)  ", top.split("Subcommands:", 1)[-1], re.MULTILINE)
    if not subs:
        return [f"{vmsim} --help lists no subcommands"]
    bad = []
    for cmd in [[]] + [[c] for c in subs]:
        text = subprocess.run([vmsim, *cmd, "--help"], capture_output=True, text=True).stdout
        for line in text.splitlines():
            if line.startswith("Usage:"):  # names the binary where it lies
                continue
            m = HISTORY.search(line) or OUTSIDE.search(line)
            if m:
                bad.append(f"vmsim {' '.join(cmd + ['--help'])}: '{m.group(0)}' in: {line.strip()}")
    return bad


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    ap.add_argument("--vmsim", help="the vmsim binary: also check the README's model sizes")
    a = ap.parse_args(argv)
    bad = check_links(a.root) + check_scenario_table(a.root) + check_history(a.root)
    if a.vmsim:
        bad += check_models(a.root, a.vmsim) + check_help(a.vmsim)
    for b in bad:
        print(f"FAIL: {b}")
    if not bad:
        print(f"docs: the links of {len(documents(a.root))} documents resolve, the scenario table is complete, "
              f"no history wording" + (", the model sizes are current" if a.vmsim else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
