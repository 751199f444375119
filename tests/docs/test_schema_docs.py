#!/usr/bin/env python3
"""The checker of the generated key tables (schema_docs.py), on Markdown files of its own, with
the real vmsim binary: a stale table fails naming the update command, update makes it pass, and
broken markers or unknown schemas fail.

  test_schema_docs.py --vmsim BIN
"""

import argparse
import contextlib
import io
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import schema_docs  # noqa: E402

VMSIM = None


def run(action, *files):
    err = io.StringIO()
    out = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        rc = schema_docs.main([action, "--vmsim", VMSIM, *files])
    return rc, out.getvalue() + err.getvalue()


class SchemaDocs(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def doc(self, text):
        path = os.path.join(self.dir.name, "doc.md")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def table(self, name):
        return subprocess.run([VMSIM, "schema", "--markdown", name], check=True, capture_output=True,
                              text=True).stdout

    def test_a_stale_table_fails_and_update_rewrites_it(self):
        want = self.table("rig-file")
        self.assertIn("| `sources[].name` |", want)
        stale = want.replace("`0.35`", "`0.5`")
        self.assertNotEqual(stale, want)
        path = self.doc("# Doc\n\ntext\n\n<!-- vmsim schema rig-file -->\n" + stale + "<!-- end -->\n\nafter\n")
        rc, msg = run("check", path)
        self.assertEqual(rc, 1, msg)
        self.assertIn("doc.md:5: the table of `vmsim schema rig-file --markdown` differs", msg)
        self.assertIn("-| `steering_feel.stiffness_Nm_per_rad`", msg)
        self.assertIn("update_schema_docs", msg)
        rc, msg = run("update", path)
        self.assertEqual(rc, 0, msg)
        with open(path, encoding="utf-8") as f:
            self.assertEqual(f.read(),
                             "# Doc\n\ntext\n\n<!-- vmsim schema rig-file -->\n" + want + "<!-- end -->\n\nafter\n")
        rc, msg = run("check", path)
        self.assertEqual(rc, 0, msg)
        self.assertIn("1 generated tables match", msg)

    def test_an_empty_block_is_filled(self):
        path = self.doc("<!-- vmsim schema rig-source/replay -->\n<!-- end -->\n")
        self.assertEqual(run("check", path)[0], 1)
        self.assertEqual(run("update", path)[0], 0)
        with open(path, encoding="utf-8") as f:
            self.assertIn("| `start_at_s` |", f.read())
        self.assertEqual(run("check", path)[0], 0)

    def test_broken_markers_and_unknown_schemas_fail(self):
        rc, msg = run("check", self.doc("<!-- vmsim schema rig-file -->\n| x |\n"))
        self.assertEqual(rc, 1)
        self.assertIn("has no '<!-- end -->'", msg)
        rc, msg = run("check", self.doc("text\n<!-- end -->\n"))
        self.assertEqual(rc, 1)
        self.assertIn("doc.md:2: '<!-- end -->' without", msg)
        rc, msg = run("check", self.doc("<!-- vmsim schema rig-fiel -->\n<!-- end -->\n"))
        self.assertEqual(rc, 1)
        self.assertIn("did you mean 'rig-file'?", msg)
        rc, msg = run("check", self.doc("no tables\n"))
        self.assertEqual(rc, 1)
        self.assertIn("no '<!-- vmsim schema NAME -->' or '<!-- vmsim dds-topics -->' tables", msg)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--vmsim", required=True)
    a, rest = ap.parse_known_args()
    VMSIM = a.vmsim
    unittest.main(argv=[sys.argv[0], "-v", *rest])
