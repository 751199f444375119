#!/usr/bin/env python3
"""The generated tables in docs/ are printed by vmsim: the key tables from the blocks' declared
schemas, the DDS topic table from the topic table (runtime/dds/topics.h).

A generated table sits between two marker lines:

    <!-- vmsim schema NAME -->
    | Key | Type | Default | Meaning |
    ...
    <!-- end -->

and is exactly what `vmsim schema --markdown NAME` prints; likewise `<!-- vmsim dds-topics -->`
and `vmsim dds-topics --markdown`.

  schema_docs.py check  --vmsim build/release/runtime/vmsim    fail, naming each stale table
  schema_docs.py update --vmsim build/release/runtime/vmsim    rewrite the tables in place
"""

import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLOCK = re.compile(r"(<!-- vmsim ((?:schema [^ ]+)|dds-topics) -->\n)(.*?)(<!-- end -->)", re.S)


def printed(vmsim, what):
    """`vmsim schema --markdown NAME` for "schema NAME", `vmsim dds-topics --markdown` for "dds-topics"."""
    words = what.split()
    cmd = [vmsim, words[0], "--markdown"] + words[1:]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        raise SystemExit("schema_docs: `%s` failed: %s" % (" ".join(["vmsim"] + cmd[1:]), p.stderr.strip()))
    return p.stdout


def docs_files():
    d = os.path.join(ROOT, "docs")
    return sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith(".md"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("action", choices=["check", "update"])
    ap.add_argument("--vmsim", required=True)
    args = ap.parse_args()
    stale, tables = [], 0
    for path in docs_files():
        with open(path, encoding="utf-8") as f:
            text = f.read()

        def replace(m):
            nonlocal tables
            tables += 1
            want = printed(args.vmsim, m.group(2))
            if m.group(3) != want:
                stale.append("%s: table of `vmsim %s`" % (os.path.relpath(path, ROOT), m.group(2)))
            return m.group(1) + want + m.group(4)

        new = BLOCK.sub(replace, text)
        if args.action == "update" and new != text:
            with open(path, "w", encoding="utf-8") as f:
                f.write(new)
    if args.action == "update":
        print("schema_docs: %d tables, %d rewritten" % (tables, len(stale)))
        return 0
    if stale:
        print("schema_docs: FAIL: these tables differ from what vmsim prints "
              "(the blocks' schemas, the DDS topic table):")
        for s in stale:
            print("  " + s)
        print("Update them with: tests/docs/schema_docs.py update --vmsim %s" % args.vmsim)
        return 1
    if tables == 0:
        print("schema_docs: FAIL: no generated table found in docs/ (markers <!-- vmsim schema NAME -->, "
              "<!-- vmsim dds-topics -->)")
        return 1
    print("schema_docs: %d tables match what vmsim prints" % tables)
    return 0


if __name__ == "__main__":
    sys.exit(main())
