"""tt.sweep(client=...) on a Dask cluster (two worker processes of one
thread each) against the sweep run here: the same rows, bit for bit."""

import pathlib

import numpy as np
import pytest

import tt

distributed = pytest.importorskip("distributed")

GRID = {"alpha": (0.1, 0.5, 3), "gamma": (0.8, 1.3, 3)}
OPTIONS = {"t_end": 8.0, "rtol": 1e-8}


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    client = distributed.Client(cluster)
    try:
        yield client
    finally:
        client.close()
        cluster.close()


def assert_same_rows(got, expected):
    assert got.names == expected.names
    assert got.keys == expected.keys
    assert len(got) == len(expected)
    for name in expected.names:
        a, b = got[name], expected[name]
        assert a.dtype == b.dtype, name
        if a.dtype.kind == "f":
            assert np.array_equal(np.isnan(a), np.isnan(b)), name
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
        else:
            assert np.array_equal(a, b), name
    assert got.counts == expected.counts


def test_a_grid_on_the_cluster_is_the_local_sweep_bit_for_bit(client):
    here = tt.sweep(grid=GRID, **OPTIONS)
    there = tt.sweep(grid=GRID, **OPTIONS, client=client)
    # a grid of several classes, some values missing (NaN) and some not
    assert sum(1 for count in here.counts.values() if count) >= 2
    assert np.isnan(here.t_half_pi).any() and not np.isnan(here.t_half_pi).all()
    assert_same_rows(there, here)
    assert list(there.index) == list(range(9))
    # one part per thread of the cluster, each run on one thread
    assert there.parts == 2 and there.threads == 1 and there.shard is None


def test_any_number_of_parts_gives_the_same_rows(client):
    here = tt.sweep(grid=GRID, **OPTIONS)
    for parts in (1, 4):
        assert_same_rows(tt.sweep(grid=GRID, **OPTIONS, client=client, parts=parts), here)
    # at most one part a run
    many = tt.sweep(grid=GRID, **OPTIONS, client=client, parts=50)
    assert many.parts == 9
    assert_same_rows(many, here)
    sampled = {"lhs": 7, "ranges": {"alpha": (0.2, 0.4), "init.omega3": (100.0, 150.0)}, "seed": 3, "t_end": 3.0}
    assert_same_rows(tt.sweep(**sampled, client=client, parts=3), tt.sweep(**sampled))


def test_a_body_description_runs_on_the_workers(client, workspace):
    # the workers get the description's text: the temporary file the sweep
    # writes here is gone before the tasks run
    text = (pathlib.Path(workspace) / "examples" / "bodies" / "coulomb-top.body").read_text()
    body = tt.Body.from_description(text, name="coulomb-top")
    kwargs = {"lists": {"mu_c": [0, 0.02, 0.1], "init.omega3": [100.0, 155.0]}, "t_end": 6.0, "rtol": 1e-8}
    here = tt.sweep(body, **kwargs)
    there = tt.sweep(body, **kwargs, client=client, parts=3)
    assert len(there) == 6 and there.parts == 3
    assert_same_rows(there, here)


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        ({"grid": {"alpah": (0.1, 0.5, 3)}}, ValueError, 'unknown key "alpah" for tippe-top'),
        ({"grid": GRID, "params": {"alpha": 0.3}}, ValueError, "swept and also fixed"),
        ({"grid": GRID, "rtol": -1.0}, ValueError, "rtol"),
        ({"grid": GRID, "parts": 0}, ValueError, "parts must be an integer >= 1"),
        ({"grid": GRID, "shard": (1, 2)}, TypeError, "shard= and client= do not combine"),
    ],
)
def test_a_bad_argument_raises_before_any_task_is_submitted(client, monkeypatch, kwargs, error, message):
    submitted = []
    monkeypatch.setattr(client, "submit", lambda *a, **k: submitted.append(a))
    with pytest.raises(error) as caught:
        tt.sweep(**kwargs, client=client)
    assert message in str(caught.value)
    assert submitted == []


def test_client_must_be_a_dask_client():
    with pytest.raises(TypeError, match="client must be a dask.distributed.Client, not str"):
        tt.sweep(grid=GRID, client="tcp://127.0.0.1:8786")
