"""``hopf.Model`` against ``hopf model`` for the same files (analysis, Hopf points, maps,
merged shards, code), maps against numpy eigenvalues at random points, ``from_sympy`` against
the model file it stands for, and every error path."""

from __future__ import annotations

import random

import numpy as np
import pytest
import sympy

import hopf

BRUSSELATOR = "examples/models/brusselator.toml"
LORENZ = "examples/models/lorenz.toml"


def lorenz_from_sympy() -> hopf.Model:
    x, y, z, sigma, r, beta, s = sympy.symbols("x y z sigma r beta s")
    return hopf.Model.from_sympy(
        states=[x, y, z],
        parameters=[sigma, r, beta],
        equations=[sigma * (y - x), r * x - y - x * z, x * y - beta * z],
        equilibrium=[s, s, r - 1],
        roots={s: beta * (r - 1)},
        values={sigma: 10, r: 28, beta: 8 / 3},
        name="Lorenz",
    )


def test_analysis_is_the_cli_report_and_json(cli, root):
    m = hopf.Model.from_file(root / BRUSSELATOR)
    a = m.analysis()
    assert str(a) == cli.stdout("model", root / BRUSSELATOR)
    theirs = cli.json("model", BRUSSELATOR, "--format", "json")
    names = {n: sympy.Symbol(n) for n in a.names}
    charpoly = theirs["charpoly"]
    assert [sympy.expand(p - sympy.sympify(q, locals=names)) for p, q in zip(a.coefficients, charpoly)] == [0] * 3
    a_, b_ = sympy.symbols("a b")
    assert a.hopf.zero == a_**2 - b_ + 1  # Strogatz 8.3: b = 1 + a^2


def test_hopf_points_are_the_cli_json(cli, root):
    m = hopf.Model.from_file(root / LORENZ)
    ours = m.hopf_points("r", values={"sigma": 10}, range=(1.5, 100))
    theirs = cli.json("model", LORENZ, "--hopf", "r", "--set", "sigma=10", "--from", "1.5", "--to", "100", "--format", "json")
    assert [p.details for p in ours] == theirs["points"]
    (p,) = ours
    # r_H = sigma (sigma + beta + 3) / (sigma - beta - 1) = 470/19 (Sparrow 1982), subcritical.
    assert p.value == pytest.approx(470 / 19, rel=1e-9) and p.kind == "subcritical"
    assert p.c1.real == pytest.approx(p.details["c1"][0]) and set(p.equilibrium) == {"x", "y", "z"}


def test_from_sympy_is_the_model_file(root):
    ours, file = lorenz_from_sympy(), hopf.Model.from_file(root / LORENZ)
    assert (ours.states, ours.parameters) == (file.states, file.parameters)
    assert [sympy.expand(p - q) for p, q in zip(ours.analysis().minors, file.analysis().minors)] == [0] * 3
    assert ours.hopf_points("r")[0].value == pytest.approx(file.hopf_points("r")[0].value, rel=1e-12)


def test_map_is_the_cli_map(cli, root, tmp_path):
    m = hopf.Model.from_file(root / BRUSSELATOR)
    s = m.map(("a", 0.5, 2, 17), ("b", 0.5, 4, 13))
    cli.run("model", BRUSSELATOR, "--map", "a=0.5:2.0:17", "--map", "b=0.5:4.0:13", "--out", tmp_path)
    files = dict(s.files)
    assert files["map.csv"] == (tmp_path / "map.csv").read_text()
    assert files["map.svg"] == (tmp_path / "map.svg").read_text()
    rows = [line.split(",") for line in files["map.csv"].splitlines()[1:]]
    assert [int(r[2]) if r[2] else hopf.UNDECIDED for r in rows] == list(s.unstable.ravel())
    assert [r[3] for r in rows] == list(s.status_names().ravel())
    assert s.x.shape == (17,) and s.unstable.shape == (13, 17)


def unstable_by_numpy(model_equations, states, equilibrium, point) -> int:
    j = sympy.Matrix(model_equations).jacobian(states).subs(dict(zip(states, equilibrium)))
    values = np.array(j.subs(point).evalf(), dtype=float)
    return int((np.linalg.eigvals(values).real > 0).sum())


def test_map_counts_match_numpy_eigenvalues_at_random_points():
    x, y, z, sigma, r, beta, s = sympy.symbols("x y z sigma r beta s")
    equations = [sigma * (y - x), r * x - y - x * z, x * y - beta * z]
    m = lorenz_from_sympy()
    smap = m.map(("sigma", 2, 20, 19), ("r", 1.5, 60, 23), values={"beta": 8 / 3})
    rng = random.Random(7)
    checked = 0
    for _ in range(25):
        i, j = rng.randrange(19), rng.randrange(23)
        if hopf.STATUS_NAMES[smap.status[j, i]] not in ("stable", "unstable"):
            continue
        point = {sigma: smap.x[i], r: smap.y[j], beta: 8 / 3}
        root_s = float(sympy.sqrt(point[beta] * (point[r] - 1)))
        expected = unstable_by_numpy(equations, [x, y, z], [root_s, root_s, r - 1], {**point, s: root_s})
        assert smap.unstable[j, i] == expected, (smap.x[i], smap.y[j])
        checked += 1
    assert checked >= 20


def test_shards_merge_to_the_whole_map_as_the_cli_merges(cli, root, tmp_path):
    m = hopf.Model.from_file(root / BRUSSELATOR)
    axes = (("a", 0.5, 2, 9), ("b", 0.5, 4, 7))
    parts = [m.map(*axes, shard=(i, 3)) for i in (1, 2, 3)]
    assert sorted(j for p in parts for j in p.rows) == list(range(7))
    merged = hopf.merge(m, parts)
    assert merged == m.map(*axes) and merged.shards == 3
    for i in (1, 2, 3):
        cli.run("model", BRUSSELATOR, "--map", "a=0.5:2.0:9", "--map", "b=0.5:4.0:7", "--shard", f"{i}/3", "--out", tmp_path)
    cli.run("model", BRUSSELATOR, "--merge", "--out", tmp_path)
    assert dict(merged.files)["map.csv"] == (tmp_path / "map.csv").read_text()
    with pytest.raises(hopf.InputError, match="shard"):
        hopf.merge(m, parts[:2])


def test_codegen_is_the_cli_code(cli, root):
    m = hopf.Model.from_file(root / BRUSSELATOR)
    for lang in ("c", "python"):
        theirs = cli.stdout("codegen", "--lang", lang, "--model", root / BRUSSELATOR, "--what", "all")
        assert m.codegen(lang, "all") == theirs


def test_plot_draws_the_counts(root):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    m = hopf.Model.from_file(root / BRUSSELATOR)
    ax = m.map(("a", 0.5, 2, 9), ("b", 0.5, 4, 7)).plot()
    assert ax.get_xlabel() == "a" and ax.get_ylabel() == "b"


def test_errors_are_the_cli_messages(cli, root, tmp_path, monkeypatch):
    monkeypatch.chdir(root)
    m = hopf.Model.from_file(BRUSSELATOR)
    code, message = cli.error("model", BRUSSELATOR, "--hopf", "b", "--from", "3", "--to", "5")
    with pytest.raises(hopf.NoResultError) as e:
        hopf.Model.from_file(BRUSSELATOR).hopf_points("b", range=(3, 5))
    assert (code, str(e.value)) == ("1", message)
    _, message = cli.error("model", BRUSSELATOR, "--hopf", "q")
    with pytest.raises(hopf.InputError) as e:
        m.hopf_points("q")
    assert str(e.value) == message.replace("(--hopf)", "(hopf_points)")
    _, message = cli.error("model", BRUSSELATOR, "--map", "a=1:0:5", "--map", "b=1:2:5", "--out", tmp_path)
    with pytest.raises(hopf.InputError) as e:
        m.map(("a", 1, 0, 5), ("b", 1, 2, 5))
    assert str(e.value) == message.replace("--map a=1:0:5", "map a=1.0:0.0:5")
    bad = tmp_path / "bad.toml"
    bad.write_text("[model]\nname = 'x'\nstates = ['x']\nparameters = ['x']\n[equations]\nx = 'x'\n")
    code, message = cli.error("model", bad)
    with pytest.raises(hopf.InputError) as e:
        hopf.Model.from_file(bad)
    assert (code, str(e.value)) == ("2", message)


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda m: m.map(("a", 1, 2, 5), ("a", 1, 2, 5)), "map names a twice"),
        (lambda m: m.map(("a", 1, 2, 5), ("b", 1, 2, 5), shard=(0, 2)), "shard 0/2 is not allowed"),
        (lambda m: m.map(("a", 1, 2), ("b", 1, 2, 5)), "give \\(name, lo, hi, count\\)"),
        (lambda m: m.hopf_points("b", range=(5, 3)), "range = \\(5, 3\\)"),
        (lambda m: m.hopf_points("b", values={"a": float("nan")}), "not a finite number"),
        (lambda m: m.codegen("cobol"), "lang = \"cobol\" is not allowed"),
        (lambda m: m.codegen("c", "flutter"), "what = \"flutter\" is not allowed"),
    ],
)
def test_bad_arguments(root, call, words):
    with pytest.raises(hopf.InputError, match=words):
        call(hopf.Model.from_file(root / BRUSSELATOR))


def test_bad_construction(root):
    with pytest.raises(hopf.InputError, match="cannot read the model file"):
        hopf.Model.from_file("/nonexistent.toml")
    with pytest.raises(hopf.InputError, match="2 states need 2 equations"):
        hopf.Model.from_sympy(["x", "y"], ["a"], ["a - x"])
    with pytest.raises(hopf.InputError, match="the equilibrium is numeric"):
        hopf.Model.from_file(root / "examples/models/brusselator.ode").analysis()


def test_progress_reaches_the_total_and_exceptions_pickle(root):
    import pickle

    seen = []
    m = hopf.Model.from_file(root / BRUSSELATOR)
    m.map(("a", 0.5, 2, 9), ("b", 0.5, 4, 7), progress=lambda done, total: seen.append((done, total)))
    assert seen and seen[-1] == (7, 7) and all(t == 7 for _, t in seen)
    try:
        m.hopf_points("q")
    except hopf.InputError as e:
        again = pickle.loads(pickle.dumps(e))
        assert type(again) is hopf.InputError and str(again) == str(e)


def test_models_and_analyses_pickle(root):
    import pickle

    for m in (hopf.Model.from_file(root / BRUSSELATOR), hopf.Model.from_file(root / "examples/models/brusselator.ode")):
        again = pickle.loads(pickle.dumps(m))
        assert (again.name, again.states, again.parameters, again.values) == (m.name, m.states, m.parameters, m.values)
        assert again.hopf_points("b", values={"a": 1}, range=(0.5, 4)) == m.hopf_points("b", values={"a": 1}, range=(0.5, 4))
    lorenz = lorenz_from_sympy()
    assert str(pickle.loads(pickle.dumps(lorenz)).analysis()) == str(lorenz.analysis())
    a = hopf.Model.from_file(root / BRUSSELATOR).analysis()
    again = pickle.loads(pickle.dumps(a))
    assert str(again) == str(a) and again._repr_latex_() == a._repr_latex_() and again.minors == a.minors
    h = hopf.hurwitz([["0", "1"], ["-k", "mu"]])
    h.minors  # noqa: B018 - converted before pickling as well as after
    assert str(pickle.loads(pickle.dumps(h))) == str(h)
