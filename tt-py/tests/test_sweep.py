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
