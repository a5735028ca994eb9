"""Polynomials as the native module hands them over (terms), and their three conversions:
SymPy expressions (built from the terms, never by parsing text), python-flint's
``fmpq_mpoly`` and plain dicts."""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Dict, List, Sequence, Tuple

import sympy
from sympy.core.add import _addsort
from sympy.core.mul import _mulsort

#: One term: numerator, denominator, exponents (in the order of the variables).
Term = Tuple[int, int, Sequence[int]]


def to_sympy(terms: List[Term], gens: Sequence[sympy.Expr]) -> sympy.Expr:
    """The SymPy expression of ``terms`` over ``gens``.

    Built from the terms without SymPy's canonicalisation, in the canonical form it would
    reach: each product's factors sorted as ``Mul`` sorts them (number first), the sum's terms
    sorted as ``Add`` sorts them (number first). The result is the expression that
    ``sympy.Poly.from_dict(..., domain=QQ).as_expr()`` gives, with the same ``args``, about
    three times faster (the tests compare the two)."""
    powers: Dict[Tuple[int, int], sympy.Expr] = {}
    constant = sympy.Integer(0)
    summands = []
    for n, d, exps in terms:
        factors = []
        for v, k in enumerate(exps):
            if k:
                power = powers.get((v, k))
                if power is None:
                    power = powers[(v, k)] = gens[v] if k == 1 else sympy.Pow(gens[v], k)
                factors.append(power)
        c = sympy.Rational(n, d)
        if not factors:
            constant = c
            continue
        _mulsort(factors)
        if c == 1 and len(factors) == 1:
            summands.append(factors[0])
        else:
            summands.append(sympy.Mul._from_args(factors if c == 1 else [c] + factors))
    if not summands:
        return constant
    if constant == 0 and len(summands) == 1:
        return summands[0]
    _addsort(summands)
    if constant != 0:
        summands.insert(0, constant)
    return sympy.Add._from_args(summands)


def to_sympy_canonical(terms: List[Term], gens: Sequence[sympy.Expr]) -> sympy.Expr:
    """The same expression through ``sympy.Poly.from_dict(..., domain=QQ).as_expr()`` (the
    reference :func:`to_sympy` is tested against)."""
    if not terms:
        return sympy.Integer(0)
    if not gens:
        return sympy.Rational(terms[0][0], terms[0][1])
    qq = sympy.QQ
    rep = {tuple(e): qq(n, d) for n, d, e in terms}
    return sympy.Poly.from_dict(rep, *gens, domain=qq).as_expr()


def to_dict(terms: List[Term]) -> Dict[Tuple[int, ...], Fraction]:
    """``{exponents: Fraction}``."""
    return {tuple(e): Fraction(n, d) for n, d, e in terms}


def to_flint(terms: List[Term], names: Sequence[str]) -> Any:
    """python-flint's ``fmpq_mpoly`` of ``terms`` (ImportError without python-flint)."""
    try:
        import flint
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("as_flint() needs python-flint: pip install python-flint") from e
    ctx = flint.fmpq_mpoly_ctx.get(tuple(names) or ("x",), "lex")
    width = len(names) or 1
    rep = {tuple(e) if names else (0,) * width: flint.fmpq(n, d) for n, d, e in terms}
    return ctx.from_dict(rep)
