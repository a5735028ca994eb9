#!/usr/bin/env python3
"""Time the exact derivation of every Hurwitz minor of the N-mode panel Jacobian, side by side:
python-flint (FLINT fmpq_mpoly, the straightforward Bareiss route), SymPy (Delta_(n-1) only,
within a time limit) and `hopf derive` (this project), and print the ratios.

Installs nothing: first `pip install python-flint sympy` (in a virtual environment) and
`cargo build --release`. Then:  python3 benches/compare/peers.py --max-modes 7
The Jacobian is typed here from docs/conventions.md, independently of the Rust code, and
hopf's Delta_(n-1) is checked against FLINT's (term count and an exact value at a point)."""

import argparse
import json
import multiprocessing
import re
import subprocess
import sys
import time
from fractions import Fraction

VARS = ("pi", "p1", "p2", "R_T")


def jacobian_entries(n):
    """The 2N x 2N Jacobian as a function of the four generators (docs/conventions.md)."""
    def build(pi, p1, p2, rt, zero, one, rational):
        size = 2 * n
        a = [[zero for _ in range(size)] for _ in range(size)]
        for i in range(n):
            a[i][n + i] = one
            a[n + i][n + i] = -p2
            for j in range(n):
                fi, fj = i + 1, j + 1
                if i == j:
                    k = fi**4 * pi**4 - rt * fi**2 * pi**2
                elif (i + j) % 2 == 1:
                    k = p1 * rational(4 * fi * fj, fi * fi - fj * fj)
                else:
                    k = zero
                a[n + i][j] = -k
        return a
    return build


def bareiss_minors(m, exact_div):
    """Fraction-free Bareiss without exchanges: the k-th pivot is the k-th leading minor."""
    n = len(m)
    m = [row[:] for row in m]
    minors, prev = [], None
    for k in range(n):
        minors.append(m[k][k])
        if k + 1 == n:
            break
        for i in range(k + 1, n):
            for j in range(k + 1, n):
                t = m[k][k] * m[i][j] - m[i][k] * m[k][j]
                m[i][j] = t if prev is None else exact_div(t, prev)
        prev = m[k][k]
    return minors


def hurwitz_matrix(a, zero):
    n = len(a) - 1
    return [[a[2 * (r + 1) - (c + 1)] if 0 <= 2 * (r + 1) - (c + 1) <= n else zero
             for c in range(n)] for r in range(n)]


def flint_derivation(n):
    import flint
    ctx = flint.fmpq_mpoly_ctx.get(("lam",) + VARS, "lex")
    lam, pi, p1, p2, rt = ctx.gens()
    zero, one = ctx.constant(0), ctx.constant(1)
    start = time.perf_counter()
    a = jacobian_entries(n)(pi, p1, p2, rt, zero, one, flint.fmpq)
    size = 2 * n
    shifted = [[(lam if r == c else zero) - a[r][c] for c in range(size)] for r in range(size)]
    charpoly = bareiss_minors(shifted, lambda x, y: x / y)[-1]
    # Coefficients in lam: a_k multiplies lam^(size - k).
    by_power = {}
    for exps, c in charpoly.to_dict().items():
        by_power.setdefault(exps[0], {})[(0,) + tuple(exps[1:])] = c
    coeffs = [ctx.from_dict(by_power.get(size - k, {})) for k in range(size + 1)]
    minors = bareiss_minors(hurwitz_matrix(coeffs, zero), lambda x, y: x / y)
    elapsed = time.perf_counter() - start
    return elapsed, minors[-2], ctx


def sympy_worker(n, queue):
    import sympy
    pi, p1, p2, rt, lam = sympy.symbols("pi p1 p2 R_T lam")
    start = time.perf_counter()
    a = jacobian_entries(n)(pi, p1, p2, rt, sympy.Integer(0), sympy.Integer(1), sympy.Rational)
    cp = sympy.Matrix(a).charpoly(lam).all_coeffs()
    h = sympy.Matrix(hurwitz_matrix([sympy.expand(c) for c in cp], sympy.Integer(0)))
    minor = sympy.expand(h[: 2 * n - 1, : 2 * n - 1].det(method="bareiss"))
    queue.put((time.perf_counter() - start, len(sympy.Add.make_args(minor))))


def sympy_time(n, limit):
    queue = multiprocessing.Queue()
    proc = multiprocessing.Process(target=sympy_worker, args=(n, queue))
    proc.start()
    proc.join(limit)
    if proc.is_alive():
        proc.terminate()
        proc.join()
        return None
    return queue.get()[0] if not queue.empty() else None


def best_of(run, budget=1.0, most=20):
    """Runs `run()` (which returns (seconds, ...)) repeatedly within about `budget` seconds and
    keeps the fastest result."""
    best = run()
    spent, count = best[0], 1
    while spent < budget and count < most:
        r = run()
        spent += r[0]
        count += 1
        if r[0] < best[0]:
            best = r
    return best


def hopf_time(binary, n):
    """(derivation seconds from `--time`, excluding printing; wall seconds of the process; JSON)."""
    start = time.perf_counter()
    run = subprocess.run([binary, "derive", "--modes", str(n), "--format", "json", "--time"],
                         check=True, capture_output=True, text=True)
    wall = time.perf_counter() - start
    stages = [line.rsplit(None, 1) for line in run.stderr.splitlines()[1:] if line.strip()]
    derivation = sum(float(t) for name, t in stages if not name.startswith("printing"))
    return derivation, wall, json.loads(run.stdout)


def exact_value(sympy_text, point):
    """Evaluates hopf's SymPy-syntax polynomial exactly with Fractions, term by term (the
    printer writes a flat sum of monomials)."""
    total = Fraction(0)
    for sign, term in re.findall(r"(^-?|\s[+-]\s)([^+-]+?)(?=\s[+-]\s|$)", sympy_text.strip()):
        value = Fraction(1)
        factors = re.split(r"\*(?!\*)", term.strip().replace("**", "^"))
        for factor in factors:
            base, _, exponent = factor.partition("^")
            x = point[base] if base in point else Fraction(base)
            value *= x ** int(exponent or 1)
        total += -value if "-" in sign else value
    return total


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--max-modes", type=int, default=7)
    parser.add_argument("--min-modes", type=int, default=2)
    parser.add_argument("--sympy-limit", type=float, default=60.0, help="seconds per SymPy run")
    parser.add_argument("--hopf", default="target/release/hopf")
    args = parser.parse_args()
    import flint
    print(f"python-flint {flint.__version__}; seconds, wall clock; fastest of repeated runs within ~1 s (one run beyond)")
    print("hopf = derivation time reported by `hopf derive --time` (hopf wall = whole process, with JSON output)")
    print(f"{'N':>2} {'terms':>6} {'sympy':>10} {'flint':>9} {'hopf':>9} {'hopf wall':>9} {'flint/hopf':>10} {'sympy/hopf':>10}")
    point = {"pi": Fraction(3), "p1": Fraction(5, 2), "p2": Fraction(-7, 3), "R_T": Fraction(11, 5)}
    for n in range(args.min_modes, args.max_modes + 1):
        t_flint, flint_minor, ctx = best_of(lambda: flint_derivation(n))
        t_hopf, t_wall, doc = best_of(lambda: hopf_time(args.hopf, n))
        ours = doc["hurwitz"][-2]
        terms = 1 + len(re.findall(r" [+-] ", ours))
        theirs = flint_minor(*[flint.fmpq(0)] + [flint.fmpq(point[v].numerator, point[v].denominator) for v in VARS])
        if terms != len(flint_minor) or Fraction(str(theirs)) != exact_value(ours, point):
            sys.exit(f"N = {n}: hopf's Delta_{2 * n - 1} differs from FLINT's")
        t_sympy = sympy_time(n, args.sympy_limit) if n <= 5 else None
        s = f"{t_sympy:10.3f}" if t_sympy is not None else f"{'>' + str(int(args.sympy_limit)):>10}"
        r = f"{t_sympy / t_hopf:10.1f}" if t_sympy is not None else f"{'>' + format(args.sympy_limit / t_hopf, '.0f'):>10}"
        print(f"{n:>2} {terms:>6} {s} {t_flint:9.4f} {t_hopf:9.4f} {t_wall:9.4f} {t_flint / t_hopf:10.2f} {r}", flush=True)


if __name__ == "__main__":
    main()
