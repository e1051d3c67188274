"""tt.eval against `tt eval`: the outputs of the same states, bit for bit."""

import json
import subprocess

import numpy as np
import pytest

import tt


def random_states(body, count, seed):
    """Seeded random states near the body's default (angles and rates of a
    spinning body), one row per state."""
    rng = np.random.default_rng(seed)
    defaults = np.array(list(tt.describe(body)["state"].values()))
    spread = np.where(np.abs(defaults) > 1.0, 0.2 * np.abs(defaults), 0.5)
    return defaults + spread * rng.uniform(-1.0, 1.0, size=(count, defaults.size))


@pytest.mark.parametrize("body", ["tippe-top", "spinning-egg", "eccentric-cylinder", "euler-disk-gliding"])
def test_eval_is_the_commands_eval(cli, body):
    info = tt.describe(body)
    params = {name: p["default"] for name, p in info["parameters"].items()}
    states = random_states(body, 50, seed=7)
    lines = [
        json.dumps({"params": params, "state": dict(zip(info["state"], map(float, row)))})
        for row in states
    ]
    done = subprocess.run(
        [str(cli), "eval", "--body", body], input="\n".join(lines) + "\n", capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    answers = [json.loads(line) for line in done.stdout.splitlines()]
    expected = np.array([[answer[name] for name in info["outputs"]] for answer in answers])
    got = tt.eval(body, {}, states)
    assert got.shape == (50, len(info["outputs"]))
    assert np.array_equal(got.view(np.uint64), expected.view(np.uint64))


def test_params_change_the_outputs_and_rows_are_independent():
    states = random_states("tippe-top", 1000, seed=11)
    heavy = tt.eval("tippe-top", {"m": 0.04}, states)
    light = tt.eval("tippe-top", {}, states)
    assert not np.array_equal(heavy, light)
    # a row's outputs do not depend on the other rows, nor on the array's layout
    assert np.array_equal(tt.eval("tippe-top", {}, states[::-1]), light[::-1])
    assert np.array_equal(tt.eval("tippe-top", {}, np.asfortranarray(states)), light)
    assert np.array_equal(tt.eval("tippe-top", {}, states[17:18]), light[17:18])


def test_integer_arrays_are_taken_as_numbers():
    states = np.array([[1, 0, 2, 155, 0, 0]])
    assert np.array_equal(tt.eval("tippe-top", {}, states), tt.eval("tippe-top", {}, states.astype(float)))
