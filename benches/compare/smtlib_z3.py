#!/usr/bin/env python3
"""Give hopf's SMT-LIB formulas (`--format smtlib`) to z3 and print each verdict and time:
does a Hopf point exist with the named parameters positive? (as the reaction-network
literature asks, there with REDLOG).

Installs nothing: first `pip install z3-solver` (in a virtual environment) and
`cargo build --release`. Then:  python3 benches/compare/smtlib_z3.py
Each case states the verdict a closed form predicts; a differing verdict is reported and makes
the exit code 1."""

import argparse
import subprocess
import sys
import time

try:
    import z3
except ImportError:
    sys.exit("z3 is missing: pip install z3-solver (in a virtual environment)")

# (label, hopf arguments, expected verdict, why)
CASES = [
    ("brusselator a,b > 0",
     ["model", "examples/models/brusselator.toml", "--format", "smtlib", "--positive", "a,b"],
     "sat", "b = 1 + a^2 (Strogatz 8.3)"),
    ("selkov a,b > 0",
     ["model", "examples/models/selkov.toml", "--format", "smtlib", "--positive", "a,b"],
     "sat", "Strogatz 7.3: a Hopf curve in the positive quadrant"),
    ("cubic a,b,c > 0",
     ["hurwitz", "--poly", "lambda^3 + a*lambda^2 + b*lambda + c", "--format", "smtlib",
      "--positive", "all"],
     "sat", "a b = c, e.g. a = b = c = 1"),
    ("no Hopf point",
     ["hurwitz", "--poly", "lambda^2 + (a^2 + 1)*lambda + b", "--format", "smtlib"],
     "unsat", "Delta_1 = a^2 + 1 > 0"),
    ("2-mode panel (pi, p1, p2, R_T free)",
     ["derive", "--modes", "2", "--format", "smtlib"],
     "sat", "the flat panel flutters (the paper's Fig. 2)"),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hopf", default="target/release/hopf", help="the hopf binary")
    args = parser.parse_args()
    failed = 0
    print(f"{'case':<42} {'verdict':<8} {'expected':<8} {'z3 s':>8}")
    for label, hopf_args, expected, why in CASES:
        formula = subprocess.run([args.hopf, *hopf_args], check=True, capture_output=True,
                                 text=True).stdout
        solver = z3.Solver()
        solver.from_string(formula)
        started = time.perf_counter()
        verdict = str(solver.check())
        took = time.perf_counter() - started
        mark = "" if verdict == expected else f"  <- differs ({why})"
        failed += verdict != expected
        print(f"{label:<42} {verdict:<8} {expected:<8} {took:>8.3f}{mark}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
