"""Polynomials as the native module hands them over (terms), and their three conversions:
SymPy expressions (built from the terms, never by parsing text), python-flint's
``fmpq_mpoly`` and plain dicts."""

from __future__ import annotations

from fractions import Fraction
from operator import itemgetter
from typing import Any, Dict, List, Sequence, Tuple

import sympy
from sympy.core.basic import Basic, ordering_of_classes

#: One term: numerator, denominator, exponents (in the order of the variables).
Term = Tuple[int, int, Sequence[int]]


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


def compare_key(e: Basic) -> Tuple[Any, ...]:
    """A key whose order is ``Basic.compare``'s, which ``Add`` and ``Mul`` sort their args by:
    the class, then the length of the hashable content, then its items in turn (for
    expressions whose hashable content holds expressions, numbers, strings and tuples, as
    symbols, numbers, powers and products do; ``TypeError`` otherwise)."""
    items = []
    for x in e._hashable_content():
        if isinstance(x, Basic):
            items.append(compare_key(x))
        elif isinstance(x, (int, str, tuple)):
            items.append(x)
        else:
            raise TypeError(f"no compare key for {type(x).__name__} in {e!r}")
    return (_class_key(type(e)), len(items), tuple(items))


#: A reduced fraction as SymPy's number without its gcd (``from_coprime_ints``, SymPy 1.13
#: and later), else by ``Rational``.
_COPRIME = getattr(sympy.Rational, "from_coprime_ints", sympy.Rational)

_MUL = _class_key(sympy.Mul)


def _number(n: int, d: int) -> Tuple[Tuple[Any, ...], sympy.Expr]:
    """``n/d`` (``d > 0``, coprime, as the native module's terms are) and its compare key."""
    c = sympy.Integer(n) if d == 1 else _COPRIME(n, d)
    content = c._hashable_content()
    return (_class_key(type(c)), len(content), content), c


def to_sympy(terms: List[Term], gens: Sequence[sympy.Expr]) -> sympy.Expr:
    """The SymPy expression of ``terms`` over ``gens`` (commutative symbols or ``pi``).

    Built from the terms without SymPy's canonicalisation, in the canonical form it would
    reach: each product's factors, and then the sum's terms, sorted as ``Mul`` and ``Add``
    sort them (``Basic.compare``, here by :func:`compare_key`, one key per expression), the
    number first. The result is the expression that
    ``sympy.Poly.from_dict(..., domain=QQ).as_expr()`` gives, with the same ``args`` (the
    tests compare the two)."""
    powers: Dict[Tuple[int, int], Tuple[Tuple[Any, ...], sympy.Expr]] = {}
    constant = sympy.Integer(0)
    summands = []
    for n, d, exps in terms:
        factors = []
        for v, k in enumerate(exps):
            if k:
                power = powers.get((v, k))
                if power is None:
                    p = gens[v] if k == 1 else sympy.Pow(gens[v], k)
                    power = powers[(v, k)] = (compare_key(p), p)
                factors.append(power)
        if not factors:
            constant = _number(n, d)[1]
            continue
        factors.sort(key=itemgetter(0))
        if n == 1 and d == 1 and len(factors) == 1:
            summands.append(factors[0])
            continue
        keys = tuple(k for k, _ in factors)
        args = [p for _, p in factors]
        if n != 1 or d != 1:
            key, c = _number(n, d)
            keys, args = (key,) + keys, [c] + args
        summands.append(((_MUL, len(args), keys), sympy.Mul._from_args(args, True)))
    if not summands:
        return constant
    if constant == 0 and len(summands) == 1:
        return summands[0][1]
    summands.sort(key=itemgetter(0))
    args = [e for _, e in summands]
    if constant != 0:
        args.insert(0, constant)
    return sympy.Add._from_args(args, True)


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
