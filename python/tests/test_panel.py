"""``hopf.panel`` and ``hopf.paper`` against ``hopf derive``, ``flutter``, ``lco``, ``regions``
and ``paper`` for the same inputs, and their error paths."""

from __future__ import annotations

import io
import csv

import numpy as np
import pytest
import sympy

import hopf


def csv_rows(text: str):
    return list(csv.reader(io.StringIO(text)))


def test_derive_is_the_cli_json(cli):
    ours = hopf.panel.derive(3)
    theirs = cli.json("derive", "--modes", "3", "--format", "json")
    names = {n: sympy.Symbol(n) for n in ours.names if n != "pi"}
    names["pi"] = sympy.pi
    read = lambda s: sympy.sympify(s, locals=names)  # noqa: E731
    assert [sympy.expand(p - read(q)) for p, q in zip(ours.minors, theirs["hurwitz"])] == [0] * 6
    assert str(ours) == cli.stdout("derive", "--modes", "3")


def test_flutter_grid_is_the_cli_csv(cli):
    g = hopf.panel.flutter(2, np.array([0.1, 0.5]), [0.0, 15.0, 30.0])
    rows = csv_rows(cli.stdout("flutter", "--modes", "2", "--p2", "0.1:0.5:2", "--rt", "0:30:3"))[1:]
    assert g.p1_cr.shape == (2, 3)
    for (p2, rt, p1_cr, omega, p1_div, status), got in zip(rows, np.nditer([g.p1_cr, g.omega, g.p1_div, g.status], flags=["refs_ok"])):
        num = lambda s: float(s) if s else np.nan  # noqa: E731
        assert np.allclose([num(p1_cr), num(omega), num(p1_div)], [float(got[0]), float(got[1]), float(got[2])], rtol=1e-12, equal_nan=True)
        assert str(got[3]) == status
    point = hopf.panel.flutter_point(2, 0.5, 15.0)
    assert g.l1[1, 1] == point["l1"] and g.p1_cr[1, 1] == point["p1_cr"]
    # The 2-mode closed form at R_T = 0, p2 -> 0 (the paper's p1_cr = 273.96...; docs/paper.md).
    assert g.p1_cr[0, 0] == pytest.approx(273.965, rel=1e-4)


def test_flutter_point_and_config_are_the_cli_json(cli, root):
    assert hopf.panel.flutter_point(2, 0.1, 1.0) == cli.json("flutter", "--p2", "0.1", "--rt", "1", "--format", "json")
    config = root / "examples" / "titanium.toml"
    assert hopf.panel.flutter_config(config) == cli.json("flutter", "--config", config, "--format", "json")


def test_lco_is_the_cli_json_and_csv(cli, tmp_path):
    run = hopf.panel.lco(2, 0.1, 0.0, (300.0, 320.0, 3), as_pandas=False)
    assert run.report == cli.json("lco", "--p2", "0.1", "--rt", "0", "--p1", "300:320:3", "--format", "json")
    cli.run("lco", "--p2", "0.1", "--rt", "0", "--p1", "300:320:3", "--out", tmp_path)
    theirs = csv_rows((tmp_path / "lco.csv").read_text())
    assert list(run.table) == theirs[0]
    assert np.allclose(run.table["p1"], [300, 310, 320])


def test_regions_and_their_shards_are_the_cli_chart(cli, tmp_path):
    axes = dict(p1=(0.0, 400.0, 5), rt=(0.0, 20.0, 3))
    whole = hopf.panel.regions(2, 0.1, **axes, as_pandas=False)
    cli.run("regions", "--p2", "0.1", "--p1", "0:400:5", "--rt", "0:20:3", "--out", tmp_path)
    assert dict(whole.files)["regions.csv"] == (tmp_path / "regions.csv").read_text()
    parts = [hopf.panel.regions(2, 0.1, **axes, shard=(i, 2), as_pandas=False) for i in (1, 2)]
    merged = hopf.panel.merge_regions(parts, as_pandas=False)
    assert merged.files == whole.files
    with pytest.raises(hopf.InputError):
        hopf.panel.merge_regions(parts[:1])


def test_the_paper_report_is_the_cli_json(cli):
    checks = hopf.paper.report()
    assert checks == cli.json("paper", "--format", "json")["checks"]
    assert all(c["status"] in ("identical", "equivalent", "matches", "differs") for c in checks)


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda: hopf.panel.derive(2, algorithm="magic"), "algorithm = \"magic\" is not allowed"),
        (lambda: hopf.panel.flutter(2, 0.1, 1.0, method="guess"), "method = \"guess\" is not allowed"),
        (lambda: hopf.panel.flutter(2, -1.0, 1.0), "p2"),
        (lambda: hopf.panel.flutter(2, float("nan"), 1.0), "p2"),
        (lambda: hopf.panel.flutter_point(2, 0.1, float("inf")), "R_T"),
        (lambda: hopf.panel.regions(2, 0.1, p1=(0, 400, 1), rt=(0, 20, 3)), "p1 = \\(0, 400, 1\\): a chart needs"),
        (lambda: hopf.panel.regions(2, 0.1, p1=(0, 400, 5), rt=(0, 20, 3), shard=(3, 2)), "shard 3/2"),
        (lambda: hopf.panel.lco(2, 0.1, 0.0, [float("nan")]), "p1"),
    ],
)
def test_bad_panel_inputs(call, words):
    with pytest.raises(hopf.InputError, match=words):
        call()


def test_a_panel_without_flutter_is_no_result(tmp_path, cli):
    with pytest.raises((hopf.InputError, hopf.NoResultError)):
        hopf.panel.derive(0)
    bad = tmp_path / "panel.toml"
    bad.write_text("[panel]\nlength = -1\n")
    code, message = cli.error("flutter", "--config", bad)
    with pytest.raises(hopf.InputError) as e:
        hopf.panel.flutter_config(bad)
    assert str(e.value).split(":")[0] == message.split(":")[0] and code == "2"
