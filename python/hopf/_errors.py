"""The package's two exceptions (defined by the native module, so Rust raises them), and the
one way input files are read (an unreadable file is an :class:`InputError`)."""

import os
from typing import Tuple, Union

from ._native import InputError, NoResultError


def read_input(path: Union[str, "os.PathLike[str]"], what: str) -> Tuple[str, str]:
    """The name of ``path`` as messages show it, and its text (UTF-8); ``what`` says what the
    file is (``"matrix file"``)."""
    name = os.fspath(path)
    try:
        with open(name, encoding="utf-8") as f:
            return name, f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{name}: cannot read the {what}: {e}") from None


__all__ = ["InputError", "NoResultError", "read_input"]
