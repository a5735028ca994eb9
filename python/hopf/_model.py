"""``hopf.Model``: a user's ODE model ``x' = f(x, p)``, as ``hopf model FILE`` reads and
analyses it, read from a TOML or XPPAUT file or made from SymPy."""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._analysis import Analysis
from ._errors import InputError, read_input
from ._progress import Progress, reporter

#: An axis of a map: ``(parameter, lo, hi, count)``.
MapAxis = Tuple[str, float, float, int]

#: The unstable-root count of a point whose count is not decided (``status`` says why).
UNDECIDED = -1

#: The status codes of a map, in code order (the CLI's CSV words).
STATUS_NAMES: Tuple[str, ...] = ("stable", "unstable", "hopf", "fold", "degenerate", "no_equilibrium", "overflow")


@dataclass(frozen=True)
class HopfPoint:
    """A Hopf point along one parameter (``hopf model FILE --hopf NAME``): the parameter's
    ``value``, the frequency ``omega``, the crossing speed ``alpha = d Re(lambda)/d value``,
    Kuznetsov's first Lyapunov coefficient ``l1`` and ``kind`` (``"supercritical"``,
    ``"subcritical"``, ``"degenerate"``), the ``equilibrium`` there (state: value), ``c1``
    (complex), and the rest of the CLI's JSON in ``details``."""

    parameter: str
    value: float
    omega: float
    alpha: float
    l1: float
    kind: str
    equilibrium: Dict[str, float]
    c1: complex
    details: Dict[str, Any] = field(repr=False, default_factory=dict)


def _number(v: Any) -> float:
    return float("nan") if v is None else float(v)


def _hopf_point(p: Dict[str, Any]) -> HopfPoint:
    return HopfPoint(
        parameter=p["parameter"],
        value=_number(p["value"]),
        omega=_number(p["omega"]),
        alpha=_number(p["alpha"]),
        l1=_number(p["l1"]),
        kind=p["kind"],
        equilibrium={k: _number(v) for k, v in p["equilibrium"].items()},
        c1=complex(_number(p["c1"][0]), _number(p["c1"][1])),
        details=p,
    )


class StabilityMap:
    """A two-parameter map: ``x``, ``y`` (the axes' values), ``unstable`` (int16, shape
    ``(len(y), len(x))``: roots with positive real part, :data:`UNDECIDED` where the signs do
    not decide), ``status`` (uint8 codes into :data:`STATUS_NAMES`), ``rows`` (the row indices
    computed: all, or a shard's), ``files`` (what the CLI writes: a shard's table and record, or
    ``map.csv`` and ``map.svg``). Rows not computed (another shard's) hold :data:`UNDECIDED` and
    the code ``255``."""

    def __init__(self, native: Dict[str, Any]):
        (self.x_name, x_lo, x_hi, nx), (self.y_name, y_lo, y_hi, ny) = native["x"], native["y"]
        self.x = np.linspace(x_lo, x_hi, nx)
        self.y = np.linspace(y_lo, y_hi, ny)
        self.unstable = np.full((ny, nx), UNDECIDED, dtype=np.int16)
        self.status = np.full((ny, nx), 255, dtype=np.uint8)
        self.rows: List[int] = []
        for j, counts, codes in native["rows"]:
            self.unstable[j] = counts
            self.status[j] = np.frombuffer(codes, dtype=np.uint8)
            self.rows.append(j)
        self.files: List[Tuple[str, str]] = list(native["files"])
        self.shards: int = native.get("shards", 1)

    def __repr__(self) -> str:
        return f"<hopf.StabilityMap {self.x_name} x {self.y_name}: {len(self.x)} x {len(self.y)}, {len(self.rows)} rows>"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, StabilityMap):
            return NotImplemented
        return (
            (self.x_name, self.y_name) == (other.x_name, other.y_name)
            and np.array_equal(self.x, other.x)
            and np.array_equal(self.y, other.y)
            and np.array_equal(self.unstable, other.unstable)
            and np.array_equal(self.status, other.status)
        )

    def status_names(self) -> np.ndarray:
        """The status words of every point (``""`` for a row not computed)."""
        names = np.array(STATUS_NAMES + ("",) * (256 - len(STATUS_NAMES)), dtype=object)
        return names[self.status]

    def plot(self, ax: Any = None) -> Any:
        """Draws the unstable-root counts (undecided points blank) with matplotlib; returns the
        axes."""
        try:
            import matplotlib.pyplot as plt
        except ImportError as e:
            raise ImportError("plot() needs matplotlib: pip install matplotlib") from e
        if ax is None:
            _, ax = plt.subplots()
        counts = np.ma.masked_less(self.unstable, 0)
        mesh = ax.pcolormesh(self.x, self.y, counts, shading="nearest", cmap="viridis")
        ax.figure.colorbar(mesh, ax=ax, label="unstable roots")
        ax.set_xlabel(self.x_name)
        ax.set_ylabel(self.y_name)
        return ax


def _assignments(values: Optional[Mapping[str, float]]) -> List[str]:
    return [f"{k}={float(v)!r}" for k, v in (values or {}).items()]


def _axis_text(axis: Any, which: str) -> str:
    if isinstance(axis, str):
        return axis
    try:
        name, lo, hi, n = axis
    except (TypeError, ValueError):
        raise InputError(f"{which} = {axis!r} is not allowed: give (name, lo, hi, count)") from None
    return f"{name}={float(lo)!r}:{float(hi)!r}:{int(n)}"


def _toml_string(s: Any) -> str:
    return json.dumps(str(s))


class Model:
    """A user's ODE model, checked as ``hopf model`` checks it (names, equations and, for an
    exact equilibrium, the equilibrium itself modulo the ``roots`` relations).

    Make one with :meth:`from_file` (TOML, or XPPAUT ``.ode``), :meth:`from_toml` or
    :meth:`from_sympy`."""

    def __init__(self, native: Any):
        self._native = native
        self.name, states, parameters, values = native.describe()
        self.states: Tuple[str, ...] = tuple(states)
        self.parameters: Tuple[str, ...] = tuple(parameters)
        self.values: Dict[str, float] = dict(values)

    def __repr__(self) -> str:
        return f"<hopf.Model {self.name!r}: states {', '.join(self.states)}; parameters {', '.join(self.parameters)}>"

    @classmethod
    def from_file(cls, path: Union[str, "os.PathLike[str]"]) -> "Model":
        """The model file ``path``: XPPAUT for ``.ode``, TOML otherwise (as the CLI)."""
        name, text = read_input(path, "model file")
        return cls(_native.NativeModel.read(text, name))

    @classmethod
    def from_toml(cls, text: str, name: str = "<model>") -> "Model":
        """A model from the text of a TOML model file."""
        return cls(_native.NativeModel.read(text, name, "toml"))

    @classmethod
    def from_sympy(
        cls,
        states: Sequence[Any],
        parameters: Sequence[Any],
        equations: Sequence[Any],
        equilibrium: Optional[Sequence[Any]] = None,
        roots: Optional[Mapping[Any, Any]] = None,
        values: Optional[Mapping[Any, float]] = None,
        name: str = "model",
    ) -> "Model":
        """A model from SymPy: ``states`` and ``parameters`` (symbols or names), one
        right-hand side per state (``x_i' = equations[i]``, rational functions), the exact
        ``equilibrium`` (one expression per state), ``roots`` (``{s: square}`` for
        ``s = sqrt(square)`` used in the equilibrium) and default ``values`` of parameters.
        It is written as a TOML model file and read as ``hopf model`` reads one."""
        if len(equations) != len(states):
            raise InputError(f"{len(states)} states need {len(states)} equations, not {len(equations)}")
        lines = [
            "[model]",
            f"name = {_toml_string(name)}",
            f"states = [{', '.join(_toml_string(s) for s in states)}]",
            f"parameters = [{', '.join(_toml_string(p) for p in parameters)}]",
            "[equations]",
        ]
        lines += [f"{_toml_string(s)} = {_toml_string(e)}" for s, e in zip(states, equations)]
        if roots:
            lines.append("[roots]")
            lines += [f"{_toml_string(s)} = {_toml_string(q)}" for s, q in roots.items()]
        if equilibrium is not None:
            if len(equilibrium) != len(states):
                raise InputError(f"the equilibrium gives {len(equilibrium)} values for {len(states)} states")
            lines.append("[equilibrium]")
            lines += [f"{_toml_string(s)} = {_toml_string(e)}" for s, e in zip(states, equilibrium)]
        if values:
            lines.append("[values]")
            lines += [f"{_toml_string(p)} = {float(v)!r}" for p, v in values.items()]
        return cls.from_toml("\n".join(lines) + "\n", name=f"<{name}>")

    def analysis(self, *, max_terms: float = 1_000_000) -> Analysis:
        """The exact analysis at the equilibrium (``hopf model FILE``): the characteristic
        polynomial, Hurwitz minors and Liu's conditions of ``D J`` (``J`` with its denominators
        cleared); ``str()`` is the CLI's report. A numeric equilibrium (XPPAUT) raises
        :class:`hopf.InputError` with the CLI's numeric report."""
        native = self._native.analysis(float(max_terms))
        if "charpoly" not in native:
            raise InputError(f"{self.name}: the equilibrium is numeric; the exact analysis needs an equilibrium in closed form.\n{native['text']}")
        return Analysis(native)

    def hopf_points(
        self,
        param: str,
        values: Optional[Mapping[str, float]] = None,
        range: Optional[Tuple[float, float]] = None,
        *,
        simulate: bool = False,
        max_terms: float = 1_000_000,
    ) -> List[HopfPoint]:
        """Every Hopf point along ``param`` in ``range`` (the CLI's default range without one),
        the other parameters at ``values`` (over the model's ``[values]``):
        ``hopf model FILE --hopf NAME``. Raises :class:`hopf.NoResultError` when there is
        none."""
        lo_hi = None if range is None else (float(range[0]), float(range[1]))
        text = self._native.hopf_points(param, _assignments(values), lo_hi, bool(simulate), float(max_terms))
        return [_hopf_point(p) for p in json.loads(text)["points"]]

    def map(
        self,
        x: Union[MapAxis, str],
        y: Union[MapAxis, str],
        values: Optional[Mapping[str, float]] = None,
        *,
        shard: Tuple[int, int] = (1, 1),
        max_terms: float = 1_000_000,
        progress: Progress = None,
    ) -> StabilityMap:
        """The stability map over ``x`` and ``y`` (``(name, lo, hi, count)`` each) from
        Routh's signs on the compiled minors, as ``hopf model FILE --map X --map Y``; with
        ``shard=(i, n)`` only its rows ``i, i+n, ..`` (merge the parts with
        :func:`hopf.merge`). Releases the GIL; Ctrl-C interrupts."""
        with reporter(progress, "map") as report:
            native = self._native.map(
                _axis_text(x, "x"), _axis_text(y, "y"), _assignments(values), float(max_terms), tuple(shard), report
            )
        return StabilityMap(native)

    def codegen(self, lang: str = "python", what: str = "all") -> str:
        """The coefficients, minors and Liu's ``omega^2`` as code (``hopf codegen --model``):
        ``lang`` ``"rust"``, ``"c"``, ``"python"``, ``"julia"`` or ``"latex"``; ``what``
        ``"charpoly"``, ``"hurwitz"`` or ``"all"``."""
        return self._native.codegen(lang, what)


def merge(model: Model, parts: Sequence[StabilityMap]) -> StabilityMap:
    """The map of the shards ``parts`` of one map of ``model`` (each computed with
    ``shard=(i, n)``, anywhere), checked and merged as ``hopf model FILE --merge`` does."""
    with tempfile.TemporaryDirectory() as d:
        for part in parts:
            for name, text in part.files:
                with open(os.path.join(d, name), "w", encoding="utf-8") as f:
                    f.write(text)
        return StabilityMap(_native.merge_map_files(model._native, d))
