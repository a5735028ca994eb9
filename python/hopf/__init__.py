"""hopf -- exact Hopf-bifurcation conditions for SymPy and numpy users.

A square matrix over Q[parameters] goes in; out come its characteristic polynomial, every
Hurwitz minor and Liu's Hopf conditions, exactly; compiled evaluators then find Hopf points and
stability maps without eigenvalue sweeps. Every function makes the same library call as the
matching ``hopf`` command and raises its one-line message as an exception.

Exact analysis
    hurwitz(A)            a sympy.Matrix, a list of lists of strings, or a matrix file ->
                          Analysis: .coefficients, .charpoly, .minors, .hopf (zero, positive,
                          omega_squared), .variables, .expression(name), .terms(), .as_flint();
                          shown typeset in notebooks (_repr_latex_, _repr_markdown_); str() is
                          the CLI's report. homogeneity=(eliminated, weights, lambda_weight)
                          derives under weighted homogeneity (checked).

Models  (``hopf model``)
    Model.from_file(path) TOML or XPPAUT .ode;  Model.from_sympy(states, parameters,
                          equations, equilibrium, roots, values)
    model.analysis()      the exact analysis at the equilibrium (an Analysis)
    model.hopf_points(p, values=..., range=...)   [HopfPoint(value, omega, alpha, l1, kind,
                          equilibrium, c1)]
    model.map(x=(name, lo, hi, n), y=(...), values=..., shard=(i, n))   StabilityMap: numpy
                          x, y, unstable (UNDECIDED = -1 where undecided), status (codes into
                          STATUS_NAMES), .plot(ax=None)
    merge(model, parts)   the shards of a map merged and checked, as ``--merge``
    model.codegen(lang)   the formulas as Rust, C, Python, Julia or LaTeX

The heated panel  (hopf.panel)
    derive(modes), flutter(modes, p2, rt, method=...) -> arrays of p1_cr, omega, p1_div, l1,
    flutter_point, flutter_config(path) (a physical panel from TOML),
    lco(...), regions(...), merge_regions(parts)

The paper  (hopf.paper)
    report()              every check of Cao & Yao (2019) as a list of dicts

Evaluation
    lambdify(args, exprs) polynomials compiled to hopf's tape, evaluated over numpy arrays
                          without the GIL, on every core

Behaviour
    Errors: InputError (a ValueError; the CLI's exit code 2) and NoResultError (exit code 1).
    Long calls release the GIL and stop on Ctrl-C (KeyboardInterrupt); ``progress=`` takes a
    callable (done, total) or True for a tqdm bar. Distributed runs: compute shards anywhere
    (e.g. Dask), then merge them (docs/guide/python.md has the recipe).
"""

from ._analysis import LAMBDA, Analysis, HopfConditions
from ._errors import InputError, NoResultError
from ._hurwitz import hurwitz
from ._lambdify import CompiledFunction, lambdify
from ._model import STATUS_NAMES, UNDECIDED, HopfPoint, Model, StabilityMap, merge
from . import panel, paper
from ._native import VERSION as __version__

__all__ = [
    "Analysis",
    "CompiledFunction",
    "HopfConditions",
    "HopfPoint",
    "InputError",
    "LAMBDA",
    "Model",
    "NoResultError",
    "STATUS_NAMES",
    "StabilityMap",
    "UNDECIDED",
    "hurwitz",
    "lambdify",
    "merge",
    "panel",
    "paper",
]
