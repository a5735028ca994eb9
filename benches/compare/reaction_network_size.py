#!/usr/bin/env python3
"""The size of the suite's 12-parameter reaction-network case, which no route of hopf (and no
peer within the suite's limit) derives: its characteristic polynomial factored by python-flint,
and the number of terms of Delta_5, formed from that factorisation.

For p = (lambda + 1)(lambda + 1 + s) q with q monic of degree 4, Orlando's formula
Delta_(n-1) = +- prod_(i<j) (r_i + r_j) over the roots splits into the pairs within q
(Delta_3(q)), the pair -1, -1 - s (-(2 + s)) and the cross pairs (q(1) q(1 + s)), so
Delta_5 = +- (2 + s) q(1) q(1 + s) Delta_3(q). With --delta4, Delta_4 is also formed by
fraction-free Bareiss over the Hurwitz matrix (about a minute and a half).

    python3 benches/compare/reaction_network_size.py [--delta4]"""

import sys
import time
from pathlib import Path

import flint

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import bareiss_minors, hurwitz_matrix  # noqa: E402
from suite import berkowitz, reaction_network  # noqa: E402


def coefficients_in_lambda(poly, ctx, degree):
    """`poly` (lambda first) as its coefficients of lambda^degree .. lambda^0."""
    by_power = {}
    for exps, c in poly.to_dict().items():
        by_power.setdefault(exps[0], {})[(0,) + tuple(exps[1:])] = c
    return [ctx.from_dict(by_power.get(degree - k, {})) for k in range(degree + 1)]


def main():
    case = reaction_network(41)
    ctx = flint.fmpq_mpoly_ctx.get(("lam",) + case.variables, "lex")
    lam, zero, one = ctx.gens()[0], ctx.constant(0), ctx.constant(1)
    entry = lambda d: ctx.from_dict({(0,) + e: flint.fmpq(c.numerator, c.denominator)  # noqa: E731
                                     for e, c in d.items()})
    a = [[entry(d) for d in row] for row in case.entries]
    n = case.n
    shifted = [[(lam if r == c else zero) - a[r][c] for c in range(n)] for r in range(n)]
    p = bareiss_minors(shifted, lambda x, y: x / y)[-1]
    factors = [f for f, _ in p.factor()[1]]
    print("factors of det(lambda I - A), terms each:", [len(f) for f in factors])
    q = max(factors, key=len)
    s = [f for f in factors if len(f) == 5][0] - lam - 1  # lambda + 1 + s
    qc = coefficients_in_lambda(q, ctx, 4)
    delta3 = bareiss_minors(hurwitz_matrix(qc, zero), lambda x, y: x / y)[2]

    def q_at(x):
        value = zero
        for c in qc:
            value = value * x + c
        return value

    start = time.perf_counter()
    delta5 = (2 + s) * q_at(one) * q_at(1 + s) * delta3
    print(f"Delta_3(q): {len(delta3)} terms; Delta_5: {len(delta5)} terms "
          f"({time.perf_counter() - start:.1f} s)")
    coefficients = berkowitz([[entry(d) for d in row] for row in case.entries], zero, one)
    print(f"a_6: {len(coefficients[-1])} terms")
    if "--delta4" in sys.argv:
        start = time.perf_counter()
        delta4 = bareiss_minors(hurwitz_matrix(coefficients, zero)[:4], lambda x, y: x / y)
        print(f"Delta_4: {len(delta4[3])} terms ({time.perf_counter() - start:.1f} s)")


if __name__ == "__main__":
    main()
