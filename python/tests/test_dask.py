"""The Dask recipe of docs/guide/python.md: shards of a map computed on a ``LocalCluster`` of
two worker processes, merged by ``hopf.merge``, equal the map computed in one process; the
same for a stability chart and ``hopf.panel.merge_regions``."""

from __future__ import annotations

import pytest

import hopf

distributed = pytest.importorskip("dask.distributed")

AXES = (("a", 0.5, 2.0, 41), ("b", 0.5, 4.0, 31))


def map_part(path: str, i: int, n: int) -> hopf.StabilityMap:
    return hopf.Model.from_file(path).map(*AXES, shard=(i, n))


def chart_part(i: int, n: int) -> hopf.panel.RegionsPart:
    return hopf.panel.regions(2, 0.1, p1=(0.0, 400.0, 5), rt=(0.0, 20.0, 4), shard=(i, n), as_pandas=False)


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as c:
            yield c


def test_a_map_over_dask_equals_the_single_process_map(client, root):
    path = str(root / "examples/models/brusselator.toml")
    parts = client.gather([client.submit(map_part, path, i, 4) for i in range(1, 5)])
    model = hopf.Model.from_file(path)
    merged = hopf.merge(model, parts)
    whole = model.map(*AXES)
    assert merged == whole and merged.shards == 4
    assert dict(merged.files)["map.csv"] == dict(whole.files)["map.csv"]


def test_a_chart_over_dask_equals_the_single_process_chart(client):
    parts = client.gather([client.submit(chart_part, i, 2) for i in (1, 2)])
    merged = hopf.panel.merge_regions(parts, as_pandas=False)
    assert merged.files == chart_part(1, 1).files
