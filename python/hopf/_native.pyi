"""Type stubs of the native module ``hopf._native`` (the Rust half; use the ``hopf`` API)."""

from typing import Any, Callable, Dict, List, Optional, Tuple

VERSION: str
LCO_MAX_STEPS: int

class InputError(ValueError):
    """The input is invalid (the CLI's exit code 2)."""

class NoResultError(RuntimeError):
    """The input is valid but the result does not exist (the CLI's exit code 1)."""

_Progress = Optional[Callable[[int, int], object]]
_Files = List[Tuple[str, str]]

def hurwitz_text(
    text: str,
    name: str,
    algorithm_name: str = "auto",
    max_terms: float = 1e6,
    homogeneity: Optional[Tuple[str, List[Tuple[str, int]], int]] = None,
) -> Dict[str, Any]: ...
def compile_tape(exprs: List[str], args: List[str]) -> Tape: ...

class Tape:
    @property
    def inputs(self) -> int: ...
    @property
    def outputs(self) -> int: ...
    def evaluate(self, inputs: bytes, points: int) -> bytes: ...

class NativeModel:
    @staticmethod
    def read(text: str, name: str, format: Optional[str] = None) -> NativeModel: ...
    def describe(self) -> Tuple[str, List[str], List[str], List[Tuple[str, float]]]: ...
    def analysis(self, max_terms: float) -> Dict[str, Any]: ...
    def hopf_points(
        self, parameter: str, assignments: List[str], range: Optional[Tuple[float, float]], simulate: bool, max_terms: float
    ) -> str: ...
    def map(
        self, x: str, y: str, assignments: List[str], max_terms: float, shard: Tuple[int, int], progress: _Progress = None
    ) -> Dict[str, Any]: ...
    def codegen(self, lang: str, what: str) -> str: ...

def merge_map_files(model: NativeModel, dir: str) -> Dict[str, Any]: ...
def panel_derive(modes: int, algorithm_name: str) -> Dict[str, Any]: ...
def panel_flutter(
    modes: int, p2: List[float], r_t: List[float], method_name: str, point: bool, progress: _Progress = None
) -> Tuple[str, List[Optional[float]]]: ...
def panel_lco(
    modes: int, p2: float, r_t: float, p1s: List[float], max_steps: int, progress: _Progress = None
) -> Tuple[str, str]: ...
def panel_regions(
    modes: int,
    p2: float,
    p1: Tuple[float, float, int],
    r_t: Tuple[float, float, int],
    shard: Tuple[int, int],
    progress: _Progress = None,
) -> Tuple[_Files, str]: ...
def panel_regions_merge(dir: str) -> Tuple[str, int]: ...
def panel_config_flutter(text: str, name: str, method_name: str, matched: bool) -> str: ...
def paper_report() -> str: ...
