"""The CLI's SMT-LIB formulas (`--format smtlib`) decided by z3 (`pip install z3-solver`; the
CI's venv has it): a Hopf point with positive parameters exists for the Brusselator (b = 1 + a^2,
Strogatz 8.3) and for the cubic `lambda^3 + a lambda^2 + b lambda + c` (a b = c), and for no
values of a model whose Delta_1 = c^2 + 1 never vanishes."""

import pytest

z3 = pytest.importorskip("z3")


def verdict(cli, *args):
    solver = z3.Solver()
    solver.from_string(cli.stdout(*args, "--format", "smtlib"))
    return str(solver.check())


def test_brusselator_has_a_hopf_point_with_a_and_b_positive(cli):
    assert verdict(cli, "model", "examples/models/brusselator.toml", "--positive", "a,b") == "sat"


def test_a_model_with_no_hopf_point_is_unsatisfiable(cli):
    args = ("model", "tests/data/models/always-damped.toml", "--positive", "k,c")
    assert verdict(cli, *args) == "unsat"


def test_the_cubic_has_a_hopf_point_with_every_coefficient_positive(cli):
    args = ("hurwitz", "--poly", "lambda^3 + a*lambda^2 + b*lambda + c", "--positive", "all")
    assert verdict(cli, *args) == "sat"


def test_the_stability_formula_of_the_brusselator_is_satisfiable_too(cli):
    text = cli.stdout("model", "examples/models/brusselator.toml", "--format", "smtlib")
    solver = z3.Solver()
    solver.from_string(text.replace("(assert hopf)", "(assert stable)"))
    assert str(solver.check()) == "sat"
