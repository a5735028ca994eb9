"""Polynomials as the native module hands them over (terms), and their three conversions:
SymPy expressions (built from the terms, never by parsing text), python-flint's
``fmpq_mpoly`` and plain dicts."""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Dict, List, Sequence, Tuple

import sympy

#: One term: numerator, denominator, exponents (in the order of the variables).
Term = Tuple[int, int, Sequence[int]]


def to_sympy(terms: List[Term], gens: Sequence[sympy.Symbol]) -> sympy.Expr:
    """The SymPy expression of ``terms`` over ``gens``, via ``sympy.Poly.from_dict`` over QQ."""
    if not terms:
        return sympy.Integer(0)
    if not gens:
        n, d, _ = terms[0]
        return sympy.Rational(n, d)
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
