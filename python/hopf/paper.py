"""``hopf.paper``: the reproduction of Cao & Yao (2019), as ``hopf paper --format json``."""

from __future__ import annotations

import json
from typing import Any, Dict, List

from . import _native


def report() -> List[Dict[str, Any]]:
    """Every check of the paper's equations and numbers: one dict per check, with the keys of
    ``hopf paper --format json``'s ``checks`` (the paper's value, ours, the relative difference
    and the verdict). Raises :class:`hopf.NoResultError` when a difference is unexplained."""
    document = json.loads(_native.paper_report())
    return list(document["checks"])


__all__ = ["report"]
