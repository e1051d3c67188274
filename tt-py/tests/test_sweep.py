"""tt.sweep against `tt sweep`: the same rows, bit for bit."""

import csv
import math
import subprocess

import numpy as np
import pytest

import tt

NUMBERS = ("t_half_pi", "t_stop", "theta_final", "omega3_final", "theta_spread", "jellett_drift", "energy_increase")


def read_sweep_csv(path):
    with open(path, newline="") as handle:
        lines = handle.read().splitlines()
    assert lines[0].startswith("#")  # the sweep's definition
    rows = list(csv.reader(lines[1:]))
    return rows[0], rows[1:]


def test_a_grid_is_the_commands_sweep_bit_for_bit(cli, tmp_path):
    out = tmp_path / "sweep.csv"
    done = subprocess.run(
        [str(cli), "sweep", "--grid", "alpha=0.1:0.5:3", "--grid", "gamma=0.8:1.3:3", "--rtol", "1e-8",
         "--t-end", "8", "--output", str(out)],
        capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    header, rows = read_sweep_csv(out)
    sweep = tt.sweep(grid={"alpha": (0.1, 0.5, 3), "gamma": (0.8, 1.3, 3)}, rtol=1e-8, t_end=8.0)
    assert sweep.names == header
    assert len(sweep) == len(rows) == 9
    assert sweep.keys == ["alpha", "gamma"]
    for j, name in enumerate(header):
        column = [row[j] for row in rows]
        if name in ("class", "stop", "reason"):
            assert list(sweep[name]) == column, name
        else:
            expected = np.array([float(v) if v else math.nan for v in column])
            got = sweep[name].astype(float)
            assert np.array_equal(np.isnan(got), np.isnan(expected)), name
            finite = ~np.isnan(got)
            assert np.array_equal(got[finite].view(np.uint64), expected[finite].view(np.uint64)), name
    assert sum(sweep.counts.values()) == 9


def test_lists_lhs_and_threads_give_the_same_rows():
    one = tt.sweep(lists={"mu": [0.1, 0.3]}, init={"omega3": 120.0}, t_end=4.0, threads=1)
    two = tt.sweep(lists={"mu": [0.1, 0.3]}, init={"omega3": 120.0}, t_end=4.0, threads=2)
    assert one.threads == 1 and two.threads == 2
    for name in NUMBERS:
        assert np.array_equal(one[name], two[name], equal_nan=True), name
    sampled = tt.sweep(lhs=6, ranges={"alpha": (0.2, 0.4), "init.omega3": (100.0, 150.0)}, seed=3, t_end=2.0)
    assert len(sampled) == 6
    assert np.all((sampled.alpha >= 0.2) & (sampled.alpha <= 0.4))
    again = tt.sweep(lhs=6, ranges={"alpha": (0.2, 0.4), "init.omega3": (100.0, 150.0)}, seed=3, t_end=2.0)
    assert np.array_equal(sampled["init.omega3"], again["init.omega3"])


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        ({"grid": {"alpah": (0.1, 0.5, 3)}}, ValueError, 'unknown key "alpah" for tippe-top'),
        ({"grid": {"alpha": (0.1, 0.5, 0)}}, ValueError, "grid['alpha']: the count must be an integer >= 1"),
        ({"grid": {"alpha": (0.1, 0.5)}}, ValueError, "must be (start, end, count)"),
        ({"grid": {"alpha": (0.1, math.nan, 3)}}, ValueError, "is not finite"),
        ({"grid": {"alpha": "0.1:0.5:3"}}, TypeError, "must be a sequence of numbers"),
        ({}, ValueError, "nothing to sweep"),
        ({"lists": {"mu": [0.1]}, "threads": 0}, ValueError, "threads must be an integer >= 1"),
        ({"lists": {"mu": [0.1]}, "rtol": -1.0}, ValueError, "rtol"),
    ],
)
def test_bad_arguments_of_sweep(kwargs, error, message):
    with pytest.raises(error) as caught:
        tt.sweep(**kwargs)
    assert message in str(caught.value)


def test_the_parts_of_a_sharded_sweep_merge_into_the_whole_bit_for_bit(cli, tmp_path):
    grid = {"alpha": (0.1, 0.5, 3), "gamma": (0.8, 1.3, 3)}
    whole = tt.sweep(grid=grid, rtol=1e-8, t_end=8.0)
    parts = [tt.sweep(grid=grid, rtol=1e-8, t_end=8.0, shard=(i, 4)) for i in (3, 1, 4, 2)]
    assert [part.shard for part in parts] == [(3, 4), (1, 4), (4, 4), (2, 4)]
    # part I holds the runs whose index is I - 1 modulo N, as --shard I/N
    assert list(parts[0].index) == [2, 6] and list(parts[1].index) == [0, 4, 8]
    out = tmp_path / "part.csv"
    done = subprocess.run(
        [str(cli), "sweep", "--grid", "alpha=0.1:0.5:3", "--grid", "gamma=0.8:1.3:3", "--rtol", "1e-8",
         "--t-end", "8", "--shard", "3/4", "--output", str(out)],
        capture_output=True, text=True,
    )
    assert done.returncode == 0, done.stderr
    header, rows = read_sweep_csv(out)
    assert [int(row[0]) for row in rows] == [2, 6]
    assert [row[header.index("class")] for row in rows] == list(parts[0]["class"])
    merged = tt.Sweep.merge(parts)
    assert merged.shard is None and merged.parts == 4
    assert merged.names == whole.names and merged.keys == whole.keys
    for name in whole.names:
        a, b = merged[name], whole[name]
        assert a.dtype == b.dtype, name
        if a.dtype.kind == "f":
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
        else:
            assert np.array_equal(a, b), name
    assert merged.counts == whole.counts


def test_merge_refuses_what_is_not_the_parts_of_one_sweep():
    lists = {"mu": [0.1, 0.2, 0.3]}
    one, two, three = (tt.sweep(lists=lists, t_end=1.0, shard=(i, 3)) for i in (1, 2, 3))
    other = tt.sweep(lists={"alpha": [0.2, 0.3, 0.4]}, t_end=1.0, shard=(3, 3))
    cases = [
        ([one, two], "part 3/3 missing"),
        ([one, two, two, three], "part 2/3 is given twice"),
        ([one, two, tt.sweep(lists=lists, t_end=1.0, shard=(2, 2))], "different shardings"),
        ([one, two, other], "other columns"),
        ([one, two, tt.sweep(lists=lists, t_end=1.0)], "a whole sweep"),
        ([], "no parts"),
    ]
    for parts, message in cases:
        with pytest.raises(ValueError, match=message):
            tt.Sweep.merge(parts)
    # part 2 of a sweep of 5 runs (indices 1 and 4) is not part 2 of one of 4
    longer = tt.sweep(lists={"mu": [0.1, 0.2, 0.3, 0.4, 0.5]}, t_end=1.0, shard=(2, 3))
    with pytest.raises(ValueError, match="does not hold the runs of its part of a sweep of 4 runs"):
        tt.Sweep.merge([one, longer, three])


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        ({"shard": (0, 4)}, ValueError, "shard: the part must be an integer >= 1"),
        ({"shard": (5, 4)}, ValueError, "shard: the part 5 is out of range 1 to 4"),
        ({"shard": "1/4"}, TypeError, "shard must be (part, count)"),
        ({"parts": 2}, TypeError, "parts= cuts a sweep on a Dask cluster into parts: it needs client="),
    ],
)
def test_bad_shards_and_parts(kwargs, error, message):
    with pytest.raises(error) as caught:
        tt.sweep(lists={"mu": [0.1]}, **kwargs)
    assert message in str(caught.value)


def test_client_without_dask_installed_says_what_to_install(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    with pytest.raises(ImportError, match=r"needs dask.distributed: pip install distributed"):
        tt.sweep(lists={"mu": [0.1]}, client=object())


def test_a_body_named_with_spaces_or_slashes_sweeps(workspace):
    text = (workspace / "examples" / "bodies" / "coulomb-top.body").read_text()
    plain = tt.sweep(tt.Body.from_description(text, name="coulomb-top"), lists={"mu_c": [0, 0.1]}, t_end=1.0)
    for name in ("my top", "tops/coulomb", ""):
        swept = tt.sweep(tt.Body.from_description(text, name=name), lists={"mu_c": [0, 0.1]}, t_end=1.0)
        assert list(swept["class"]) == list(plain["class"]), name
        assert np.array_equal(swept.theta_final, plain.theta_final, equal_nan=True), name
