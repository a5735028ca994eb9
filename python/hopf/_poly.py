"""Polynomials as the native module hands them over (terms), and their three conversions:
SymPy expressions (built from the terms, never by parsing text), python-flint's
``fmpq_mpoly`` and plain dicts."""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Dict, List, Sequence, Tuple

import sympy
from sympy.core.add import _addsort
from sympy.core.basic import Basic, ordering_of_classes

#: One term: numerator, denominator, exponents (in the order of the variables).
Term = Tuple[int, int, Sequence[int]]


class _Unkeyable(Exception):
    """An expression whose order :func:`_compare_key` cannot reproduce."""


#: :func:`_class_key`'s keys, by class.
_CLASS_KEYS: Dict[type, Tuple[int, str]] = {}


def _class_key(cls: type) -> Tuple[int, str]:
    """The place of a class in ``Basic.compare``: its index in ``ordering_of_classes``, else
    after all of them, by name."""
    key = _CLASS_KEYS.get(cls)
    if key is None:
        name = cls.__name__
        try:
            key = (ordering_of_classes.index(name), "")
        except ValueError:
            key = (len(ordering_of_classes) + 1, name)
        _CLASS_KEYS[cls] = key
    return key


def _compare_key(e: Basic, memo: Dict[int, Any]) -> Any:
    """A key whose order is ``Basic.compare``'s, which ``Add`` and ``Mul`` sort their args by:
    class, then the length of the hashable content, then its items in turn (``memo`` holds the
    keys made, by ``id``)."""
    key = memo.get(id(e))
    if key is None:
        items = []
        for x in e._hashable_content():
            if isinstance(x, Basic):
                items.append(_compare_key(x, memo))
            elif isinstance(x, (int, str, tuple)):
                items.append(x)
            else:
                raise _Unkeyable
        key = memo[id(e)] = (_class_key(type(e)), len(items), tuple(items))
    return key


def _sort_args(args: List[Any], memo: Dict[int, Any]) -> None:
    """``args`` sorted in place as ``Add`` and ``Mul`` sort theirs (``_addsort``, the same
    order as ``_mulsort``), by :func:`_compare_key` where it applies: one key per expression
    instead of ``Basic.compare`` at every comparison."""
    try:
        args.sort(key=lambda e: _compare_key(e, memo))
    except (_Unkeyable, TypeError):
        _addsort(args)


#: A reduced fraction as SymPy's number without its gcd (``from_coprime_ints``, SymPy 1.13
#: and later), else by ``Rational``.
_COPRIME = getattr(sympy.Rational, "from_coprime_ints", sympy.Rational)


def _rational(n: int, d: int) -> sympy.Expr:
    """``n/d`` (``d > 0``, coprime: the native module's terms are reduced)."""
    return sympy.Integer(n) if d == 1 else _COPRIME(n, d)


def to_sympy(terms: List[Term], gens: Sequence[sympy.Expr]) -> sympy.Expr:
    """The SymPy expression of ``terms`` over ``gens`` (commutative symbols or ``pi``).

    Built from the terms without SymPy's canonicalisation, in the canonical form it would
    reach: each product's factors sorted as ``Mul`` sorts them (number first), the sum's terms
    sorted as ``Add`` sorts them (number first). The result is the expression that
    ``sympy.Poly.from_dict(..., domain=QQ).as_expr()`` gives, with the same ``args`` (the tests
    compare the two), several times faster."""
    powers: Dict[Tuple[int, int], sympy.Expr] = {}
    memo: Dict[int, Any] = {}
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
        c = _rational(n, d)
        if not factors:
            constant = c
            continue
        _sort_args(factors, memo)
        if c == 1 and len(factors) == 1:
            summands.append(factors[0])
        else:
            summands.append(sympy.Mul._from_args(factors if c == 1 else [c] + factors, True))
    if not summands:
        return constant
    if constant == 0 and len(summands) == 1:
        return summands[0]
    _sort_args(summands, memo)
    if constant != 0:
        summands.insert(0, constant)
    return sympy.Add._from_args(summands, True)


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
