#!/usr/bin/env python3
"""runtime/tools/plot_log.py on a small log of its own: globs, suggestions for unknown names, unit
conversion, the files it writes, and what it says under a python3 without matplotlib.

  test_plot_log.py          (run with a python3 that has matplotlib: Debian's /usr/bin/python3)
"""

import contextlib
import io
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = os.path.join(ROOT, "runtime", "tools", "plot_log.py")
sys.path.insert(0, os.path.dirname(TOOL))
import plot_log  # noqa: E402

LOG = """t [s],p_A_arm_Pa [Pa],p_B_arm_Pa [Pa],joint_slew_rad [rad],joint_slew_rate_radps [rad/s],chassis_roll_rad [rad]
0,100000,200000,0.5,1,0.1
0.5,150000,250000,1,2,0.2
"""


def run(*args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = plot_log.main(list(args))
        except SystemExit as e:  # argparse
            rc = e.code
    return rc, out.getvalue() + err.getvalue()


class PlotLog(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)
        self.log = os.path.join(self.dir.name, "log.csv")
        with open(self.log, "w") as f:
            f.write(LOG)
        _, _, self.names = plot_log.read(self.log)

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def test_globs_expand_in_the_logs_order(self):
        self.assertEqual(plot_log.resolve("p_*_Pa", self.names), ["p_A_arm_Pa", "p_B_arm_Pa"])
        self.assertEqual(plot_log.resolve("joint_slew_*", self.names), ["joint_slew_rad", "joint_slew_rate_radps"])
        self.assertEqual(plot_log.resolve("p_[B]_arm_Pa", self.names), ["p_B_arm_Pa"])
        self.assertEqual(plot_log.resolve("chassis_roll_rad", self.names), ["chassis_roll_rad"])

    def test_unknown_names_are_refused_with_the_closest_ones(self):
        rc, text = run(self.log, "-s", "chasis_roll_rad", "-o", self.path("x.png"))
        self.assertEqual(rc, 2)
        self.assertIn("has no signal 'chasis_roll_rad' (did you mean chassis_roll_rad?)", text)
        rc, text = run(self.log, "-s", "joint_slew", "-o", self.path("x.png"))
        self.assertIn("did you mean joint_slew_rad, joint_slew_rate_radps?", text)
        rc, text = run(self.log, "-s", "q_*_Pa", "-o", self.path("x.png"))
        self.assertEqual(rc, 2)
        self.assertIn("no signal matches 'q_*_Pa'", text)
        self.assertFalse(os.path.exists(self.path("x.png")))

    def test_units_convert(self):
        self.assertEqual(plot_log.convert("Pa", ["bar"]), (1e-5, "bar"))
        f, u = plot_log.convert("rad/s", ["bar", "deg"])
        self.assertAlmostEqual(f, 57.29577951308232)
        self.assertEqual(u, "deg/s")
        self.assertEqual(plot_log.convert("m^3/s", ["L/min"]), (6e4, "L/min"))
        self.assertEqual(plot_log.convert("m/s", ["mm"]), (1e3, "mm/s"))
        self.assertEqual(plot_log.convert("m^3/s", ["mm"]), (1.0, "m^3/s"), "m^3 is not m")
        self.assertEqual(plot_log.convert("Pa/s", ["bar"]), (1.0, "Pa/s"), "bar converts Pa only")
        rc, text = run(self.log, "-s", "joint_slew_rad", "--unit", "bar", "-o", self.path("x.png"))
        self.assertEqual(rc, 2)
        self.assertIn("--unit bar: no plotted signal is in Pa", text)

    def test_plots_the_converted_values_into_every_file(self):
        import matplotlib.pyplot as plt

        seen = {}
        orig = plt.Figure.savefig

        def spy(fig, fname, **kw):
            for ax in fig.axes:
                seen[ax.get_ylabel()] = {ln.get_label(): list(ln.get_ydata()) for ln in ax.get_lines()}
            return orig(fig, fname, **kw)

        plt.Figure.savefig = spy
        try:
            rc, text = run(self.log, "-s", "p_*_Pa", "-s", "joint_slew_rad,joint_slew_rate_radps", "--unit", "bar",
                           "--unit", "deg", "-o", self.path("a.png"), "-o", self.path("a.pdf"), "--dpi", "50")
        finally:
            plt.Figure.savefig = orig
        self.assertEqual(rc, 0, text)
        bar = seen["[bar]"]
        self.assertEqual(sorted(bar), ["p_A_arm_Pa", "p_B_arm_Pa"])
        for got, want in zip(bar["p_A_arm_Pa"] + bar["p_B_arm_Pa"], [1.0, 1.5, 2.0, 2.5]):
            self.assertAlmostEqual(got, want, places=12)
        deg = seen["[deg], [deg/s]"]
        self.assertAlmostEqual(deg["joint_slew_rad"][1], 57.29577951308232)
        self.assertAlmostEqual(deg["joint_slew_rate_radps"][1], 2 * 57.29577951308232)
        with open(self.path("a.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(self.path("a.pdf"), "rb") as f:
            self.assertEqual(f.read(5), b"%PDF-")

    def test_list(self):
        rc, text = run(self.log, "--list", "p_*")
        self.assertEqual((rc, text), (0, "p_A_arm_Pa [Pa]\np_B_arm_Pa [Pa]\n"))

    def write_mat(self, name):
        """LOG as a MAT log in the layout the `mat` kind writes (struct, NAME_units, NAME_signals)."""
        import numpy as np
        import scipy.io

        data, units = plot_log.read(self.log)[:2]
        fields = {"t": "time", "chassis_roll_rad": "chassis_roll_rad"}
        table = np.empty((len(self.names), 3), dtype=object)
        struct, unit_struct = {}, {}
        for i, n in enumerate(self.names):
            f = fields.get(n, n.replace(".", "_"))
            struct[f] = np.array(data[n]).reshape(-1, 1)
            unit_struct[f] = units[n]
            table[i] = [f, n, units[n]]
        path = self.path(name)
        scipy.io.savemat(path, {"r": struct, "r_units": unit_struct, "r_signals": table})
        return path

    def test_a_mat_log_reads_as_its_csv_with_the_same_globs_and_suggestions(self):
        mat = self.write_mat("r.mat")
        self.assertEqual(plot_log.read(mat), plot_log.read(self.log))
        rc, text = run(mat, "--list", "p_*")
        self.assertEqual((rc, text), (0, "p_A_arm_Pa [Pa]\np_B_arm_Pa [Pa]\n"))
        rc, text = run(mat, "-s", "chasis_roll_rad", "-o", self.path("x.png"))
        self.assertEqual(rc, 2)
        self.assertIn("has no signal 'chasis_roll_rad' (did you mean chassis_roll_rad?)", text)
        rc, text = run(mat, "-s", "joint_slew", "-o", self.path("x.png"))
        self.assertIn("did you mean joint_slew_rad, joint_slew_rate_radps?", text)
        with open(self.path("not.mat"), "w") as f:
            f.write("t [s]\n0\n")
        rc, text = run(self.path("not.mat"), "--list")
        self.assertEqual(rc, 2)
        self.assertIn("not.mat as a MAT file", text)

    def test_a_cut_off_last_line_of_a_part_file_is_no_row(self):
        part = self.path("log.csv.part")
        with open(part, "w") as f:
            f.write(LOG + "1,2000")
        self.assertEqual(plot_log.read(part), plot_log.read(self.log))

    def test_any_python3_through_env_and_a_clear_message_without_matplotlib(self):
        with open(TOOL) as f:
            self.assertEqual(f.readline(), "#!/usr/bin/env python3\n")
        self.assertTrue(os.access(TOOL, os.X_OK), "plot_log.py is executable")
        # -S: no site packages, so this python3 has no matplotlib (Debian keeps it in dist-packages)
        p = subprocess.run([sys.executable, "-S", TOOL, self.log, "-s", "p_A_arm_Pa", "-o", self.path("b.png")],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("cannot import matplotlib", p.stderr)
        self.assertIn("apt install python3-matplotlib", p.stderr)
        self.assertNotIn("Traceback", p.stderr)
        self.assertFalse(os.path.exists(self.path("b.png")))
        # the checks of the arguments need no matplotlib
        p = subprocess.run([sys.executable, "-S", TOOL, self.log, "--list"], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("chassis_roll_rad [rad]", p.stdout)


if __name__ == "__main__":
    unittest.main()
