"""``hopf.lambdify``: polynomials compiled to hopf's tape (Horner schemes with shared
subexpressions, ``hopf_eval::compile``) and evaluated over numpy arrays without the GIL."""

from __future__ import annotations

from typing import Any, List, Optional, Sequence, Union

import numpy as np
import sympy

from . import _native
from ._errors import InputError


def _factor_text(f: sympy.Expr) -> Optional[str]:
    if f.is_Symbol or f is sympy.pi:
        return str(f)
    if f.is_Pow and f.exp.is_Integer and f.exp > 0 and (f.base.is_Symbol or f.base is sympy.pi):
        return f"{f.base}^{f.exp}"
    return None


def expression_text(expr: Any) -> str:
    """``expr`` as the text hopf's parser reads: a polynomial written term by term straight from
    SymPy's tree (SymPy's own printer sorts the terms, which takes seconds for thousands); any
    other expression as SymPy prints it, for the parser to accept or name what it cannot."""
    if isinstance(expr, str):
        return expr
    e = sympy.sympify(expr)
    terms = []
    for term in sympy.Add.make_args(e):
        c, rest = term.as_coeff_Mul()
        factors = [_factor_text(f) for f in sympy.Mul.make_args(rest)] if rest != 1 else []
        if None in factors or not c.is_Rational:
            return sympy.sstr(e, order="none")
        terms.append("*".join([f"({c})"] + factors))
    return " + ".join(terms)


def _names(args: Any) -> List[str]:
    if isinstance(args, str) or not hasattr(args, "__iter__"):
        args = [args]
    return [str(a) for a in args]


class CompiledFunction:
    """A compiled set of polynomials: call it with one array (or number) per argument; the
    arrays broadcast, and the result has their shape (one array per expression when a list
    was compiled)."""

    def __init__(self, exprs: Any, args: Any):
        self.single = not isinstance(exprs, (list, tuple))
        texts = [expression_text(e) for e in ([exprs] if self.single else exprs)]
        self.args = _names(args)
        self._tape = _native.compile_tape(texts, self.args)

    def __repr__(self) -> str:
        return f"<hopf.CompiledFunction of {', '.join(self.args)}: {self._tape.outputs} output(s)>"

    def __call__(self, *values: Any) -> Union[np.ndarray, List[np.ndarray]]:
        if len(values) != len(self.args):
            raise InputError(f"the function takes {len(self.args)} argument(s) ({', '.join(self.args)}), not {len(values)}")
        arrays = np.broadcast_arrays(*[np.asarray(v, dtype=np.float64) for v in values])
        shape = arrays[0].shape if arrays else ()
        points = int(np.prod(shape)) if shape else 1
        inputs = np.concatenate([a.ravel() for a in arrays]) if arrays else np.zeros(0)
        raw = self._tape.evaluate(np.ascontiguousarray(inputs).tobytes(), points)
        out = np.frombuffer(raw, dtype=np.float64).reshape((self._tape.outputs,) + shape)
        results = [o.copy() if shape else float(o) for o in out]
        return results[0] if self.single else results


def lambdify(args: Sequence[Any], exprs: Any) -> CompiledFunction:
    """Compiles the polynomial ``exprs`` (one SymPy expression or string, or a list) in the
    arguments ``args`` (symbols or names, SymPy's order) to hopf's evaluation tape, like
    ``sympy.lambdify(args, exprs, "numpy")``. ``pi`` is the circle constant unless it is an
    argument. Only polynomials with rational coefficients are taken (an
    :class:`hopf.InputError` names the first other thing found).

    >>> import hopf, sympy
    >>> x, y = sympy.symbols("x y")
    >>> f = hopf.lambdify([x, y], x**2 - 3*x*y)
    >>> float(f(2.0, 1.0))
    -2.0
    """
    return CompiledFunction(exprs, args)
