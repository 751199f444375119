#!/usr/bin/env python3
"""The key tables in docs/ are printed from the blocks' declared schemas.

A generated table sits between two marker lines:

    <!-- vmsim schema NAME -->
    | Key | Type | Default | Meaning |
    ...
    <!-- end -->

and is exactly what `vmsim schema --markdown NAME` prints.

  schema_docs.py check  --vmsim build/release/runtime/vmsim    fail, naming each stale table
  schema_docs.py update --vmsim build/release/runtime/vmsim    rewrite the tables in place
"""

import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLOCK = re.compile(r"(<!-- vmsim schema ([^ ]+) -->\n)(.*?)(<!-- end -->)", re.S)


def printed(vmsim, name):
    p = subprocess.run([vmsim, "schema", "--markdown", name], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    if p.returncode != 0:
        raise SystemExit("schema_docs: `vmsim schema --markdown %s` failed: %s" % (name, p.stderr.strip()))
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
                stale.append("%s: table of `vmsim schema %s`" % (os.path.relpath(path, ROOT), m.group(2)))
            return m.group(1) + want + m.group(4)

        new = BLOCK.sub(replace, text)
        if args.action == "update" and new != text:
            with open(path, "w", encoding="utf-8") as f:
                f.write(new)
    if args.action == "update":
        print("schema_docs: %d tables, %d rewritten" % (tables, len(stale)))
        return 0
    if stale:
        print("schema_docs: FAIL: these tables differ from the schemas the blocks declare:")
        for s in stale:
            print("  " + s)
        print("Update them with: tests/docs/schema_docs.py update --vmsim %s" % args.vmsim)
        return 1
    if tables == 0:
        print("schema_docs: FAIL: no generated table found in docs/ (markers <!-- vmsim schema NAME -->)")
        return 1
    print("schema_docs: %d tables match the schemas" % tables)
    return 0


if __name__ == "__main__":
    sys.exit(main())
