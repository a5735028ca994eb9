"""Progress of long calls: a callable ``progress(done, total)`` as given, ``True`` for a tqdm
bar (when tqdm is installed), or nothing."""

from __future__ import annotations

from contextlib import contextmanager
from typing import Callable, Iterator, Optional, Union

#: What ``progress=`` takes.
Progress = Union[None, bool, Callable[[int, int], object]]


@contextmanager
def reporter(progress: Progress, what: str) -> Iterator[Optional[Callable[[int, int], object]]]:
    """The callable to hand to the native call for ``progress``; a tqdm bar is closed after."""
    if progress is None or progress is False:
        yield None
        return
    if callable(progress):
        yield progress
        return
    try:
        from tqdm.auto import tqdm
    except ImportError as e:
        raise ImportError("progress=True needs tqdm: pip install tqdm (or pass a callable)") from e
    bar = tqdm(desc=what, unit="item")

    def update(done: int, total: int) -> None:
        bar.total = total
        bar.n = done
        bar.refresh()

    try:
        yield update
    finally:
        bar.close()
