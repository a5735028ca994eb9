"""Shared fixtures: the repository, and the ``hopf`` CLI binary that the package is compared
against (built with cargo when missing; ``HOPF_BIN`` names another)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any, List

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _build_cli() -> Path:
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.fail("the tests compare against the hopf CLI: set HOPF_BIN or put cargo on PATH")
    subprocess.run([cargo, "build", "--quiet", "--bin", "hopf"], cwd=ROOT, check=True, stdin=subprocess.DEVNULL)
    return ROOT / "target" / "debug" / "hopf"


@pytest.fixture(scope="session")
def cli_path() -> Path:
    """The CLI: ``HOPF_BIN``, else ``target/debug/hopf`` brought up to date by cargo."""
    given = os.environ.get("HOPF_BIN")
    return Path(given) if given else _build_cli()


class Cli:
    """Runs the CLI from the repository's root."""

    def __init__(self, path: Path):
        self.path = path

    def run(self, *args: Any, check: bool = True) -> subprocess.CompletedProcess:
        done = subprocess.run(
            [str(self.path), *map(str, args)],
            cwd=ROOT,
            capture_output=True,
            text=True,
            stdin=subprocess.DEVNULL,
            env={**os.environ, "RAYON_NUM_THREADS": "2"},
        )
        if check and done.returncode != 0:
            raise AssertionError(f"hopf {' '.join(map(str, args))} failed: {done.stderr}")
        return done

    def stdout(self, *args: Any) -> str:
        return self.run(*args).stdout

    def json(self, *args: Any) -> Any:
        return json.loads(self.stdout(*args))

    def error(self, *args: Any) -> List[str]:
        """The exit code and the stderr line of a failing run."""
        done = self.run(*args, check=False)
        assert done.returncode != 0, f"hopf {args} succeeded"
        return [str(done.returncode), done.stderr.strip().removeprefix("error: ")]


@pytest.fixture(scope="session")
def cli(cli_path: Path) -> Cli:
    return Cli(cli_path)


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT
