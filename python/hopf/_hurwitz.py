"""``hopf.hurwitz``: the analysis of ``hopf hurwitz FILE`` for a SymPy matrix, a list of lists
or a matrix file."""

from __future__ import annotations

import os
import threading
from typing import Any, Mapping, Optional, Sequence, Tuple, Union

import sympy
from sympy import Basic
from sympy.printing.str import StrPrinter

from . import _native
from ._analysis import Analysis
from ._errors import InputError, read_input

#: What ``hurwitz`` takes: a ``sympy.Matrix``, rows of entries (strings or numbers), or a path.
MatrixLike = Union[Any, Sequence[Sequence[Any]], str, "os.PathLike[str]"]

#: The name of an in-memory matrix in messages.
IN_MEMORY = "<matrix>"


#: Per thread (a printer counts its depth as it prints), SymPy's ``str()`` without sorting
#: each sum's terms: ten times faster, and the order does not matter to the parser.
_PRINTERS = threading.local()


def _sympy_text(entry: Basic) -> str:
    for atom in entry.atoms():
        if atom.is_number and not (atom.is_Rational or atom.is_Float or atom is sympy.pi):
            raise InputError(
                f"{IN_MEMORY}: the entry {entry} holds the constant {atom}, which is not allowed: "
                "an entry is a polynomial with rational coefficients in symbols (and pi)"
            )
    printer = getattr(_PRINTERS, "printer", None)
    if printer is None:
        printer = _PRINTERS.printer = StrPrinter({"order": "none"})
    return printer.doprint(entry)


def _entry_text(entry: Any) -> str:
    text = _sympy_text(entry) if isinstance(entry, Basic) else str(entry)
    if "," in text or "\n" in text:
        raise InputError(
            f"{IN_MEMORY}: the entry {text!r} is not allowed: an entry is a polynomial "
            "(+ - * / ^ **, integers, fractions, names) without commas or line breaks"
        )
    return text


def matrix_text(a: Any) -> str:
    """The matrix ``a`` (SymPy matrix or rows) in the CLI's matrix-file form."""
    if hasattr(a, "tolist") and hasattr(a, "shape"):
        a = a.tolist()
    if isinstance(a, (str, bytes)) or not hasattr(a, "__iter__"):
        raise InputError(f"{IN_MEMORY}: expected a sympy.Matrix, a list of rows or a path, not {type(a).__name__}")
    rows = []
    for r in a:
        if isinstance(r, (str, bytes)) or not hasattr(r, "__iter__"):
            raise InputError(f"{IN_MEMORY}: each row must be a list of entries, not {type(r).__name__}")
        rows.append(", ".join(_entry_text(e) for e in r))
    return "\n".join(rows)


def hurwitz(
    a: MatrixLike,
    *,
    algorithm: str = "auto",
    max_terms: float = 1_000_000,
    homogeneity: Optional[Tuple[str, Mapping[str, int], int]] = None,
) -> Analysis:
    """The characteristic polynomial, Hurwitz minors and Liu's Hopf conditions of the square
    matrix ``a``, exactly: what ``hopf hurwitz FILE`` computes.

    ``a`` is a ``sympy.Matrix`` (entries polynomials with rational coefficients), a list of
    lists of strings (or numbers), or the path of a matrix file (one row per line, entries
    separated by commas). ``algorithm`` is ``"auto"``, ``"modular"`` or ``"bareiss"``;
    ``max_terms`` caps the terms of any coefficient or minor (checked before expanding).
    ``homogeneity=(eliminated, weights, lambda_weight)``: integer weights of the variables and
    of lambda under which ``lambda I - A`` is homogeneous (the panel's are
    ``("pi", {"pi": 1, "p1": 4, "p2": 2, "R_T": 2}, 2)``); ``eliminated`` is set to 1 during the
    derivation and restored after, which makes it lighter (``hopf_derive::Homogeneity``; an
    input that is not homogeneous under them is an :class:`hopf.InputError`).

    Raises :class:`hopf.InputError` (bad input: the CLI's one-line message) or
    :class:`hopf.NoResultError`. The GIL is released while it runs; Ctrl-C interrupts it.

    >>> import hopf
    >>> h = hopf.hurwitz([["0", "1"], ["-k", "mu"]])
    >>> h.coefficients
    [1, -mu, k]
    >>> h.hopf.zero, h.hopf.omega_squared
    (-mu, k)
    """
    if isinstance(a, (str, os.PathLike)):
        name, text = read_input(a, "matrix file")
    else:
        name, text = IN_MEMORY, matrix_text(a)
    weights = None
    if homogeneity is not None:
        eliminated, by_name, lam = homogeneity
        weights = (str(eliminated), [(str(k), int(v)) for k, v in by_name.items()], int(lam))
    return Analysis(_native.hurwitz_text(text, name, algorithm, float(max_terms), weights))
