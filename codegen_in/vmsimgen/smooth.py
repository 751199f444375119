"""Smooth replacements for functions with kinks, evaluated inside Runge-Kutta stages.

A kink (abs, max, sign) inside the stages breaks the error expansion of a fixed-step method and
makes the local Jacobian jump (physics.md 4.2, rule 3). Each replacement is exact far from the
kink and differs from the sharp function by at most about eps near it.
"""

import sympy as sp


def abs_(x, eps):
    """|x| ~ sqrt(x^2 + eps^2) (>= eps at 0)."""
    return sp.sqrt(x**2 + eps**2)


def pos(x, eps):
    """max(x, 0) ~ (x + sqrt(x^2 + eps^2)) / 2 (eps/2 at 0)."""
    return (x + sp.sqrt(x**2 + eps**2)) / 2


def sign(x, eps):
    """sign(x) ~ x / sqrt(x^2 + eps^2)."""
    return x / sp.sqrt(x**2 + eps**2)


def step(x, eps):
    """Heaviside(x) ~ (1 + x / sqrt(x^2 + eps^2)) / 2."""
    return (1 + sign(x, eps)) / 2


def max_(a, b, eps):
    """max(a, b) ~ (a + b + sqrt((a - b)^2 + eps^2)) / 2 (exceeds the larger by at most eps/2)."""
    return (a + b + sp.sqrt((a - b) ** 2 + eps**2)) / 2


# Potentials of the smoothed elastic laws, for energy outputs (d/de of each is the force law).
def pos_integral(e, eps):
    """Integral of pos(s, eps) ds from -infinity to e (the potential of a one-sided spring of unit rate)."""
    r = sp.sqrt(e**2 + eps**2)
    return (e**2 + e * r + eps**2 * sp.asinh(e / eps)) / 4


def pos_sq_integral(e, eps):
    """Integral of pos(s, eps)^2 ds from -infinity to e (the potential of a quadratic one-sided stop)."""
    r = sp.sqrt(e**2 + eps**2)
    return (2 * e**3 / 3 + eps**2 * e + 2 * r**3 / 3) / 4


def abs_spring_integral(d, eps):
    """Integral of s * abs_(s, eps) ds from 0 to d (progressive spring term k2 d |d|)."""
    return ((d**2 + eps**2) ** sp.Rational(3, 2) - eps**3) / 3
