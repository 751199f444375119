"""Unit tests of the model generator (codegen_in/vmsimgen): parameter files, printing, multibody
algebra against textbook results, determinism. Run: /usr/bin/python3 -m unittest discover -s tests/codegen"""

import os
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
        description: a mass
        source: "[A] a guess"
      stiffness_npm:
        value: 100
        unit: N/m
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
        self.assert_error(dup, "duplicate key 'mass_kg'", "line 8")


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


if __name__ == "__main__":
    unittest.main()
