"""The CLI's CSV tables as numpy columns (numbers where a column parses as numbers, empty
cells NaN; text otherwise), or a pandas DataFrame when pandas is installed and asked for."""

from __future__ import annotations

import csv
import io
from typing import Any, Dict

import numpy as np


def _column(values: list) -> np.ndarray:
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=object)


def columns(text: str) -> Dict[str, np.ndarray]:
    """``{header: column}`` of the CSV ``text`` (RFC 4180, a header row)."""
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    return {name: _column([r[k] for r in body]) for k, name in enumerate(header)}


def frame(text: str, as_pandas: Any) -> Any:
    """The table as columns, or a pandas DataFrame: ``as_pandas`` True (needs pandas), False,
    or None (a DataFrame when pandas is installed)."""
    table = columns(text)
    if as_pandas is False:
        return table
    try:
        import pandas
    except ImportError:
        if as_pandas:
            raise ImportError("as_pandas=True needs pandas: pip install pandas") from None
        return table
    return pandas.DataFrame(table)
