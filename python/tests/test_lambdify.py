"""``hopf.lambdify`` against ``sympy.lambdify(..., "numpy")`` at random points, and its errors."""

from __future__ import annotations

import numpy as np
import pytest
import sympy

import hopf


def test_the_panel_minor_matches_sympy_lambdify():
    h = hopf.panel.derive(3)
    p1, p2, rt = sympy.symbols("p1 p2 R_T")
    delta = h.hopf.zero
    rng = np.random.default_rng(3)
    args = [rng.uniform(0, 400, 5000), rng.uniform(0, 1, 5000), rng.uniform(0, 20, 5000)]
    ours = hopf.lambdify([p1, p2, rt], delta)(*args)
    theirs = sympy.lambdify([p1, p2, rt], delta, "numpy")(*args)
    scale = sympy.lambdify([p1, p2, rt], sum(abs(t) for t in delta.as_ordered_terms()), "numpy")(*args)
    assert ours.shape == (5000,)
    assert np.all(np.abs(ours - theirs) <= 1e-12 * scale)


def test_several_outputs_broadcast_and_scalars():
    x, y = sympy.symbols("x y")
    f = hopf.lambdify([x, y], [x**2 - y, sympy.Rational(1, 3) * x * y + 1])
    a, b = f(np.arange(4.0).reshape(2, 2), 2.0)
    assert np.array_equal(a, np.arange(4.0).reshape(2, 2) ** 2 - 2)
    assert np.allclose(b, np.arange(4.0).reshape(2, 2) * 2 / 3 + 1)
    assert hopf.lambdify("x", "pi*x")(2.0) == pytest.approx(2 * np.pi)
    rng = np.random.default_rng(1)
    big = rng.normal(size=(2, 100_000))
    assert np.allclose(f(*big)[0], big[0] ** 2 - big[1])


@pytest.mark.parametrize(
    "exprs, args, words",
    [
        ("sin(x)", ["x"], "expression 1"),
        ("x/y", ["x", "y"], "expression 1"),
        ("x + z", ["x"], "`z` is neither an input"),
    ],
)
def test_what_is_not_a_polynomial_in_the_arguments_is_refused(exprs, args, words):
    with pytest.raises(hopf.InputError, match=words):
        hopf.lambdify(args, exprs)


def test_a_wrong_number_of_arguments():
    f = hopf.lambdify(["x", "y"], "x*y")
    with pytest.raises(hopf.InputError, match="takes 2 argument"):
        f(1.0)
