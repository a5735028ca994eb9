"""The package's two exceptions (defined by the native module, so Rust raises them)."""

from ._native import InputError, NoResultError

__all__ = ["InputError", "NoResultError"]
