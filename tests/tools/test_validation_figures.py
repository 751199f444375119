#!/usr/bin/env python3
"""The validation figures of runtime/tools/shared_control.py in the publication style, drawn from
the validation scenario's golden log (tests/golden/validation.log.csv, the real run's header and
every Nth row) as both runs: no [R] note in the figures (it is in the caption files), PNG at
300 dpi and PDF, legends that overlap no panel and no text, the desired and reference traces under
the actual ones yet wider, so they stay visible, and the 0.087 rad line labelled.

  test_validation_figures.py      (with Debian's /usr/bin/python3: numpy, yaml, matplotlib)
"""

import os
import struct
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "runtime", "tools"))
import shared_control as sc  # noqa: E402

FIGURES = ["fig_roll_pitch", "fig_joint_velocities", "fig_actuator3", "fig_trajectories"]


def png_dpi(path):
    """The resolution a PNG's pHYs chunk gives, in dots per inch (x, y)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    i = 8
    while i < len(data):
        n, kind = struct.unpack(">I4s", data[i:i + 8])
        if kind == b"pHYs":
            x, y, unit = struct.unpack(">IIB", data[i + 8:i + 17])
            assert unit == 1, "pHYs in metres"
            return x * 0.0254, y * 0.0254
        i += 12 + n
    raise AssertionError(f"{path}: no pHYs chunk")


class PublicationFigures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        log = sc.read_log(os.path.join(ROOT, "tests", "golden", "validation.log.csv"))
        cls.figs = dict(sc.figures({m: log for m in sc.MODES}, cls.dir.name, publication=True, keep=True))
        for fig in cls.figs.values():
            fig.canvas.draw()

    @classmethod
    def tearDownClass(cls):
        import matplotlib.pyplot as plt

        plt.close("all")
        cls.dir.cleanup()

    def test_files_300_dpi_png_and_pdf_with_captions(self):
        self.assertEqual(sorted(self.figs), sorted(FIGURES))
        for name in FIGURES:
            base = os.path.join(self.dir.name, name)
            x, y = png_dpi(base + ".png")
            self.assertAlmostEqual(x, 300, delta=0.5, msg=name)
            self.assertAlmostEqual(y, 300, delta=0.5, msg=name)
            with open(base + ".pdf", "rb") as f:
                self.assertEqual(f.read(5), b"%PDF-", name)
            with open(base + ".caption.txt") as f:
                caption = f.read()
            self.assertIn("[R]", caption, name)
            self.assertIn(sc.NOTE, caption, name)

    def texts(self, fig):
        """Every visible text of the figure but the legends': titles, labels, tick labels, notes."""
        out = [t for t in fig.texts if t.get_visible() and t.get_text()]
        for ax in fig.axes:
            for t in [ax.title, ax.xaxis.label, ax.yaxis.label, *ax.texts,
                      *ax.get_xticklabels(), *ax.get_yticklabels()]:
                if t.get_visible() and t.get_text():
                    out.append(t)
        return out

    def test_no_note_in_the_figures(self):
        for name, fig in self.figs.items():
            self.assertIsNone(fig._suptitle, name)
            for t in self.texts(fig):
                self.assertNotIn("[R]", t.get_text(), name)
                self.assertNotIn("reconstructed", t.get_text(), name)

    def test_legends_cover_no_panel_and_no_label(self):
        for name, fig in self.figs.items():
            r = fig.canvas.get_renderer()
            legends = [ax.get_legend() for ax in fig.axes if ax.get_legend()]
            self.assertTrue(legends, name)
            for lg in legends:
                box = lg.get_window_extent(r)
                for ax in fig.axes:
                    self.assertFalse(box.overlaps(ax.get_window_extent(r)), f"{name}: a legend covers a panel")
                for t in self.texts(fig):
                    self.assertFalse(box.overlaps(t.get_window_extent(r)),
                                     f"{name}: a legend covers the text '{t.get_text()}'")
                self.assertTrue(fig.bbox.contains(box.x1 - 1, box.y1 - 1), f"{name}: a legend outside the figure")

    def test_desired_and_references_visible_under_the_actual_traces(self):
        checked = 0
        for name in ("fig_joint_velocities", "fig_trajectories"):
            for ax in self.figs[name].axes:
                lines = [ln for ln in ax.get_lines() if not ln.get_label().startswith("_")]
                under = [ln for ln in lines if "desired" in ln.get_label() or "reference" in ln.get_label()]
                self.assertEqual(len(under), 1, name)
                for ln in lines:
                    if ln is under[0]:
                        continue
                    self.assertLess(under[0].get_zorder(), ln.get_zorder(), f"{name}: drawn under {ln.get_label()}")
                    self.assertGreaterEqual(under[0].get_linewidth(), 3 * ln.get_linewidth(),
                                            f"{name}: wide enough to show beside {ln.get_label()}")
                    checked += 1
        self.assertEqual(checked, 4 + 4)  # four joints' actual traces, two runs in each of two panels

    def test_the_0087_rad_line_is_labelled(self):
        roll = self.figs["fig_roll_pitch"].axes[0]
        marks = [t for t in roll.texts if "0.087 rad" in t.get_text()]
        self.assertEqual(len(marks), 1)
        self.assertAlmostEqual(marks[0].xy[1], 0.087)
        self.assertTrue(any(list(ln.get_ydata()) == [0.087, 0.087] for ln in roll.get_lines()), "the line itself")


if __name__ == "__main__":
    unittest.main()
