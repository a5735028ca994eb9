"""``hopf.hurwitz`` against the CLI's ``hopf hurwitz --format json`` for the same matrix, against
SymPy's own characteristic polynomial and Hurwitz determinants on random matrices, and on every
error path (the CLI's message where the CLI has the same input)."""

from __future__ import annotations

import random
import re

import pytest
import sympy

import hopf

LAM = sympy.Symbol("lambda")


def sympy_hurwitz(a: sympy.Matrix):
    """SymPy's route, independent of hopf: ``det(lambda I - A)`` by ``Matrix.charpoly`` and the
    leading minors of the Hurwitz matrix ``h_ij = a_(2j - i)`` (1-based)."""
    coeffs = a.charpoly(LAM).all_coeffs()
    n = len(coeffs) - 1
    coeff = lambda k: coeffs[k] if 0 <= k <= n else 0  # noqa: E731
    h = sympy.Matrix(n, n, lambda i, j: coeff(2 * (j + 1) - (i + 1)))
    minors = [h[:k, :k].det(method="berkowitz") for k in range(1, n + 1)]
    return coeffs, minors


def random_matrix(rng: random.Random, n: int) -> sympy.Matrix:
    x, y, z = sympy.symbols("x y z")
    atoms = [0, 1, -2, sympy.Rational(1, 3), x, y, z, x * y, 2 * z - 1, x**2]
    return sympy.Matrix(n, n, lambda i, j: rng.choice(atoms) * rng.choice([1, -1, 3]))


def same(a, b) -> bool:
    return sympy.expand(a - b) == 0


@pytest.mark.parametrize("seed", range(6))
def test_random_matrices_match_sympy(seed):
    rng = random.Random(seed)
    a = random_matrix(rng, 3 + seed % 2)
    h = hopf.hurwitz(a)
    coeffs, minors = sympy_hurwitz(a)
    assert len(h.coefficients) == len(coeffs)
    assert all(same(p, q) for p, q in zip(h.coefficients, coeffs))
    assert all(same(p, q) for p, q in zip(h.minors, minors))
    assert same(h.charpoly, a.charpoly(LAM).as_expr())
    n = len(coeffs) - 1
    # Liu: Delta_(n-1) = 0, a_n and Delta_1 .. Delta_(n-2) positive, omega^2 = a_n D_(n-3)/D_(n-2).
    assert same(h.hopf.zero, minors[n - 2])
    assert set(h.hopf.positive) == {f"a{n}"} | {f"Delta_{k}" for k in range(1, n - 1)}
    assert same(h.hopf.positive[f"a{n}"], coeffs[n])
    if h.hopf.omega_squared is not None:
        delta = [1] + minors
        assert sympy.simplify(h.hopf.omega_squared - coeffs[n] * delta[n - 3] / delta[n - 2]) == 0


def test_the_issue_example_prints_the_cli_report():
    h = hopf.hurwitz([["0", "1"], ["-k", "mu"]])
    text = str(h)
    assert "Delta_1 = -mu" in text and "omega^2 = a2 = k" in text
    k, mu = sympy.symbols("k mu")
    assert h.coefficients == [1, -mu, k]
    assert h.hopf.zero == -mu and h.hopf.omega_squared == k
    assert h.variables == (k, mu)


def test_matches_the_cli_json(cli, tmp_path):
    rows = [["-a", "b", "0"], ["1", "-c*a", "2/3*b"], ["a*b", "0", "-1 + c"]]
    path = tmp_path / "m.txt"
    path.write_text("\n".join(", ".join(r) for r in rows) + "\n")
    theirs = cli.json("hurwitz", path, "--format", "json")
    for ours in (hopf.hurwitz(rows), hopf.hurwitz(path), hopf.hurwitz(sympy.Matrix(sympy.sympify(rows)))):
        assert [str(v) for v in ours.variables] == theirs["variables"]
        names = {n: sympy.Symbol(n) for n in theirs["variables"]}
        read = lambda s: sympy.sympify(s, locals=names)  # noqa: E731
        assert all(same(p, read(q)) for p, q in zip(ours.coefficients, theirs["charpoly"]))
        assert all(same(p, read(q)) for p, q in zip(ours.minors, theirs["hurwitz"]))
        assert same(ours.hopf.zero, read(theirs["hopf"]["zero"]))
        assert [same(p, read(q)) for p, q in zip(ours.hopf.positive.values(), theirs["hopf"]["positive"])] == [True] * 2
        num, den = theirs["hopf"]["omega_squared"]
        assert sympy.simplify(ours.hopf.omega_squared - read(num) / read(den)) == 0
    assert str(hopf.hurwitz(path)) == cli.stdout("hurwitz", path)


def test_terms_flint_and_notebook_forms():
    h = hopf.hurwitz([["0", "1"], ["-k", "1/2*mu"]])
    from fractions import Fraction

    assert h.terms("a1") == {(0, 1): Fraction(-1, 2)}
    assert set(h.terms()) == {"a0", "a1", "a2", "Delta_1", "Delta_2"}
    assert "\\Delta_{1}" in h._repr_latex_() and h._repr_markdown_().startswith("**Hurwitz")
    flint = pytest.importorskip("flint")
    p = h.as_flint("Delta_2")
    assert isinstance(p, flint.fmpq_mpoly) and str(p).replace(" ", "") in ("-1/2*k*mu", "-1/2*k*mu")


def test_pi_is_the_constant_in_the_panel():
    h = hopf.panel.derive(2)
    assert sympy.pi in h.coefficients[-1].atoms(sympy.NumberSymbol)


BAD_FILES = [
    ("1, $\n", "unexpected character '$'"),
    ("# only a comment\n\n", "no matrix rows found"),
    ("1, 2\n3\n", None),
    ("x^99999999999\n", None),
]


@pytest.mark.parametrize("text, words", BAD_FILES)
def test_bad_matrix_files_raise_the_cli_message(cli, tmp_path, text, words):
    path = tmp_path / "bad.txt"
    path.write_text(text)
    code, message = cli.error("hurwitz", path)
    assert code == "2"
    with pytest.raises(hopf.InputError) as e:
        hopf.hurwitz(path)
    assert str(e.value) == message
    assert words is None or words in message
    assert isinstance(e.value, ValueError)


def test_too_large_a_matrix_is_the_cli_message(cli, tmp_path):
    path = tmp_path / "big.txt"
    path.write_text("\n".join(", ".join(["1"] * 41) for _ in range(41)) + "\n")
    code, message = cli.error("hurwitz", path)
    with pytest.raises(hopf.InputError, match="larger than the 40x40") as e:
        hopf.hurwitz(path)
    assert (code, str(e.value)) == ("2", message)


def test_a_term_budget_passed_names_the_python_option(cli, tmp_path):
    path = tmp_path / "m.txt"
    path.write_text("a + b + c, d + e\nf + g, h + i\n")
    _, message = cli.error("hurwitz", path, "--max-terms", "1")
    with pytest.raises(hopf.InputError) as e:
        hopf.hurwitz(path, max_terms=1)
    assert str(e.value) == message.replace("--max-terms", "max_terms")


@pytest.mark.parametrize(
    "bad, words",
    [
        (42, "expected a sympy.Matrix"),
        ([1, 2], "each row must be a list"),
        ([["x, y"]], "without commas"),
        ([["sin(x)"]], "<matrix>:1:"),
    ],
)
def test_bad_in_memory_matrices(bad, words):
    with pytest.raises(hopf.InputError, match=words.replace("(", r"\(")):
        hopf.hurwitz(bad)


@pytest.mark.parametrize("constant", [sympy.I, sympy.E, sympy.oo, sympy.zoo, sympy.nan, sympy.EulerGamma])
def test_sympy_constants_other_than_pi_are_refused_not_read_as_names(constant):
    x = sympy.Symbol("x")
    with pytest.raises(hopf.InputError, match=f"holds the constant {re.escape(str(constant))}, which is not allowed"):
        hopf.hurwitz(sympy.Matrix([[0, 1], [-x, 2 * constant * x + 1]]))


def test_sympy_floats_rationals_and_pi_are_read():
    x = sympy.Symbol("x")
    h = hopf.hurwitz(sympy.Matrix([[0, 1], [-sympy.Rational(1, 3) * x, sympy.Float(0.5) + sympy.pi]]))
    assert h.coefficients[1] == -sympy.Rational(1, 2) - sympy.pi


def test_a_missing_file_and_a_bad_algorithm():
    with pytest.raises(hopf.InputError, match="cannot read the matrix file"):
        hopf.hurwitz("/nonexistent/matrix.txt")
    with pytest.raises(hopf.InputError, match="algorithm = \"fast\" is not allowed"):
        hopf.hurwitz([["1"]], algorithm="fast")
    with pytest.raises(hopf.InputError, match="is not a coefficient or minor"):
        hopf.hurwitz([["1"]]).terms("Delta_7")


def test_a_1x1_matrix_has_no_hopf_conditions():
    h = hopf.hurwitz([["-a"]])
    assert h.hopf is None and h.minors == [sympy.Symbol("a")]


@pytest.mark.parametrize("seed", range(4))
def test_expressions_from_terms_are_sympys_canonical_ones(seed):
    from hopf import _poly

    rng = random.Random(seed)
    a = random_matrix(rng, 4)
    for h in (hopf.hurwitz(a), hopf.panel.derive(2)):
        for terms in h._native["charpoly"] + h._native["minors"]:
            ours = _poly.to_sympy(terms, h.variables)
            theirs = _poly.to_sympy_canonical(terms, h.variables)
            assert ours == theirs and ours.args == theirs.args and hash(ours) == hash(theirs)
    assert _poly.to_sympy([], h.variables) == 0
    assert _poly.to_sympy([(3, 2, (0, 0, 0))], sympy.symbols("x y z")) == sympy.Rational(3, 2)
    x = sympy.Symbol("x")
    assert _poly.to_sympy([(-1, 1, (1,)), (5, 1, (0,))], [x]).args == (5 - x).args


@pytest.mark.parametrize("seed", range(4))
def test_sort_keys_order_expressions_as_sympys_compare_does(seed):
    from sympy.core.add import _addsort

    from hopf import _poly

    rng = random.Random(seed)
    gens = list(sympy.symbols("x y zeta R_T p1 p10")) + [sympy.pi]

    def monomial():
        factors = [g ** rng.randint(1, 4) for g in rng.sample(gens, rng.randint(1, 4))]
        c = sympy.Rational(rng.choice([-7, -1, 1, 2, 3, 10**30]), rng.choice([1, 1, 2, 9]))
        return sympy.Mul(c, *factors)

    exprs = list({monomial() for _ in range(60)}) + gens + [g**2 for g in gens] + [sympy.sin(gens[0])]
    rng.shuffle(exprs)
    ours, theirs = sorted(exprs, key=_poly.compare_key), list(exprs)
    _addsort(theirs)
    assert ours == theirs


def test_panel_expressions_from_terms_are_sympys_canonical_ones():
    from hopf import _poly

    h = hopf.panel.derive(3)
    for terms in h._native["charpoly"] + h._native["minors"]:
        ours, theirs = _poly.to_sympy(terms, h.variables), _poly.to_sympy_canonical(terms, h.variables)
        assert ours.args == theirs.args and hash(ours) == hash(theirs)


PANEL_WEIGHTS = ("pi", {"pi": 1, "p1": 4, "p2": 2, "R_T": 2}, 2)


def test_the_panels_homogeneity_gives_the_same_analysis(root):
    path = root / "examples" / "panel-2mode.txt"
    plain, weighted = hopf.hurwitz(path), hopf.hurwitz(path, homogeneity=PANEL_WEIGHTS)
    assert weighted.terms() == plain.terms()
    # The panel's own derivation (hopf derive --modes 2) gives the same Delta_3.
    assert sympy.expand(weighted.minors[2] - hopf.panel.derive(2).minors[2]) == 0


@pytest.mark.parametrize(
    "weights, words",
    [
        (("x", {"x": 1, "y": 1}, 1), "not homogeneous under the weights"),
        (("x", {"x": 1}, 1), "`y` has no weight"),
    ],
)
def test_weights_that_do_not_fit_are_refused(weights, words):
    with pytest.raises(hopf.InputError, match=words):
        hopf.hurwitz([["x", "1"], ["y", "x"]], homogeneity=weights)


def test_coefficients_beyond_64_bits_reach_python_exactly():
    from fractions import Fraction

    h = hopf.hurwitz([["0", "1"], ["-10^30*k/7", "-(2^70 + 1)*mu"]])
    assert h.terms("a2") == {(1, 0): Fraction(10**30, 7)}
    assert h.terms("a1") == {(0, 1): Fraction(2**70 + 1)}
    assert h.coefficients[2] == sympy.Rational(10**30, 7) * sympy.Symbol("k")
