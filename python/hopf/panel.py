"""``hopf.panel``: the heated panel of Cao & Yao (2019) in supersonic flow, as the CLI's
``derive``, ``flutter``, ``lco`` and ``regions`` commands compute it.

* :func:`derive` -- the exact characteristic polynomial, Hurwitz minors and Liu's conditions
  of the N-mode panel (``hopf derive --modes N``), an :class:`hopf.Analysis`.
* :func:`flutter` -- the flutter point ``p1_cr``, ``omega``, ``p1_div`` over arrays of ``p2``
  and ``R_T`` (``hopf flutter --p2 .. --rt ..``); :func:`flutter_point` one point with ``l1``
  and the buckled branch; :func:`flutter_config` a physical panel from a TOML file.
* :func:`lco` -- limit cycles over a range of ``p1`` (``hopf lco``).
* :func:`regions` -- the stability chart in the ``(p1, R_T)`` plane (``hopf regions``),
  whole or a shard, and :func:`merge_regions` for the shards.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._analysis import Analysis
from ._errors import read_input
from ._progress import Progress, reporter
from ._tables import columns, frame

#: An axis ``(lo, hi, count)``.
Axis = Tuple[float, float, int]


def derive(modes: int, *, algorithm: str = "auto") -> Analysis:
    """The exact analysis of the ``modes``-mode panel (``hopf derive --modes N``): variables
    ``p1, p2, R_T``. Releases the GIL; Ctrl-C interrupts."""
    return Analysis(_native.panel_derive(int(modes), algorithm))


@dataclass(frozen=True)
class FlutterGrid:
    """The flutter points of every ``(p2[i], R_T[j])``: arrays of shape ``(len(p2), len(rt))``.
    ``l1`` is Kuznetsov's first Lyapunov coefficient at the flutter point (negative:
    supercritical). ``p1_div`` is NaN where the flat panel is stable from ``p1 = 0``; every value is NaN where
    ``status`` is ``"no-flutter"`` (``"flutter"`` or ``"window"`` elsewhere, as the CLI's
    CSV)."""

    p2: np.ndarray
    r_t: np.ndarray
    p1_cr: np.ndarray
    omega: np.ndarray
    p1_div: np.ndarray
    l1: np.ndarray
    status: np.ndarray


def _values(v: Any) -> List[float]:
    return [float(x) for x in np.atleast_1d(np.asarray(v, dtype=np.float64)).ravel()]


def flutter(
    modes: int,
    p2: Any,
    rt: Any,
    *,
    method: str = "hurwitz",
    progress: Progress = None,
) -> FlutterGrid:
    """The flutter point at every pair of the values ``p2`` and ``rt`` (numbers or 1-D
    arrays), by ``method`` (``"hurwitz"``, ``"closed-form"``, ``"eigen"``, ``"eigen-brent"``,
    ``"bialternate"``): the grid of ``hopf flutter --p2 .. --rt ..``. Releases the GIL; Ctrl-C
    interrupts; ``progress`` is a callable ``(done, total)`` or True for tqdm."""
    p2s, rts = _values(p2), _values(rt)
    with reporter(progress, "flutter") as report:
        text, l1 = _native.panel_flutter(int(modes), p2s, rts, method, False, report)
    table = columns(text)
    shape = (len(p2s), len(rts))
    table["l1"] = np.array([np.nan if v is None else v for v in l1], dtype=np.float64)
    grid = {k: v.reshape(shape) for k, v in table.items()}
    return FlutterGrid(
        p2=grid["p2"],
        r_t=grid["R_T"],
        p1_cr=grid["p1_cr"],
        omega=grid["omega"],
        p1_div=grid["p1_div"],
        l1=grid["l1"],
        status=grid["status"],
    )


def flutter_point(modes: int, p2: float, rt: float, *, method: str = "hurwitz") -> Dict[str, Any]:
    """One point with its first Lyapunov coefficient ``l1``, kind and the buckled branch: the
    dict of ``hopf flutter --p2 P --rt R --format json``."""
    text, _ = _native.panel_flutter(int(modes), [float(p2)], [float(rt)], method, True, None)
    return json.loads(text)


def flutter_config(path: Union[str, "os.PathLike[str]"], *, method: str = "hurwitz", matched: bool = False) -> Dict[str, Any]:
    """The flutter speed of the physical panel configured in the TOML file ``path``: the dict
    of ``hopf flutter --config FILE --format json`` (``matched`` solves for the Mach number)."""
    name, text = read_input(path, "configuration file")
    return json.loads(_native.panel_config_flutter(text, name, method, bool(matched)))


@dataclass(frozen=True)
class LcoResult:
    """Limit cycles over ``p1``: ``report`` the dict of ``hopf lco --format json``, ``table``
    its CSV's columns (numpy arrays, or a pandas DataFrame)."""

    report: Dict[str, Any]
    table: Any


def lco(
    modes: int,
    p2: float,
    rt: float,
    p1: Union[Axis, Sequence[float], np.ndarray],
    *,
    max_steps: int = _native.LCO_MAX_STEPS,
    as_pandas: Optional[bool] = None,
    progress: Progress = None,
) -> LcoResult:
    """Limit cycles of the nonlinear panel at each ``p1`` (``hopf lco``): ``p1`` is an array of
    values or an axis ``(lo, hi, count)``. Releases the GIL; Ctrl-C interrupts."""
    if isinstance(p1, tuple) and len(p1) == 3 and isinstance(p1[2], int):
        p1 = np.linspace(p1[0], p1[1], p1[2])
    with reporter(progress, "lco") as report:
        text, csv_text = _native.panel_lco(int(modes), float(p2), float(rt), _values(p1), int(max_steps), report)
    return LcoResult(report=json.loads(text), table=frame(csv_text, as_pandas))


@dataclass(frozen=True)
class RegionsPart:
    """A chart or a shard of one: ``files`` are what ``hopf regions`` writes (name, text);
    ``table`` the rows computed (numpy columns or a DataFrame)."""

    files: List[Tuple[str, str]]
    table: Any


def regions(
    modes: int,
    p2: float,
    p1: Axis,
    rt: Axis,
    *,
    shard: Tuple[int, int] = (1, 1),
    as_pandas: Optional[bool] = None,
    progress: Progress = None,
) -> RegionsPart:
    """The stability chart over ``p1`` x ``R_T`` (axes ``(lo, hi, count)``) at ``p2``: every
    cell's class from simulation against the exact criterion, as ``hopf regions``. With
    ``shard=(i, n)`` only rows ``i, i+n, ..``; :func:`merge_regions` joins the parts. Releases
    the GIL; Ctrl-C interrupts."""
    with reporter(progress, "regions") as report:
        files, csv_text = _native.panel_regions(int(modes), float(p2), tuple(p1), tuple(rt), tuple(shard), report)
    return RegionsPart(files=files, table=frame(csv_text, as_pandas))


def merge_regions(parts: Sequence[RegionsPart], *, as_pandas: Optional[bool] = None) -> RegionsPart:
    """The chart of the shards ``parts`` (every shard once, of one chart), merged and checked
    as ``hopf regions --merge`` does: its ``regions.csv`` and table."""
    with tempfile.TemporaryDirectory() as d:
        for part in parts:
            for name, text in part.files:
                with open(os.path.join(d, name), "w", encoding="utf-8") as f:
                    f.write(text)
        text, _ = _native.panel_regions_merge(d)
    return RegionsPart(files=[("regions.csv", text)], table=frame(text, as_pandas))


__all__ = ["derive", "flutter", "flutter_point", "flutter_config", "lco", "regions", "merge_regions", "FlutterGrid", "LcoResult", "RegionsPart"]
