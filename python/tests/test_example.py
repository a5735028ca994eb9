"""examples/python/brusselator.py runs and finds the Brusselator's Hopf point b = 1 + a^2
(Strogatz, Nonlinear Dynamics and Chaos, example 8.3.2)."""

from __future__ import annotations

import subprocess
import sys


def test_the_brusselator_example_runs(root, tmp_path):
    done = subprocess.run(
        [sys.executable, str(root / "examples" / "python" / "brusselator.py")],
        cwd=tmp_path, capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=120,
        env={"MPLBACKEND": "Agg", "PATH": ""},
    )
    assert done.returncode == 0, done.stderr
    assert "solved for b: [a**2 + 1]" in done.stdout
    assert "a = 2.0: b = 5, omega = 2" in done.stdout
    assert "def hurwitz_delta1(a, b):" in done.stdout
