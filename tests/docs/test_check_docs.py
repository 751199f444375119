#!/usr/bin/env python3
"""The checker of the documents (check_docs.py) on a small repository of its own: each kind of
fault is found and named with its file and line, and a clean tree passes.

  test_check_docs.py
"""

import contextlib
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_docs  # noqa: E402

README = """# Tool

See [the guide](docs/guide.md), [its set-up](docs/guide.md#set-up-once), ![a figure](docs/img/a.png),
[the web](https://example.org) and [this part](#tool).

| Scenario | What |
|---|---|
| [`scenarios/a.yaml`](scenarios/a.yaml) | one |
| `scenarios/b.yaml` | two |

```sh
cat [not a link](nowhere.md)
```
"""
GUIDE = """# Guide

## Set-up, once

Back to the [README](../README.md).
"""


class CheckDocs(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)
        self.root = os.path.join(self.dir.name, "repo")
        self.write("README.md", README)
        self.write("docs/guide.md", GUIDE)
        self.write("docs/img/a.png", "png")
        self.write("scenarios/a.yaml", "# a scenario\n")
        self.write("scenarios/b.yaml", "# another\n")

    def write(self, rel, text):
        path = os.path.join(self.root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)

    def run_check(self):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            rc = check_docs.main(["--root", self.root])
        return rc, out.getvalue()

    def test_a_clean_tree_passes(self):
        rc, out = self.run_check()
        self.assertEqual(rc, 0, out)

    def test_broken_links_anchors_and_links_out_of_the_repository(self):
        self.write("docs/guide.md", GUIDE + "[gone](missing.md), [anchor](../README.md#nothing), "
                   "[design](../../shared/design/x.md), [abs](/etc/passwd)\n")
        os.makedirs(os.path.join(self.dir.name, "shared", "design"))
        self.write("../shared/design/x.md", "# outside\n")
        rc, out = self.run_check()
        self.assertEqual(rc, 1)
        self.assertIn("docs/guide.md:6: link 'missing.md': no such file docs/missing.md", out)
        self.assertIn("docs/guide.md:6: link '../README.md#nothing': README.md has no heading with the anchor #nothing",
                      out)
        self.assertIn("docs/guide.md:6: link '../../shared/design/x.md': points outside the repository", out)
        self.assertIn("docs/guide.md:6: link '/etc/passwd': an absolute path", out)
        self.assertIn("docs/guide.md:6: '../shared/': names a file outside the repository", out)
        self.assertEqual(out.count("FAIL"), 5, out)

    def test_the_scenario_table_lists_every_shipped_scenario_once(self):
        self.write("scenarios/c.yaml", "# new\n")
        self.write("README.md", README.replace("| `scenarios/b.yaml` | two |", "| `scenarios/b.yaml` | two |\n"
                                               "| `scenarios/a.yaml` | again |\n| `scenarios/old.yaml` | gone |"))
        rc, out = self.run_check()
        self.assertEqual(rc, 1)
        self.assertIn("README.md: the scenario table lacks scenarios/c.yaml", out)
        self.assertIn("README.md:10: the scenario table lists a more than once", out)
        self.assertIn("README.md:11: the scenario table lists 'old', which is not a file scenarios/*.yaml", out)

    def test_history_wording_and_files_outside(self):
        self.write("scenarios/b.yaml", "# the simulated human of issue 5 comes later\n# see ../shared/design/a.md\n")
        self.write("docs/guide.md", GUIDE + "A stub, kept until the real one.\n")
        rc, out = self.run_check()
        self.assertEqual(rc, 1)
        self.assertIn("scenarios/b.yaml:1: 'issue 5'", out)
        self.assertIn("scenarios/b.yaml:2: '../shared/': names a file outside the repository", out)
        self.assertIn("docs/guide.md:6: 'kept until'", out)


if __name__ == "__main__":
    unittest.main()
