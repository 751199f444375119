"""Unit tests of the model generator (codegen_in/vmsimgen): parameter files, printing, multibody
algebra against textbook results, determinism. Run: /usr/bin/python3 -m unittest discover -s tests/codegen"""

import os
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "codegen_in"))

import sympy as sp  # noqa: E402

from vmsimgen import emit, multibody, params  # noqa: E402
from vmsimgen.model import Model, ModelError  # noqa: E402


def write(text):
    f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
    f.write(textwrap.dedent(text))
    f.close()
    return f.name


GOOD = """\
    model: t
    parameters:
      mass_kg:
        value: 2.0
        unit: kg
        range: "> 0"
        description: a mass
        source: "[A] a guess"
      stiffness_npm:
        value: 100
        unit: N/m
        range: "[0, 1e6)"
        description: a spring
        source: "[S] somewhere"
    """


class ParameterFiles(unittest.TestCase):
    def test_good_file(self):
        _, ps = params.load(write(GOOD))
        self.assertEqual([p.name for p in ps], ["mass_kg", "stiffness_npm"])
        self.assertEqual(ps[1].value, 100.0)
        self.assertEqual(ps[0].tag, "[A]")

    def assert_error(self, text, *fragments):
        path = write(text)
        with self.assertRaises(params.ParamError) as cm:
            params.load(path)
        msg = str(cm.exception)
        self.assertIn(path, msg)
        for f in fragments:
            self.assertIn(f, msg)

    def test_missing_unit_names_file_line_and_key(self):
        self.assert_error(GOOD.replace("        unit: kg\n", ""), "parameters.mass_kg", ":3:", "missing 'unit'")

    def test_source_needs_a_tag(self):
        self.assert_error(GOOD.replace('"[A] a guess"', '"a guess"'), "parameters.mass_kg.source", "[A]")

    def test_value_must_be_a_finite_number(self):
        self.assert_error(GOOD.replace("value: 2.0", "value: two"), "parameters.mass_kg.value", "'two'")
        self.assert_error(GOOD.replace("value: 2.0", "value: .nan"), "parameters.mass_kg.value")

    def test_unknown_and_duplicate_keys(self):
        self.assert_error(GOOD.replace("unit: kg", "unit: kg\n        units: kg"), "unknown key 'units'")
        dup = GOOD.replace("      stiffness_npm:", "      mass_kg:")
        self.assert_error(dup, "duplicate key 'mass_kg'", "line 9")

    def test_ranges(self):
        _, ps = params.load(write(GOOD))
        r = ps[0].range
        self.assertEqual((r.lo, r.lo_open, r.hi, r.hi_open), (0.0, True, float("inf"), True))
        self.assertEqual(r.text(), "(0, inf)")
        self.assertEqual(ps[1].range.text(), "[0, 1e6)")
        for text, inside, outside in ((">= 0", [0, 5], [-1e-300]), ("< 2", [-1e300, 1.999], [2]),
                                      ("<= 2", [2], [2.0001]), ("[-3.1416, 3.1416]", [-3.1416, 3.1416], [3.1417]),
                                      ("(0, 1]", [1e-9, 1], [0, 1.1]), ("[0, 1)", [0], [1]),
                                      ("(-inf, inf)", [-1e300, 0, 1e300], [float("inf"), float("nan")]),
                                      ("( -1 ,+2.5e3 ]", [-0.5, 2500], [-1])):
            r = params.parse_range(text)
            for v in inside:
                self.assertTrue(r.admits(v), f"{text} admits {v}")
            for v in outside:
                self.assertFalse(r.admits(v), f"{text} refuses {v}")

    def test_every_parameter_needs_a_range(self):
        self.assert_error(GOOD.replace('        range: "> 0"\n', ""), "parameters.mass_kg", ":3:", "missing 'range'")

    def test_malformed_ranges_name_file_line_and_key(self):
        for bad, fragment in (('"0 .. 1"', "cannot read '0 .. 1'"), ('"> zero"', "cannot read"),
                              ("[0, 1]", "quote it"), ("5", "expected a quoted string"),
                              ('"[1, 0]"', "lower end must be below"), ('"[0, 0]"', "lower end must be below"),
                              ('"[-inf, 0]"', "infinite end is open"), ('"> inf"', "leaves no finite value"),
                              ('"(0, nan)"', "cannot read")):
            with self.subTest(bad=bad):
                self.assert_error(GOOD.replace('range: "> 0"', f"range: {bad}"), "parameters.mass_kg.range", ":6:",
                                  fragment)

    def test_the_default_must_lie_in_its_range(self):
        self.assert_error(GOOD.replace('range: "> 0"', 'range: "(2, 3]"'), "parameters.mass_kg.range", ":6:",
                          "default value 2.0 lies outside (2, 3]")
        self.assert_error(GOOD.replace('range: "[0, 1e6)"', 'range: "< 0"'), "parameters.stiffness_npm.range",
                          "default value 100.0 lies outside (-inf, 0)")

    def test_shipped_parameter_files_have_ranges_their_defaults_satisfy(self):
        files = [os.path.join(r, f) for r, _, fs in os.walk(os.path.join(REPO, "codegen_in")) for f in fs
                 if f.endswith(".yaml")]
        self.assertGreaterEqual(len(files), 4)
        count = 0
        for f in sorted(files):
            for p in params.load(f)[1]:
                self.assertTrue(p.range.admits(p.value), f"{f}: {p.name}")
                count += 1
        self.assertGreater(count, 150)


class Printing(unittest.TestCase):
    def test_powers_and_numbers(self):
        x, y = sp.symbols("x y", real=True)
        self.assertEqual(emit.cxx(x**2), "(x*x)")
        self.assertEqual(emit.cxx(x**-2), "(1.0/(x*x))")
        self.assertEqual(emit.cxx(sp.sqrt(x)), "std::sqrt(x)")
        self.assertEqual(emit.cxx(sp.Max(0, x)), "std::max(0.0, x)")
        self.assertEqual(emit.cxx(x / 2), "(0.5)*x")
        self.assertEqual(emit.cxx(x / 3), "((1.0/3.0))*x")
        with self.assertRaises(ValueError):
            emit.cxx(0.5 * x)  # floating literals are refused: use a Rational or a parameter


class Multibody(unittest.TestCase):
    def test_planar_two_link_mass_matrix(self):
        """Two point masses on massless links in the x-z plane about y: the textbook M(q)."""
        m1, m2, l1, l2, g = sp.symbols("m1 m2 l1 l2 g", positive=True)
        c1, s1, c2, s2 = sp.symbols("c1 s1 c2 s2", real=True)
        q1, q2, u1, u2 = sp.symbols("q1 q2 u1 u2", real=True)
        tree = multibody.Tree([0, 0, -g])
        zero = sp.zeros(6, 6)
        # a fixed base: a free root with zero twist and an infinite mass is awkward; use a root whose
        # twist symbols are set to zero afterwards and read only the joint block of M.
        b0 = sp.symbols("b0:6", real=True)
        tree.add_floating_base("base", [0, 0, 0], sp.eye(3), list(b0), multibody.spatial_inertia(1, [0, 0, 0], sp.eye(3)))
        tree.add_body("l1", 0, "revolute", "y", q1, u1, multibody.spatial_inertia(m1, [l1, 0, 0], sp.zeros(3)),
                      cs=(c1, s1))
        tree.add_body("l2", 1, "revolute", "y", q2, u2, multibody.spatial_inertia(m2, [l2, 0, 0], sp.zeros(3)),
                      r_tree=[l1, 0, 0], cs=(c2, s2))
        M = tree.mass_matrix()[6:, 6:]
        M = M.subs({s2**2: 1 - c2**2}).applyfunc(sp.expand)
        expect = sp.Matrix([[m1 * l1**2 + m2 * (l1**2 + l2**2 + 2 * l1 * l2 * c2), m2 * (l2**2 + l1 * l2 * c2)],
                            [m2 * (l2**2 + l1 * l2 * c2), m2 * l2**2]]).applyfunc(sp.expand)
        self.assertEqual(sp.simplify(M - expect), sp.zeros(2, 2))
        del zero

    def test_free_body_bias_is_gyroscopic_plus_gravity(self):
        m, g = sp.symbols("m g", positive=True)
        Ix, Iy, Iz = sp.symbols("Ix Iy Iz", positive=True)
        w = sp.symbols("wx wy wz", real=True)
        v = sp.symbols("vx vy vz", real=True)
        tree = multibody.Tree([0, 0, -g])
        tree.add_floating_base("b", [0, 0, 0], sp.eye(3), list(w) + list(v),
                               multibody.spatial_inertia(m, [0, 0, 0], sp.diag(Ix, Iy, Iz)))
        C = tree.bias()
        W = sp.Matrix(w)
        I = sp.diag(Ix, Iy, Iz)
        V = sp.Matrix(v)
        # Euler's equations and Newton's in the body frame: C = [w x I w; m (w x v) + m g e_z]
        expect = sp.Matrix.vstack(W.cross(I * W), m * W.cross(V) + sp.Matrix([0, 0, m * g]))
        self.assertEqual((C - expect).applyfunc(sp.expand), sp.zeros(6, 1))


class Models(unittest.TestCase):
    def test_every_state_needs_a_derivative(self):
        path = write(GOOD)
        m = Model("t", "test", [path], ["x"])
        m.p("mass_kg")
        m.p("stiffness_npm")
        m.state("x_m", "m", "position")
        with self.assertRaises(ModelError):
            m.validate()

    def test_unused_parameters_are_an_error(self):
        m = Model("t", "test", [write(GOOD)], ["x"])
        x = m.state("x_m", "m", "position")
        m.der(x, m.p("mass_kg"))
        with self.assertRaisesRegex(ModelError, "stiffness_npm"):
            m.validate()

    def test_emission_is_deterministic(self):
        def build():
            m = Model("t", "test", [write(GOOD)], ["x"])
            x = m.state("x_m", "m", "position", initial=1)
            v = m.state("v_mps", "m/s", "velocity")
            k, mass = m.p("stiffness_npm"), m.p("mass_kg")
            m.der(x, v)
            m.der(v, -k / mass * x + sp.sin(x) ** 2 * sp.cos(x) ** 2)
            m.output("energy_J", "J", "spring + kinetic", k * x**2 / 2 + mass * v**2 / 2)
            return emit.emit_model(m)

        self.assertEqual(build(), build())


class SignalConstants(unittest.TestCase):
    def model(self):
        m = Model("t", "test", [write(GOOD)], ["x"])
        m.index_set("side", ["left", "right"])
        k, mass = m.p("stiffness_npm"), m.p("mass_kg")
        xs = [m.state(f"x_{side}_m", "m", "position", initial=1) for side in ("left", "right")]
        for x in xs:
            m.der(x, -k / mass * x)
        m.input("force_left_N", "N", "push")
        m.output("gap_m", "m", "distance", xs[0] - xs[1])
        for side, x in zip(("left", "right"), xs):
            m.output(f"x_{side}_m", "m", "position", x)
        return m

    def test_constants_and_families_compile_standalone(self):
        if shutil.which("g++") is None:
            self.fail("g++ is needed to compile the generated code (ci/setup installs it)")
        text = emit.emit_model(self.model())["t/t_signals.h"]
        self.assertIn("#include <string_view>", text)
        self.assertNotIn('#include "', text)
        self.assertIn('inline constexpr std::string_view gap_m{"gap_m"};', text)
        self.assertIn("inline constexpr std::string_view x_m[] = {x_left_m, x_right_m};", text)
        self.assertNotIn("force_N[]", text)  # a family needs every member
        main = textwrap.dedent("""\
            #include "t/t_signals.h"
            namespace s = vmsim::gen::t::signals;
            static_assert(s::out::gap_m == "gap_m" && s::in::force_left_N == "force_left_N");
            static_assert(s::state::x_m[1] == "x_right_m" && s::out::x_m[0] == s::out::x_left_m);
            static_assert(s::param::mass_kg == "mass_kg" && s::index::side[1] == "right");
            static_assert(std::size(s::out::x_m) == std::size(s::index::side));
            int main() { return 0; }
            """)
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "t"))
            with open(os.path.join(d, "t", "t_signals.h"), "w") as f:
                f.write(text)
            with open(os.path.join(d, "main.cpp"), "w") as f:
                f.write(main)
            subprocess.run(["g++", "-std=c++20", "-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Werror",
                            "-fsyntax-only", "-I", d, os.path.join(d, "main.cpp")], check=True)

    def test_a_family_named_like_a_signal_is_refused(self):
        m = self.model()
        m.output("x_m", "m", "taken", m.p("mass_kg") * 0)
        with self.assertRaisesRegex(ValueError, "x_\\{side\\}_m .* 'x_m', which is taken"):
            emit.emit_model(m)

    def test_bad_index_sets_are_refused(self):
        m = Model("t", "test", [write(GOOD)], ["x"])
        with self.assertRaisesRegex(ModelError, "two or more distinct"):
            m.index_set("one", ["a"])
        with self.assertRaisesRegex(ModelError, "bad member"):
            m.index_set("bad", ["a", "b c"])
        m.index_set("side", ["l", "r"])
        with self.assertRaisesRegex(ModelError, "twice"):
            m.index_set("side", ["a", "b"])


LANES = ("a", "b", "c")  # three lanes: the vector's fourth is padding


def compile_and_run(files, main, flags=()):
    """Writes the emitted files and main.cpp to a temporary folder, builds them with g++ and
    returns what the program prints, split at white space."""
    with tempfile.TemporaryDirectory() as d:
        for rel, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(d, rel)), exist_ok=True)
            with open(os.path.join(d, rel), "w") as f:
                f.write(text)
        with open(os.path.join(d, "main.cpp"), "w") as f:
            f.write(main)
        exe = os.path.join(d, "t_main")
        sources = [os.path.join(d, rel) for rel in sorted(files) if rel.endswith(".cpp")]
        cmd = ["g++", "-std=c++20", "-O2", "-Wall", "-Wextra", "-Werror", *flags, "-I", d,
               os.path.join(d, "main.cpp"), *sources, "-o", exe]
        subprocess.run(cmd, check=True)
        return subprocess.run([exe], check=True, capture_output=True, text=True).stdout.split()


def oscillators(vector):
    """Three damped oscillators with a stiffening spring and exponential damping; as a lane group
    (vector=True) or as ordinary scalar lets."""
    m = Model("t", "test", [write(GOOD)], ["x"])
    k, mass = m.p("stiffness_npm"), m.p("mass_kg")
    xs = [m.state(f"x_{lane}_m", "m", "position", initial=i + 1) for i, lane in enumerate(LANES)]
    vs = [m.state(f"v_{lane}_mps", "m/s", "velocity", initial=-i) for i, lane in enumerate(LANES)]
    gains = [sp.Integer(1), k / 50, mass]  # a number, an expression of parameters, a parameter

    def force(x, v, gain):
        spring = k * x * sp.sqrt(x**2 + 1) * gain
        return spring, -spring - v * sp.exp(-v**2) / (1 + x**2)

    if vector:
        g = m.lanes("osc", LANES)
        x, v, gain = g.input("x", xs), g.input("v", vs), g.input("gain", gains)
        spring, total = force(x, v, gain)
        s = g.let("spring_{lane}_N", spring, "N", "{lane_name} spring")
        f = g.let("force_{lane}_N", total - s + spring, "N", "{lane_name} force")
        lane = [(g.lane(s, i), g.lane(f, i)) for i in range(len(LANES))]
    else:
        lane = []
        for i, name in enumerate(LANES):
            spring, total = force(xs[i], vs[i], gains[i])
            s = m.let(f"spring_{name}_N", spring, "N")
            lane.append((s, m.let(f"force_{name}_N", total - s + spring, "N")))
    for i, (s, f) in enumerate(lane):
        m.der(xs[i], vs[i])
        m.der(vs[i], f / mass)
        m.output(f"spring_{LANES[i]}_N", "N", "spring force", s)
    return m


MAIN = r"""
#include <cstdio>
#include "t/t.h"
int main() {
  vmsim::gen::t::Model m;
  vmsim::gen::t::initialize(m);
  for (int i = 0; i < 3; ++i) vmsim::gen::t::step(m);
  vmsim::gen::t::States dx;
  vmsim::gen::t::derivatives(m, dx);
  const double* d = reinterpret_cast<const double*>(&dx);
  const double* y = reinterpret_cast<const double*>(&m.Y);
  for (int i = 0; i < vmsim::gen::t::kNumStates; ++i) std::printf("%.17g\n", d[i]);
  for (int i = 0; i < vmsim::gen::t::kNumOutputs; ++i) std::printf("%.17g\n", y[i]);
}
"""


BATCH_MAIN = r"""
#include <bit>
#include <cstdint>
#include <cstdio>
#include "t/t.h"
namespace t = vmsim::gen::t;
// Four instances, each with its own states and parameters, stepped three times by step_batch4 and
// by step_raw one at a time; prints the mismatched bits of states, outputs and derivatives.
int main() {
  double x4[4 * t::kNumStates], p4[4 * t::kNumParamSlots], y4[4 * t::kNumOutputs], dx4[4 * t::kNumStates];
  double u4[4 * (t::kNumInputs > 0 ? t::kNumInputs : 1)] = {};
  double x[4][t::kNumStates], p[4][t::kNumParamSlots], y[4][t::kNumOutputs], dx[4][t::kNumStates];
  for (int k = 0; k < 4; ++k) {
    t::Model m;
    m.P.stiffness_npm *= 1.0 + 0.1 * k;
    t::initialize(m);
    const double* pm = reinterpret_cast<const double*>(&m.P);
    const double* xm = reinterpret_cast<const double*>(&m.X);
    for (int i = 0; i < t::kNumParamSlots; ++i) p[k][i] = p4[4 * i + k] = pm[i];
    for (int i = 0; i < t::kNumStates; ++i) x[k][i] = x4[4 * i + k] = xm[i] * (1.0 + 0.25 * k) - 0.3 * k;
  }
  int bad = 0;
  auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  for (int s = 0; s < 3; ++s) {
    t::step_batch4(0.01 * s, x4, u4, p4, y4);
    t::derivatives_batch4(0.01 * s, x4, u4, p4, dx4);
    for (int k = 0; k < 4; ++k) {
      t::step_raw(0.01 * s, x[k], u4, p[k], y[k]);
      t::derivatives_raw(0.01 * s, x[k], u4, p[k], dx[k]);
      for (int i = 0; i < t::kNumStates; ++i) bad += !same(x4[4 * i + k], x[k][i]) + !same(dx4[4 * i + k], dx[k][i]);
      for (int i = 0; i < t::kNumOutputs; ++i) bad += !same(y4[4 * i + k], y[k][i]);
    }
  }
  std::printf("%d %.17g\n", bad, x[3][0]);
}
"""


STEP_MAIN = r"""
#include <cmath>
#include <cstdio>
#include "t/t.h"
namespace t = vmsim::gen::t;
int main() {
  t::Model m;
  t::initialize(m);
  double x[t::kNumStates], y[t::kNumOutputs];
  const double* xm = reinterpret_cast<const double*>(&m.X);
  const double* ym = reinterpret_cast<const double*>(&m.Y);
  for (int i = 0; i < t::kNumStates; ++i) x[i] = xm[i];
  double diff = 0.0;
  for (int k = 0; k < 50; ++k) {
    t::info().step_raw(m.t_s, x, reinterpret_cast<const double*>(&m.U), reinterpret_cast<const double*>(&m.P), y);
    t::step(m);
    for (int i = 0; i < t::kNumStates; ++i) diff += std::abs(x[i] - xm[i]);
    for (int i = 0; i < t::kNumOutputs; ++i) diff += std::abs(y[i] - ym[i]);
  }
  std::printf("%.17g %.17g\n", diff, xm[0]);
}
"""


class BakedStep(unittest.TestCase):
    def test_step_raw_is_step_for_every_solver(self):
        """step_raw (ModelInfo::step_raw) advances as step() does, with the outputs at the start
        of the step, for every baked solver (ode1 has a single stage and no stage states)."""
        if shutil.which("g++") is None:
            self.fail("g++ is needed to compile the generated code (ci/setup installs it)")
        results = {}
        for solver in ("ode1", "ode2", "ode3", "ode4", "ode5"):
            with self.subTest(solver=solver):
                m = Model("t", "test", [write(GOOD)], ["x"], solver=solver, step_s=0.01)
                x = m.state("x_m", "m", "position", initial=1)
                v = m.state("v_mps", "m/s", "velocity")
                k, mass = m.p("stiffness_npm"), m.p("mass_kg")
                m.der(x, v)
                m.der(v, -k / mass * x)
                m.output("a_mps2", "m/s^2", "acceleration", m.dot(v))
                files = emit.emit_model(m)
                files.update(emit.emit_common([m]))
                self.assertIn("void step_raw(double t, double* x", files["t/t.h"])
                out = compile_and_run(files, STEP_MAIN)
                self.assertEqual(float(out[0]), 0.0)
                results[solver] = float(out[1])
        # and the solvers differ: x(0.5 s) of the oscillator (omega = sqrt(50)), cos(3.54) = -0.92
        exact = sp.cos(sp.sqrt(50) * sp.Rational(1, 2))
        errors = [abs(results[s] - float(exact)) for s in ("ode1", "ode2", "ode4")]
        self.assertGreater(errors[0], errors[1])
        self.assertGreater(errors[1], errors[2])


class LaneGroups(unittest.TestCase):
    def run_model(self, model, flags):
        files = emit.emit_model(model)
        files.update(emit.emit_common([model]))
        out = compile_and_run(files, MAIN, flags)
        return [float(v) for v in out], files["t/t.cpp"]

    def test_vector_code_computes_what_the_scalar_code_does(self):
        if shutil.which("g++") is None:
            self.fail("g++ is needed to compile the generated code (ci/setup installs it)")
        for flags in ([], ["-march=x86-64-v3", "-ffp-contract=off"]):
            with self.subTest(flags=flags):
                vec, src = self.run_model(oscillators(True), flags)
                ref, ref_src = self.run_model(oscillators(False), flags)
                self.assertIn("detail::v4d", src)
                self.assertIn("detail::v4_exp", src)
                self.assertNotIn("v4d", ref_src)
                self.assertEqual(len(vec), len(ref))
                for a, b in zip(vec, ref):
                    self.assertAlmostEqual(a, b, delta=1e-13 * max(1.0, abs(b)))
                self.assertTrue(any(abs(v) > 1 for v in vec))  # the oscillators moved

    def test_batched_forms_equal_the_scalar_ones_bit_for_bit(self):
        # without AVX (the compiler's scalar code for the four lanes) and with AVX2, FMA contraction off
        for flags in ([], ["-march=x86-64-v3", "-ffp-contract=off"]):
            for vector in (True, False):
                with self.subTest(flags=flags, lane_group=vector):
                    m = oscillators(vector)
                    files = emit.emit_model(m)
                    files.update(emit.emit_common([m]))
                    self.assertIn("t/t_batch4.cpp", files)
                    self.assertIn("Lanes" if vector else "Real", files["t/t_batch4.cpp"])
                    bad, x = compile_and_run(files, BATCH_MAIN, flags)
                    self.assertEqual(int(bad), 0)
                    self.assertNotEqual(float(x), 0.0)

    def test_a_model_the_batched_forms_cannot_express_has_none(self):
        # a conditional in the per-call code: the scalar forms as ever, no batched forms, the reason
        m = Model("t", "test", [write(GOOD)], ["x"])
        x = m.state("x_m", "m", "position", initial=1)
        v = m.state("v_mps", "m/s", "velocity")
        m.der(x, v)
        m.der(v, sp.Piecewise((-m.p("stiffness_npm") * x, x > 0), (-x, True)) / m.p("mass_kg"))
        m.output("a_mps2", "m/s^2", "acceleration", m.dot(v))
        files = emit.emit_model(m)
        files.update(emit.emit_common([m]))
        self.assertNotIn("t/t_batch4.cpp", files)
        self.assertIn("No batched forms", files["t/t.h"])
        self.assertNotIn("t_batch4.cpp", files["CMakeLists.txt"])
        self.assertEqual(files["t/t.cpp"].count("      nullptr,"), 5)  # update, and the four batched forms
        out = compile_and_run(files, MAIN)
        self.assertEqual(len(out), 3)  # two derivatives, one output

    def test_bad_groups_are_refused(self):
        m = Model("t", "test", [write(GOOD)], ["x"])
        with self.assertRaisesRegex(ModelError, "2 to 4 lanes"):
            m.lanes("one", ["a"])
        g = m.lanes("g", ["a", "b"])
        with self.assertRaisesRegex(ModelError, "2 values for 2 lanes|has 1 values"):
            g.input("x", [m.p("mass_kg")])
        x = g.input("x", [m.p("mass_kg"), m.p("stiffness_npm")])
        with self.assertRaisesRegex(ModelError, "lacks"):
            g.let("no_lane", x)

    def test_functions_other_than_sqrt_and_exp_are_refused(self):
        m = Model("t", "test", [write(GOOD)], ["x"])
        xs = [m.state(f"x_{lane}_m", "m", "position") for lane in ("a", "b")]
        g = m.lanes("g", ["a", "b"])
        x = g.input("x", xs)
        s = g.let("s_{lane}", sp.sin(x) * m.p("mass_kg") * m.p("stiffness_npm"))
        for i, xi in enumerate(xs):
            m.der(xi, g.lane(s, i))
        with self.assertRaisesRegex(ValueError, "square roots"):
            emit.emit_model(m)


if __name__ == "__main__":
    unittest.main()
