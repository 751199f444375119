#!/usr/bin/env python3
"""The tables in docs/ that vmsim prints, checked or rewritten: the key tables from the blocks'
schemas, and the DDS topic table from the one topic table (runtime/dds/topics.h).

A generated table sits between two marker lines in a Markdown file:

    <!-- vmsim schema NAME -->
    | Key | Type | Default | Meaning |
    ...
    <!-- end -->

and is exactly what `vmsim schema --markdown NAME` prints (NAME: a block, a section, a
configuration file such as rig-file, or CATEGORY/KIND). Likewise `<!-- vmsim dds-topics -->` and
`vmsim dds-topics --markdown`.

  schema_docs.py check  --vmsim BIN [FILE.md ...]   exit 1 naming each table that differs (a diff) and
                                                    the command that updates them
  schema_docs.py update --vmsim BIN [FILE.md ...]   rewrite the tables from the schemas
  (without files: every docs/*.md)
"""

import argparse
import difflib
import glob
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BEGIN = re.compile(r"^<!-- vmsim (schema \S+|dds-topics) -->\s*$")
END = re.compile(r"^<!-- end -->\s*$")
UPDATE = ("cmake --build build/<preset> --target update_schema_docs  "
          "(or: tests/docs/schema_docs.py update --vmsim build/<preset>/runtime/vmsim)")


class DocError(Exception):
    pass


def blocks(path, lines):
    """(name, first line index of the table, index of the end marker) of every generated table."""
    out = []
    i = 0
    while i < len(lines):
        m = BEGIN.match(lines[i])
        if END.match(lines[i]):
            raise DocError("%s:%d: '<!-- end -->' without a '<!-- vmsim schema NAME -->' or '<!-- vmsim dds-topics -->' before it" % (path, i + 1))
        if not m:
            i += 1
            continue
        j = i + 1
        while j < len(lines) and not END.match(lines[j]):
            if BEGIN.match(lines[j]):
                raise DocError("%s:%d: a '<!-- vmsim %s -->' block is not closed before line %d"
                               % (path, i + 1, m.group(1), j + 1))
            j += 1
        if j == len(lines):
            raise DocError("%s:%d: '<!-- vmsim %s -->' has no '<!-- end -->'" % (path, i + 1, m.group(1)))
        out.append((m.group(1), i + 1, j))
        i = j + 1
    return out


def generated(vmsim, name, cache):
    if name not in cache:
        words = name.split()
        r = subprocess.run([vmsim, words[0], "--markdown"] + words[1:], capture_output=True, text=True)
        if r.returncode != 0:
            raise DocError("`vmsim %s --markdown %s` failed (exit %d): %s"
                           % (words[0], " ".join(words[1:]), r.returncode, (r.stderr or r.stdout).strip()))
        cache[name] = r.stdout.splitlines(keepends=True)
    return cache[name]


def process(path, vmsim, update, cache):
    """Returns the messages about stale tables (check) or rewrites them (update)."""
    with open(path, encoding="utf-8") as f:
        lines = f.readlines()
    stale = []
    new = list(lines)
    for name, start, end in reversed(blocks(os.path.relpath(path, ROOT), lines)):
        want = generated(vmsim, name, cache)
        have = lines[start:end]
        if have == want:
            continue
        rel = os.path.relpath(path, ROOT)
        diff = "".join(difflib.unified_diff(have, want, "%s (line %d)" % (rel, start + 1),
                                            "vmsim %s --markdown" % name, n=1))
        stale.append("%s:%d: the table of `vmsim %s --markdown` differs from what vmsim prints:\n%s"
                     % (rel, start, name, diff))
        new[start:end] = want
    if update and stale:
        with open(path, "w", encoding="utf-8") as f:
            f.writelines(new)
    return list(reversed(stale))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("action", choices=["check", "update"])
    ap.add_argument("--vmsim", required=True, help="the vmsim binary")
    ap.add_argument("files", nargs="*", help="Markdown files (default: docs/*.md)")
    a = ap.parse_intermixed_args(argv)
    files = a.files or sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    cache = {}
    stale = []
    tables = 0
    try:
        for path in files:
            with open(path, encoding="utf-8") as f:
                tables += len(blocks(os.path.relpath(path, ROOT), f.readlines()))
            stale += process(path, a.vmsim, a.action == "update", cache)
    except (DocError, OSError) as e:
        print("FAIL: %s" % e, file=sys.stderr)
        return 1
    if a.action == "update":
        print("%d of %d generated tables rewritten" % (len(stale), tables))
        return 0
    if stale:
        for s in stale:
            print(s, file=sys.stderr)
        print("FAIL: %d of %d generated tables differ from the schemas; update them with\n  %s"
              % (len(stale), tables, UPDATE), file=sys.stderr)
        return 1
    if tables == 0:
        print("FAIL: no '<!-- vmsim schema NAME -->' or '<!-- vmsim dds-topics -->' tables in %s" % ", ".join(files), file=sys.stderr)
        return 1
    print("%d generated tables match the schemas" % tables)
    return 0


if __name__ == "__main__":
    sys.exit(main())
