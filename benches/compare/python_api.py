#!/usr/bin/env python3
"""The Python API against what Python users reach for, all in this one process.

For the 6x6, 8x8 and 10x10 panel Jacobians (3, 4 and 5 modes) and a random 6x6
matrix it times the exact route to ``Delta_(n-1)`` (the Hopf condition):

* ``hopf.hurwitz(sympy.Matrix)`` (best of 3, as SymPy's ``DomainMatrix`` route): every coefficient and minor, plus the conversion of
  ``Delta_(n-1)`` to a SymPy expression (built from terms; its share is printed), then of every
  quantity; for the panel also with the panel's weighted homogeneity (``homogeneity=``, the rule
  ``hopf derive`` uses);
* SymPy's ``DomainMatrix`` route (Berkowitz ``charpoly``, then the Hurwitz block's
  fraction-free ``det``) and its ``Matrix`` route (``charpoly``, then ``det(method="bareiss")``),
  both for ``Delta_(n-1)`` only, the latter within a time limit;
* python-flint (``fmpq_mpoly``: Bareiss on ``lambda I - A``, then on the Hurwitz matrix),
  counting the conversion of the SymPy matrix into flint;

and then ``hopf.lambdify`` against ``sympy.lambdify(..., "numpy")`` on ``Delta_(n-1)`` at 10^6
points. Every route's ``Delta_(n-1)`` is checked against hopf's at a random rational point.

Every timed run starts with SymPy's cache cleared, so that no route reuses an earlier run's
expressions.

Needs the package (``pip install ./python``), sympy, numpy and python-flint. Run from the
repository's root:  python benches/compare/python_api.py [--limit 60] [--points 1000000]
"""

from __future__ import annotations

import argparse
import random
import signal
import sys
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
import sympy
from sympy.core.cache import clear_cache
from sympy.polys.matrices import DomainMatrix

import hopf

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import bareiss_minors, hurwitz_matrix, jacobian_entries  # noqa: E402

LAM = sympy.Symbol("lam")


class TimeLimit(Exception):
    """A route ran past its time limit."""


def within(seconds, run):
    """``run()`` and its time, or ``(None, None)`` past ``seconds`` (SymPy is pure Python, so
    SIGALRM interrupts it)."""

    def alarm(*_):
        raise TimeLimit

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    start = time.perf_counter()
    try:
        value = run()
        return time.perf_counter() - start, value
    except TimeLimit:
        return None, None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def panel_matrix(modes):
    p1, p2, rt = sympy.symbols("p1 p2 R_T")
    entries = jacobian_entries(modes)(sympy.pi, p1, p2, rt, sympy.Integer(0), sympy.Integer(1), sympy.Rational)
    return sympy.Matrix(entries)


def random_matrix(n, seed=1):
    rng = random.Random(seed)
    a, b, c = sympy.symbols("a b c")
    def entry():
        if rng.random() < 0.3:
            return sympy.Integer(0)
        return sum(rng.randint(-3, 3) * t for t in (1, a, b, c)) + rng.randint(-2, 2) * a * b
    return sympy.Matrix(n, n, lambda i, j: entry())


#: The panel's weights (those ``hopf derive`` uses): ``lambda I - A`` is homogeneous under them.
PANEL_WEIGHTS = ("pi", {"pi": 1, "p1": 4, "p2": 2, "R_T": 2}, 2)


def hopf_route(a, homogeneity=None):
    """hopf.hurwitz (every coefficient and minor, exactly), then Delta_(n-1) as a SymPy
    expression (what the SymPy routes give), and every quantity's conversion for reference."""
    clear_cache()
    start = time.perf_counter()
    h = hopf.hurwitz(a, max_terms=1e9, homogeneity=homogeneity)
    core = time.perf_counter() - start
    start = time.perf_counter()
    h.expression(f"Delta_{a.rows - 1}")
    conversion = time.perf_counter() - start
    start = time.perf_counter()
    h.coefficients, h.minors  # noqa: B018 - the conversion of the rest
    return core, conversion, time.perf_counter() - start + conversion, h


def best_hopf_route(a, homogeneity=None, repeats=3):
    """:func:`hopf_route` of the run with the least ``core + conversion`` among ``repeats``."""
    return min((hopf_route(a, homogeneity) for _ in range(repeats)), key=lambda r: r[0] + r[1])


def domain_route(a):
    n = a.rows
    dm = DomainMatrix.from_Matrix(a)
    coefficients = dm.charpoly()
    zero = dm.domain.zero
    h = DomainMatrix(hurwitz_matrix(list(coefficients), zero), (n, n), dm.domain)
    minor = h[: n - 1, : n - 1].det()
    return dm.domain.to_sympy(minor)


def matrix_route(a):
    n = a.rows
    coefficients = [sympy.expand(c) for c in a.charpoly(LAM).all_coeffs()]
    h = sympy.Matrix(hurwitz_matrix(coefficients, sympy.Integer(0)))
    return sympy.expand(h[: n - 1, : n - 1].det(method="bareiss"))


def flint_route(a, gens):
    import flint

    names = [str(g) for g in gens]
    ctx = flint.fmpq_mpoly_ctx.get(["lam"] + names, "lex")
    lam = ctx.gens()[0]
    zero = ctx.constant(0)

    def convert(e):
        p = sympy.Poly(e, *gens, domain=sympy.QQ)
        return ctx.from_dict({(0,) + m: flint.fmpq(int(c.numerator), int(c.denominator)) for m, c in p.terms()})

    n = a.rows
    shifted = [[(lam if r == c else zero) - convert(a[r, c]) for c in range(n)] for r in range(n)]
    charpoly = bareiss_minors(shifted, lambda x, y: x / y)[-1]
    by_power = {}
    for exps, c in charpoly.to_dict().items():
        by_power.setdefault(exps[0], {})[(0,) + tuple(exps[1:])] = c
    coefficients = [ctx.from_dict(by_power.get(n - k, {})) for k in range(n + 1)]
    return bareiss_minors(hurwitz_matrix(coefficients, zero), lambda x, y: x / y)[-2]


def value_of_terms(terms, point):
    total = Fraction(0)
    for exps, c in terms.items():
        term = c
        for v, e in zip(point, exps):
            term *= v**e
        total += term
    return total


def check_point(h, rng):
    """A rational point for hopf's variables, with ``pi`` rational too (every route treats it as
    a generator or the same constant: the check substitutes one rational for it everywhere)."""
    return [Fraction(rng.randint(1, 9), rng.randint(1, 9)) for _ in h.names]


def sympy_value(expr, h, point):
    subs = {(sympy.pi if n == "pi" else sympy.Symbol(n)): sympy.Rational(p.numerator, p.denominator) for n, p in zip(h.names, point)}
    return Fraction(str(sympy.nsimplify(expr.xreplace(subs))))


def flint_value(poly, h, point):
    import flint

    return Fraction(str(poly(*([flint.fmpq(0)] + [flint.fmpq(p.numerator, p.denominator) for p in point]))))


def best(run, repeats=3):
    times = []
    for _ in range(repeats):
        clear_cache()
        start = time.perf_counter()
        value = run()
        times.append(time.perf_counter() - start)
    return min(times), value


def lambdify_case(h, points, rng):
    gens = [sympy.Symbol(n) for n in h.names if n != "pi"]
    expr = h.minors[-2]
    arrays = [np.random.default_rng(rng.randint(0, 2**31)).uniform(0.1, 10.0, points) for _ in gens]
    start = time.perf_counter()
    ours = hopf.lambdify(gens, expr)
    ours_compile = time.perf_counter() - start
    start = time.perf_counter()
    theirs = sympy.lambdify(gens, expr, "numpy")
    theirs_compile = time.perf_counter() - start
    t_ours, v_ours = best(lambda: ours(*arrays))
    t_theirs, v_theirs = best(lambda: theirs(*arrays))
    scale = np.max(np.abs(v_theirs))
    assert np.max(np.abs(v_ours - v_theirs)) <= 1e-9 * scale, "hopf.lambdify disagrees with sympy.lambdify"
    return ours_compile, theirs_compile, t_ours, t_theirs


def fmt(t):
    return "—" if t is None else (f"{t * 1e3:.1f} ms" if t < 1 else f"{t:.2f} s")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--limit", type=float, default=60.0, help="seconds allowed to SymPy's Matrix route")
    parser.add_argument("--points", type=int, default=1_000_000, help="points of the lambdify comparison")
    args = parser.parse_args()
    rng = random.Random(5)
    cases = [("panel 6x6 (3 modes)", panel_matrix(3)), ("panel 8x8 (4 modes)", panel_matrix(4)),
             ("panel 10x10 (5 modes)", panel_matrix(5)), ("random 6x6", random_matrix(6))]
    rows, lam_rows = [], []
    for name, a in cases:
        core, conversion, every, h = best_hopf_route(a)
        weighted = None
        if name.startswith("panel"):
            w_core, w_conversion, _, _ = best_hopf_route(a, PANEL_WEIGHTS)
            weighted = w_core + w_conversion
        total = core + conversion
        point = check_point(h, rng)
        ours = value_of_terms(h.terms(f"Delta_{a.rows - 1}"), point)
        _, timed = within(30 * args.limit, lambda: best(lambda: domain_route(a)))
        t_domain, d = timed if timed is not None else (None, None)
        assert d is None or sympy_value(d, h, point) == ours, "DomainMatrix disagrees"
        t_matrix, m = within(args.limit, lambda: matrix_route(a))
        assert m is None or sympy_value(m, h, point) == ours, "Matrix route disagrees"
        gens = [sympy.pi if n == "pi" else sympy.Symbol(n) for n in h.names]
        t_flint, f = within(10 * args.limit, lambda: flint_route(a, gens))
        assert f is None or flint_value(f, h, point) == ours, "python-flint disagrees"
        terms = len(h.terms(f"Delta_{a.rows - 1}"))
        ratio = "" if t_domain is None else f"{t_domain / total:.0f}x"
        w_ratio = "" if t_domain is None or weighted is None else f" ({t_domain / weighted:.0f}x)"
        rows.append(f"| {name} | {terms} | {fmt(core)} + {fmt(conversion)} = {fmt(total)} ({conversion / total:.0%}) "
                    f"| {fmt(every)} | {fmt(weighted)} | {fmt(t_domain)} | {ratio}{w_ratio} "
                    f"| {fmt(t_matrix) if t_matrix else f'> {args.limit:.0f} s'} | {fmt(t_flint)} |")
        print(rows[-1], flush=True)
        c_ours, c_theirs, l_ours, l_theirs = lambdify_case(h, args.points, rng)
        lam_rows.append(f"| {name} | {fmt(c_ours)} | {fmt(c_theirs)} | {fmt(l_ours)} | {fmt(l_theirs)} | {l_theirs / l_ours:.1f}x |")
        print(lam_rows[-1], flush=True)
    print()
    print("| matrix | terms of Delta_(n-1) | hopf.hurwitz + Delta_(n-1) to SymPy = total (conversion's share) "
          "| converting every a_k and Delta_k | with the panel's homogeneity | SymPy DomainMatrix "
          "| DomainMatrix / hopf (with homogeneity) | SymPy Matrix | python-flint |")
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print()
    print(f"| Delta_(n-1) of | hopf.lambdify compile | sympy.lambdify | hopf, {args.points:,} points | sympy (numpy), {args.points:,} points | speed-up |")
    print("|---|---|---|---|---|---|")
    print("\n".join(lam_rows))


if __name__ == "__main__":
    main()
