"""tt.simulate against `tt simulate`: the same columns, bit for bit, and
what a run says of itself."""

import csv
import math
import subprocess

import numpy as np
import pytest

import tt


def read_csv(path):
    """The CSV's columns as float arrays, NaN for an empty field (as pandas reads it)."""
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    header, body = rows[0], rows[1:]
    return header, {
        name: np.array([float(row[i]) if row[i] else math.nan for row in body])
        for i, name in enumerate(header)
    }


def assert_bitwise_equal(a, b, name):
    assert a.shape == b.shape, name
    assert np.array_equal(np.isnan(a), np.isnan(b)), name
    finite = ~np.isnan(a)
    # compared as bit patterns: equal numbers, not close ones
    assert np.array_equal(a[finite].view(np.uint64), b[finite].view(np.uint64)), name


def cli_run(cli, tmp_path, *args):
    out = tmp_path / "run.csv"
    done = subprocess.run([str(cli), "simulate", *args, "--output", str(out)], capture_output=True, text=True)
    return done, out


def test_the_default_inversion_is_the_commands_csv_bit_for_bit(cli, tmp_path):
    done, out = cli_run(cli, tmp_path)
    assert done.returncode == 0, done.stderr
    header, expected = read_csv(out)
    run = tt.simulate()
    assert run.names == header
    assert len(run) == 1201
    for name in header:
        assert_bitwise_equal(run[name], expected[name], name)
    # and the run inverts, as the command's summary says
    assert run.completed and run.trusted
    assert 5.0 < run.events["theta_crosses_half_pi"] < 7.0
    assert run.theta[-1] > 3.0


@pytest.mark.parametrize(
    "body, args, kwargs",
    [
        ("spinning-egg", [], {}),
        ("eccentric-cylinder", ["--t-end", "3"], {"t_end": 3.0}),
        ("tippe-top", ["--form", "euler", "--t-end", "2", "--param", "mu=0.5", "--init", "theta=0.3"],
         {"form": "euler", "t_end": 2.0, "params": {"mu": 0.5}, "init": {"theta": 0.3}}),
        ("gliding-hst", ["--method", "radau5", "--t-end", "1", "--dt", "0.05"],
         {"method": "radau5", "t_end": 1.0, "dt": 0.05}),
    ],
)
def test_other_bodies_and_options_are_the_commands_too(cli, tmp_path, body, args, kwargs):
    done, out = cli_run(cli, tmp_path, "--body", body, *args)
    assert done.returncode in (0, 3, 4), done.stderr
    header, expected = read_csv(out)
    run = tt.simulate(body, check=False, **kwargs)
    assert run.names == header
    for name in header:
        assert_bitwise_equal(run[name], expected[name], name)


def test_a_described_body_is_the_commands_body_file(cli, tmp_path, workspace):
    path = workspace / "examples" / "bodies" / "egg.body"
    done, out = cli_run(cli, tmp_path, "--body-file", str(path), "--t-end", "2")
    assert done.returncode == 0, done.stderr
    header, expected = read_csv(out)
    egg = tt.Body.from_description(path.read_text(), name="egg")
    assert egg.parameters["a"] == 0.02
    run = tt.simulate(egg, t_end=2.0)
    assert run.body == "egg"
    assert run.names == header
    for name in header:
        assert_bitwise_equal(run[name], expected[name], name)


def test_the_run_carries_its_inputs_outcome_and_report():
    run = tt.simulate(t_end=0.5, params={"mu": 0.4}, init={"omega3": 120.0})
    assert run.parameters["mu"] == 0.4
    assert run.initial_state["omega3"] == 120.0
    assert run.options["t_end"] == 0.5
    assert run.outcome["stop"] == "completed" and run.stop == "completed"
    assert run.summary["accepted_steps"] > 0
    assert run.report.startswith("tippe-top from t = 0 to 0.5 s")
    assert run.monitors["jellett_drift"] < 1e-9
    assert run.events == {"theta_crosses_half_pi": None, "stop": None}
    # the arrays are the run's: read-only
    with pytest.raises(ValueError):
        run.theta[0] = 1.0
    with pytest.raises(AttributeError, match="no column 'thetta'"):
        run.thetta


def test_to_pandas_has_every_column_in_order():
    pandas = pytest.importorskip("pandas")
    run = tt.simulate(t_end=0.2)
    frame = run.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == run.names
    assert np.array_equal(frame["g_n"].to_numpy(), run.g_n)


def test_every_body_is_described_and_runs():
    for name in tt.bodies():
        info = tt.describe(name)
        assert info["name"] == name
        assert all(p["default"] is not None and p["unit"] for p in info["parameters"].values()), name
        run = tt.simulate(name, t_end=0.1, check=False)
        assert run.body == name
        assert len(run) >= 2
        for column in ("t", "theta", "energy", "g_n"):
            assert np.isfinite(run[column][0]), (name, column)
    assert tt.describe("tippe-top")["conserved"] == ["jellett"]


def test_runs_of_one_description_are_those_of_fresh_bodies(workspace):
    # the first run builds the body, the next take its machine code with their
    # own parameters: the numbers must be those of a body made for them
    text = (workspace / "examples" / "bodies" / "egg.body").read_text()
    egg = tt.Body.from_description(text, name="egg")
    tt.simulate(egg, t_end=0.5, params={"mu": 0.2})
    again = tt.simulate(egg, t_end=0.5, params={"mu": 0.4, "m": 0.06})
    fresh = tt.simulate(tt.Body.from_description(text, name="egg"), t_end=0.5, params={"mu": 0.4, "m": 0.06})
    assert again.parameters == fresh.parameters
    for name in fresh.names:
        assert_bitwise_equal(again[name], fresh[name], name)
    with pytest.raises(ValueError, match="bad parameters"):
        tt.simulate(egg, params={"a": -1.0})
