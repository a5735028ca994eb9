#!/usr/bin/env python3
"""The peer suite: the characteristic polynomial and every Hurwitz minor of many matrices, by
hopf and by python-flint, Symbolica and SymPy, each checked against hopf and timed side by side.

Installs nothing: first `pip install python-flint symbolica sympy` (in a virtual environment) and
`cargo build --release`. Then, from the repository's root:

    python3 benches/compare/suite.py --markdown /tmp/suite.md

Cases (fixed seeds, so every run sees the same matrices): the panel N = 2..8 (the Jacobian that
`hopf derive --modes N` derives, typed here from docs/conventions.md as in peers.py); random dense
n = 3..8 with entries linear in 1..4 parameters; random dense n = 3..6 with entries quadratic in
2..3 parameters; a tridiagonal, a companion and a block-diagonal matrix; the Jacobians of
examples/models/*.toml (from `hopf model FILE --format json`, times its denominator); and one
6x6 matrix with 12 parameters, like a reaction network's.

For each peer and case: Delta_(n-1) and a_n are evaluated exactly at random rational points and
compared with hopf's values, and so are their term counts; the peer is timed, best of 3 (each run
in a forked process, stopped at --limit seconds). hopf is timed in process (the stages that
`hopf hurwitz --time` / `hopf derive --time` print for the characteristic polynomial, the minors
and, for the panel, restoring pi: without start-up, the model's matrix, Liu's conditions and
printing) and as a whole
process (wall clock, JSON to a pipe), best of 3 each. The ratio is the best peer's time over hopf's
in-process time: above 1, hopf is ahead. With `--baseline BINARY` (an earlier build of hopf), that
binary is timed the same way in the same run, case by case, for before/after ratios."""

import argparse
import json
import multiprocessing
import os
import random
import re
import subprocess
import sys
import tempfile
import time
from fractions import Fraction
from pathlib import Path

import sympy

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import bareiss_minors, hurwitz_matrix, jacobian_entries  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


# ---- cases: every matrix as rows of {exponents: Fraction} over named variables ----

class Case:
    """A named square matrix over `variables`, each entry a dict {exponent tuple: Fraction}."""

    def __init__(self, name, variables, entries, panel_modes=None):
        self.name, self.variables, self.entries = name, tuple(variables), entries
        self.panel_modes = panel_modes
        self.n = len(entries)


def from_sympy(name, variables, rows, panel_modes=None):
    syms = sympy.symbols(variables)
    entries = [[{e: Fraction(int(c.p), int(c.q)) for e, c in sympy.Poly(x, *syms).as_dict().items()}
                if x != 0 else {} for x in row] for row in rows]
    return Case(name, variables, entries, panel_modes)


def panel_case(modes):
    pi, p1, p2, rt = sympy.symbols("pi p1 p2 R_T")
    rows = jacobian_entries(modes)(pi, p1, p2, rt, sympy.Integer(0), sympy.Integer(1), sympy.Rational)
    return from_sympy(f"panel N = {modes} ({2 * modes}x{2 * modes})", ("pi", "p1", "p2", "R_T"),
                      rows, panel_modes=modes)


def random_coefficient(rng):
    """A small nonzero rational, mostly an integer."""
    num = rng.choice([k for k in range(-9, 10) if k])
    return Fraction(num, rng.choice([1, 1, 1, 2, 3]))


def random_dense(n, params, degree, seed):
    """Every entry a random polynomial of total degree <= `degree` (every monomial present)."""
    rng = random.Random(seed)
    monomials = [e for e in _exponents(params, degree)]
    entries = [[{e: random_coefficient(rng) for e in monomials} for _ in range(n)] for _ in range(n)]
    kind = "linear" if degree == 1 else "quadratic"
    return Case(f"dense {n}x{n}, {kind} in {params}", [f"x{i + 1}" for i in range(params)], entries)


def _exponents(params, degree):
    if params == 0:
        return [()]
    return [(d,) + rest for d in range(degree + 1) for rest in _exponents(params - 1, degree - d)]


def _linear(rng, params):
    return {e: random_coefficient(rng) for e in _exponents(params, 1)}


def tridiagonal(n, params, seed):
    rng = random.Random(seed)
    entries = [[_linear(rng, params) if abs(r - c) <= 1 else {} for c in range(n)] for r in range(n)]
    return Case(f"tridiagonal {n}x{n}, linear in {params}", [f"x{i + 1}" for i in range(params)], entries)


def companion(n, params, seed):
    rng = random.Random(seed)
    one = {(0,) * params: Fraction(1)}
    entries = [[one if c == r + 1 else {} for c in range(n)] for r in range(n - 1)]
    entries.append([_linear(rng, params) for _ in range(n)])
    return Case(f"companion {n}x{n}, linear in {params}", [f"x{i + 1}" for i in range(params)], entries)


def block_diagonal(blocks, size, params, seed):
    rng = random.Random(seed)
    n = blocks * size
    entries = [[_linear(rng, params) if r // size == c // size else {} for c in range(n)] for r in range(n)]
    return Case(f"block {n}x{n} ({blocks} dense {size}x{size}), linear in {params}",
                [f"x{i + 1}" for i in range(params)], entries)


def reaction_network(seed):
    """6x6, 12 rate constants k1..k12: k_i on 12 random off-diagonal places, each column's
    outflow and a unit decay on the diagonal (a compartmental / reaction-network Jacobian)."""
    rng = random.Random(seed)
    n, names = 6, [f"k{i + 1}" for i in range(12)]
    places = rng.sample([(r, c) for r in range(n) for c in range(n) if r != c], 12)
    unit = lambda v: tuple(1 if i == v else 0 for i in range(12))  # noqa: E731
    entries = [[{} for _ in range(n)] for _ in range(n)]
    for v, (r, c) in enumerate(places):
        entries[r][c] = {unit(v): Fraction(1)}
        diagonal = entries[c][c]
        diagonal[unit(v)] = diagonal.get(unit(v), Fraction(0)) - 1
    for i in range(n):
        entries[i][i][(0,) * 12] = Fraction(-1)
    return Case("reaction network 6x6, 12 parameters", names, entries)


def model_case(binary, path):
    doc = json.loads(subprocess.run([binary, "model", str(path), "--format", "json"], check=True,
                                    capture_output=True, text=True).stdout)
    texts = [doc["denominator"]] + [e for row in doc["jacobian"] for e in row]
    found = {w for t in texts for w in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", t)}
    names = doc["parameters"] + sorted(found - set(doc["parameters"]))  # and symbols such as pi, s
    local = {v: sympy.Symbol(v) for v in names}
    den = sympy.sympify(doc["denominator"], locals=local)
    rows = [[sympy.cancel(sympy.sympify(e, locals=local) * den) for e in row] for row in doc["jacobian"]]
    n = len(rows)
    return from_sympy(f"model {path.name} ({n}x{n})", names, rows)


def all_cases(binary, max_modes):
    cases = [panel_case(m) for m in range(2, max_modes + 1)]
    cases += [random_dense(n, k, 1, 1000 * n + k) for n in range(3, 9) for k in range(1, 5)]
    cases += [random_dense(n, k, 2, 2000 * n + k) for n in range(3, 7) for k in range(2, 4)]
    cases += [tridiagonal(8, 3, 31), companion(8, 3, 32), block_diagonal(2, 3, 3, 33)]
    cases += [model_case(binary, p) for p in sorted((ROOT / "examples" / "models").glob("*.toml"))]
    cases.append(reaction_network(41))
    return cases


# ---- exact evaluation of printed polynomials (hopf's SymPy syntax, Symbolica's plain form) ----

def term_count(text):
    """The number of terms of a printed flat sum of monomials."""
    text = text.replace(" ", "")
    return 0 if text == "0" else len(re.findall(r"[+-]?[^+-]+", text))


def evaluate_text(text, point):
    """(value at `point`, number of terms) of a flat sum of monomials such as `-3/2*x^2*y + 7`."""
    text = text.replace(" ", "").replace("**", "^")
    if text == "0":
        return Fraction(0), 0
    total, count = Fraction(0), 0
    for term in re.findall(r"[+-]?[^+-]+", text):
        sign = -1 if term.startswith("-") else 1
        value = Fraction(sign)
        for op, factor in re.findall(r"([*/]?)([^*/]+)", term.lstrip("+-")):
            base, _, exponent = factor.partition("^")
            x = point[base] if base in point else Fraction(base)
            x = x ** int(exponent or 1)
            value = value / x if op == "/" else value * x
        total += value
        count += 1
    return total, count


# ---- the peers: each returns (seconds, [(a_n value, Delta_(n-1) value) per point], terms) ----

def berkowitz(a, zero, one):
    """det(lambda I - A) = c0 lambda^n + .. + cn, division-free (Berkowitz); returns c0 .. cn."""
    poly = [one]
    for r in range(len(a)):
        col = [a[i][r] for i in range(r)]
        t = [one, zero - a[r][r]]
        w = col
        for _ in range(r):
            t.append(zero - sum((a[r][j] * w[j] for j in range(r)), zero))
            w = [sum((a[i][j] * w[j] for j in range(r)), zero) for i in range(r)]
        poly = [sum((t[i - j] * poly[j] for j in range(len(poly)) if 0 <= i - j < len(t)), zero)
                for i in range(len(poly) + 1)]
    return poly


def derive_with(ring_entries, zero, one, exact_div):
    coefficients = berkowitz(ring_entries, zero, one)
    return coefficients, bareiss_minors(hurwitz_matrix(coefficients, zero), exact_div)


def run_flint(case, points):
    import flint
    ctx = flint.fmpq_mpoly_ctx.get(case.variables, "lex")
    conv = lambda d: ctx.from_dict({e: flint.fmpq(c.numerator, c.denominator) for e, c in d.items()})  # noqa: E731
    m = [[conv(d) for d in row] for row in case.entries]
    start = time.perf_counter()
    coefficients, minors = derive_with(m, ctx.constant(0), ctx.constant(1), lambda x, y: x / y)
    seconds = time.perf_counter() - start
    an, dn = coefficients[-1], minors[-2]
    args = lambda p: [flint.fmpq(p[v].numerator, p[v].denominator) for v in case.variables]  # noqa: E731
    values = [(Fraction(str(an(*args(p)))), Fraction(str(dn(*args(p))))) for p in points]
    return seconds, values, (len(an), len(dn))


def run_sympy(case, points):
    from sympy import QQ
    from sympy.polys.matrices import DomainMatrix
    domain = QQ[tuple(sympy.symbols(case.variables))]
    r = domain.ring
    m = [[r.from_dict({e: QQ(c.numerator, c.denominator) for e, c in d.items()}) for d in row]
         for row in case.entries]
    start = time.perf_counter()
    coefficients = DomainMatrix(m, (case.n, case.n), domain).charpoly()
    minors = bareiss_minors(hurwitz_matrix(coefficients, r.zero), lambda x, y: x.exquo(y))
    seconds = time.perf_counter() - start
    an, dn = coefficients[-1], minors[-2]
    qq = lambda p: [QQ(p[v].numerator, p[v].denominator) for v in case.variables]  # noqa: E731
    val = lambda poly, p: Fraction(str(poly(*qq(p)))) if len(case.variables) > 1 else Fraction(str(poly(qq(p)[0])))  # noqa: E731
    values = [(val(an, p), val(dn, p)) for p in points]
    return seconds, values, (len(an), len(dn))


def run_symbolica(case, points):
    import symbolica
    E = symbolica.Expression
    names = [f"sv_{v}" for v in case.variables]  # Symbolica reserves some names (pi)
    def conv(d):
        text = " + ".join(f"({c.numerator}/{c.denominator})" + "".join(
            f"*{names[i]}^{k}" for i, k in enumerate(e) if k) for e, c in d.items()) or "0"
        return E.parse(text).to_polynomial()
    m = [[conv(d) for d in row] for row in case.entries]
    zero, one = E.parse("0").to_polynomial(), E.parse("1").to_polynomial()
    start = time.perf_counter()
    coefficients, minors = derive_with(m, zero, one, lambda x, y: x / y)
    seconds = time.perf_counter() - start
    an, dn = coefficients[-1], minors[-2]
    values = []
    for p in points:
        named = {f"sv_{v}": x for v, x in p.items()}
        values.append((evaluate_text(str(an), named)[0], evaluate_text(str(dn), named)[0]))
    return seconds, values, (an.nterms(), dn.nterms())


PEERS = {"FLINT": run_flint, "Symbolica": run_symbolica, "SymPy": run_sympy}


def _child(peer, case, points, queue):
    try:
        queue.put(PEERS[peer](case, points))
    except Exception as e:  # reported, not raised: a peer's failure is a row of the table
        queue.put(f"{type(e).__name__}: {e}")


def run_peer_once(peer, case, points, limit):
    queue = multiprocessing.Queue()
    proc = multiprocessing.Process(target=_child, args=(peer, case, points, queue))
    proc.start()
    try:
        result = queue.get(timeout=limit)
    except Exception:
        result = None
    proc.join(1)
    if proc.is_alive():
        proc.terminate()
        proc.join()
    return result


def best_of_three(run):
    """The fastest of three runs; stops at the first that fails or times out."""
    best = None
    for _ in range(3):
        r = run()
        if r is None or isinstance(r, str):
            return r if best is None else best
        if best is None or r[0] < best[0]:
            best = r
    return best


# ---- hopf ----

def matrix_text(case):
    def entry(d):
        text = " + ".join(f"({c.numerator}/{c.denominator})" + "".join(
            f"*{case.variables[i]}^{k}" for i, k in enumerate(e) if k) for e, c in d.items())
        return text or "0"
    return "\n".join(", ".join(entry(d) for d in row) for row in case.entries) + "\n"


DERIVATION_STAGES = ("characteristic polynomial", "Hurwitz minors", "restore")


class HopfFailed(Exception):
    """hopf exited with an error (the first line of its message)."""


def run_hopf_once(binary, case, directory, limit):
    if case.panel_modes is not None:
        command = [binary, "derive", "--modes", str(case.panel_modes), "--algorithm", "auto"]
    else:
        path = Path(directory) / "matrix.txt"
        path.write_text(matrix_text(case))
        command = [binary, "hurwitz", str(path), "--max-terms", "1000000000"]
    start = time.perf_counter()
    run = subprocess.run(command + ["--format", "json", "--time"], capture_output=True, text=True,
                         timeout=limit)
    wall = time.perf_counter() - start
    if run.returncode != 0:
        raise HopfFailed(run.stderr.strip().splitlines()[0] if run.stderr.strip() else f"exit {run.returncode}")
    stages = [line.rsplit(None, 1) for line in run.stderr.splitlines()[1:] if line.strip()]
    # What the peers compute: the characteristic polynomial and the minors (and, for the panel,
    # restoring pi); not the model's matrix, Liu's conditions or printing.
    in_process = sum(float(t) for name, t in stages if name.startswith(DERIVATION_STAGES))
    return in_process, wall, run.stdout


def run_hopf(binary, case, directory, limit):
    runs = [run_hopf_once(binary, case, directory, limit) for _ in range(3)]
    return min(r[0] for r in runs), min(r[1] for r in runs), json.loads(runs[0][2])


def baseline_cells(args, case, directory, t_in):
    """The baseline binary's in-process time on `case` and the ratio to hopf's `t_in`."""
    try:
        t_base = run_hopf(args.baseline, case, directory, args.hopf_limit)[0]
    except (HopfFailed, subprocess.TimeoutExpired):
        return ["failed", "-"]
    return [fmt(t_base), f"{t_base / t_in:.2f}x" if t_in else "-"]


def random_points(case, rng, count=2):
    return [{v: Fraction(rng.randint(-40, 40) or 1, rng.randint(1, 9)) for v in case.variables}
            for _ in range(count)]


def fmt(seconds):
    return f"{seconds:.4f}" if seconds >= 0.001 else f"{seconds * 1000:.3f}m"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--hopf", default=str(ROOT / "target" / "release" / "hopf"))
    parser.add_argument("--limit", type=float, default=20.0, help="seconds per peer run")
    parser.add_argument("--hopf-limit", type=float, default=300.0, help="seconds per hopf run")
    parser.add_argument("--max-modes", type=int, default=8)
    parser.add_argument("--only", default="", help="run only the cases whose name contains this")
    parser.add_argument("--markdown", help="also write the table as Markdown to this file")
    parser.add_argument("--baseline", help="another hopf binary (an earlier commit) timed in the same "
                        "run: its in-process time and the ratio baseline / hopf are added as columns")
    args = parser.parse_args()
    multiprocessing.set_start_method("fork")
    import flint
    import symbolica  # noqa: F401  (imported before the forks: its banner once, its start-up not timed)
    print(f"python-flint {flint.__version__}, Symbolica {symbolica.get_version()}, SymPy {sympy.__version__}; "
          f"seconds (m = milliseconds), best of 3; peer runs stopped at {args.limit:g} s", flush=True)
    header = ["case", "terms Delta_(n-1)", *PEERS, "hopf in process", "hopf process", "best peer / hopf"]
    if args.baseline:
        header += ["baseline in process", "baseline / hopf"]
    rows, behind = [], []
    rng = random.Random(21)
    cases = [c for c in all_cases(args.hopf, args.max_modes) if args.only in c.name]
    with tempfile.TemporaryDirectory() as directory:
        for case in cases:
            points = random_points(case, rng)
            try:
                t_in, t_wall, doc = run_hopf(args.hopf, case, directory, args.hopf_limit)
            except (HopfFailed, subprocess.TimeoutExpired) as e:
                reason = f"stopped at {args.hopf_limit:g} s" if isinstance(e, subprocess.TimeoutExpired) else str(e)
                print(f"  hopf on {case.name}: {reason}", file=sys.stderr)
                behind.append((case.name, float("nan")))
                rows.append([case.name, "", *[""] * len(PEERS), "failed", "failed", "-"]
                            + (baseline_cells(args, case, directory, None) if args.baseline else []))
                print("  ".join(rows[-1]), flush=True)
                continue
            named = lambda p: {v: p[v] for v in case.variables}  # noqa: E731
            a_n, delta = doc["charpoly"][-1], doc["hurwitz"][-2]
            ours = [(evaluate_text(a_n, named(p))[0], evaluate_text(delta, named(p))[0]) for p in points]
            terms = (term_count(a_n), term_count(delta))
            cells, best, bound = [], None, False
            for peer in PEERS:
                r = best_of_three(lambda: run_peer_once(peer, case, points, args.limit))
                if r is None:
                    cells.append(f">{args.limit:g}")
                    bound = bound or best is None
                    best = args.limit if best is None else min(best, args.limit)
                    continue
                if isinstance(r, str):
                    cells.append("failed")
                    print(f"  {peer} on {case.name}: {r}", file=sys.stderr)
                    continue
                seconds, values, peer_terms = r
                if values != ours or tuple(peer_terms) != terms:
                    sys.exit(f"{case.name}: {peer} disagrees with hopf (a_n, Delta_(n-1)) values "
                             f"{values} against {ours}, terms {peer_terms} against {terms}")
                cells.append(fmt(seconds))
                bound = bound and seconds >= args.limit
                best = seconds if best is None else min(best, seconds)
            ratio = best / t_in if best is not None and t_in > 0 else float("nan")
            if ratio < 1:
                behind.append((case.name, ratio))
            shown = (">" if bound else "") + f"{ratio:.2f}x"
            row = [case.name, str(terms[1]), *cells, fmt(t_in), fmt(t_wall), shown]
            if args.baseline:
                row += baseline_cells(args, case, directory, t_in)
            rows.append(row)
            print("  ".join(row), flush=True)
    if behind:
        print("hopf behind the best peer (in process): "
              + "; ".join(f"{name} " + ("no result" if ratio != ratio else f"{ratio:.2f}x")
                         for name, ratio in behind))
    if args.markdown:
        lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(row) + " |" for row in rows]
        Path(args.markdown).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
