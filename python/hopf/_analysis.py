"""The result of an exact Hurwitz analysis (``hopf.hurwitz``, ``Model.analysis``,
``hopf.panel.derive``): SymPy expressions made on first use, the text report, LaTeX and
Markdown for notebooks rendered on first use, terms as dicts or python-flint polynomials."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any, Dict, List, Optional, Tuple

import sympy

from . import _poly

#: The eigenvalue's symbol of the characteristic polynomial.
LAMBDA = sympy.Symbol("lambda")


@dataclass(frozen=True)
class HopfConditions:
    """Liu's conditions for a pair of purely imaginary roots ``+-i omega`` with every other
    root in the open left half-plane: ``zero`` (``Delta_(n-1)``) vanishes, every expression of
    ``positive`` (``a_n, Delta_1 .. Delta_(n-2)``, keyed by label) is positive, and then
    ``omega_squared = a_n Delta_(n-3) / Delta_(n-2)`` (``None`` where ``Delta_(n-2)`` is
    identically zero: the conditions never hold)."""

    zero: sympy.Expr
    positive: Dict[str, sympy.Expr]
    omega_squared: Optional[sympy.Expr]


class Analysis:
    """Characteristic polynomial, Hurwitz minors and Liu's Hopf conditions of a matrix,
    exactly.

    Attributes (SymPy, made on first use): ``variables`` (the symbols), ``coefficients``
    (``a0 .. an`` of ``det(lambda I - A)``), ``charpoly`` (the polynomial in ``lambda``),
    ``minors`` (``Delta_1 .. Delta_n``) and ``hopf`` (:class:`HopfConditions`, ``None`` for a
    1x1 matrix). ``str()`` is the CLI's text report; ``route`` the algorithm of the minors.
    """

    def __init__(self, native: Dict[str, Any]):
        self._native = native
        self.names: Tuple[str, ...] = tuple(native["variables"])
        self.route: str = native["route"]

    def __str__(self) -> str:
        return self._text

    @cached_property
    def _text(self) -> str:
        rendering = self._native.get("rendering")
        return str(self._native["text"]) if rendering is None else rendering.text()

    @cached_property
    def _latex(self) -> Tuple[List[str], List[str], Optional[Tuple[str, str]]]:
        rendering = self._native.get("rendering")
        return self._native["latex"] if rendering is None else rendering.latex()

    def __getstate__(self) -> Dict[str, Any]:
        """Pickling: the native renderer is replaced by what it renders."""
        state = dict(self.__dict__)
        native = dict(self._native)
        if native.pop("rendering", None) is not None:
            native["text"], native["latex"] = self._text, self._latex
        state["_native"] = native
        return state

    def __repr__(self) -> str:
        n = len(self._native["charpoly"]) - 1
        return f"<hopf.Analysis of degree {n} in {', '.join(self.names) or 'no variables'}>"

    @cached_property
    def variables(self) -> Tuple[sympy.Symbol, ...]:
        """The variables, as SymPy symbols, in the order of the terms' exponents (``pi``, as in
        the panel's polynomials, is ``sympy.pi``)."""
        return tuple(sympy.pi if n == "pi" else sympy.Symbol(n) for n in self.names)

    def _expr(self, terms: List[_poly.Term]) -> sympy.Expr:
        return _poly.to_sympy(terms, self.variables)

    def expression(self, name: str) -> sympy.Expr:
        """One quantity as a SymPy expression, by name (``"a3"``, ``"Delta_2"``), converting only
        that one."""
        cache = self.__dict__.setdefault("_expressions", {})
        if name not in cache:
            cache[name] = self._expr(self._lookup(self._named_terms(), name))
        return cache[name]

    @cached_property
    def coefficients(self) -> List[sympy.Expr]:
        """``a0 .. an`` of ``det(lambda I - A) = a0 lambda^n + ... + an`` (``a0 = 1``)."""
        return [self.expression(f"a{k}") for k in range(len(self._native["charpoly"]))]

    @cached_property
    def charpoly(self) -> sympy.Expr:
        """``det(lambda I - A)`` as an expression in ``hopf.LAMBDA`` (``Symbol('lambda')``)."""
        n = len(self.coefficients) - 1
        return sympy.Add(*[a * LAMBDA ** (n - k) for k, a in enumerate(self.coefficients)])

    @cached_property
    def minors(self) -> List[sympy.Expr]:
        """The Hurwitz minors ``Delta_1 .. Delta_n``."""
        return [self.expression(f"Delta_{k + 1}") for k in range(len(self._native["minors"]))]

    @cached_property
    def hopf(self) -> Optional[HopfConditions]:
        """Liu's conditions (``None`` for n = 1: no pair of imaginary roots)."""
        native = self._native.get("hopf")
        if native is None:
            return None
        zero, positive, omega = native
        omega_squared = None
        if omega is not None:
            omega_squared = self._expr(omega[0]) / self._expr(omega[1])
        return HopfConditions(
            zero=self._expr(zero),
            positive={label: self._expr(t) for label, t in positive},
            omega_squared=omega_squared,
        )

    def _named_terms(self) -> Dict[str, List[_poly.Term]]:
        named = {f"a{k}": t for k, t in enumerate(self._native["charpoly"])}
        named.update({f"Delta_{k + 1}": t for k, t in enumerate(self._native["minors"])})
        return named

    def terms(self, name: Optional[str] = None) -> Dict[Any, Any]:
        """The terms ``{exponents: Fraction}`` of ``name`` (``"a3"``, ``"Delta_2"``), or of
        every coefficient and minor by name. Exponents follow :attr:`names`."""
        named = self._named_terms()
        if name is not None:
            return _poly.to_dict(self._lookup(named, name))
        return {k: _poly.to_dict(t) for k, t in named.items()}

    def as_flint(self, name: Optional[str] = None) -> Any:
        """python-flint ``fmpq_mpoly`` of ``name`` or a dict of all (needs python-flint)."""
        named = self._named_terms()
        if name is not None:
            return _poly.to_flint(self._lookup(named, name), self.names)
        return {k: _poly.to_flint(t, self.names) for k, t in named.items()}

    @staticmethod
    def _lookup(named: Dict[str, List[_poly.Term]], name: str) -> List[_poly.Term]:
        from ._errors import InputError

        if name not in named:
            raise InputError(f"{name!r} is not a coefficient or minor; use one of {', '.join(named)}")
        return named[name]

    def _latex_lines(self) -> List[Tuple[str, str]]:
        charpoly, minors, omega = self._latex
        lines = [(f"a_{{{k}}}", t) for k, t in enumerate(charpoly)]
        lines += [(f"\\Delta_{{{k + 1}}}", t) for k, t in enumerate(minors)]
        if omega is not None:
            num, den = omega
            lines.append(("\\omega^2", num if den == "1" else f"\\frac{{{num}}}{{{den}}}"))
        return lines

    def _repr_latex_(self) -> str:
        rows = " \\\\\n".join(f"{k} &= {v}" for k, v in self._latex_lines())
        return f"$$\\begin{{aligned}}\n{rows}\n\\end{{aligned}}$$"

    def _repr_markdown_(self) -> str:
        n = len(self._native["charpoly"]) - 1
        head = f"**Hurwitz analysis, degree {n}** (route: {self.route})\n\n| quantity | value |\n|---|---|\n"
        body = "\n".join(f"| ${k}$ | ${v}$ |" for k, v in self._latex_lines())
        hopf = self._native.get("hopf")
        conditions = ""
        if hopf is not None:
            labels = ", ".join(label for label, _ in hopf[1])
            conditions = f"\n\nHopf (Liu): $\\Delta_{{{n - 1}}} = 0$ with {labels} > 0."
        return head + body + conditions


__all__ = ["Analysis", "HopfConditions", "LAMBDA"]
