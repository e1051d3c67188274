"""Every bad input is a Python exception with the command's message, never a
crash of the interpreter."""

import math

import numpy as np
import pytest

import tt


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        ({"body": "tippe_top"}, ValueError, 'unknown body "tippe_top"; expected one of tippe-top'),
        ({"params": {"mass": 1.0}}, ValueError,
         'unknown param key "mass" for tippe-top; expected one of m, g, R, alpha, I1, I3, mu'),
        ({"init": {"psi": 1.0}}, ValueError, 'unknown init key "psi" for tippe-top'),
        ({"params": {"mu": math.nan}}, ValueError, "params: the value of mu is not finite"),
        ({"params": {"I1": -1.0}}, ValueError, "bad parameters"),
        ({"rtol": -1e-10}, ValueError, 'rtol: must be a finite number > 0, got "-0.0000000001"'),
        ({"rtol": 1e-17}, ValueError, "rtol"),
        ({"dt": math.inf}, ValueError, "dt: must be a finite number > 0"),
        ({"method": "rk4"}, ValueError, 'unknown method "rk4"; expected one of dop853, radau5'),
        ({"form": "lagrange"}, ValueError, 'unknown form "lagrange"; expected one of vector, euler'),
        ({"body": "eccentric-cylinder", "form": "vector"}, ValueError,
         "--form vector: the eccentric-cylinder has only the Euler form"),
        ({"max_steps": 0}, ValueError, "max_steps must be an integer >= 1"),
        ({"params": [("mu", 0.3)]}, TypeError, "params must be a dict"),
        ({"params": {"mu": "0.3"}}, TypeError, "params['mu'] must be a number, not str"),
        ({"init": {1: 0.3}}, TypeError, "the keys must be names"),
        ({"t_end": "12"}, TypeError, "t_end must be a number, not str"),
        ({"body": 3}, TypeError, "body must be a body's name"),
    ],
)
def test_bad_arguments_of_simulate(kwargs, error, message):
    with pytest.raises(error) as caught:
        tt.simulate(**kwargs)
    assert message in str(caught.value)


def test_a_run_that_stops_early_raises_with_what_was_computed():
    # spun so hard that the top leaves the plane in its first milliseconds
    with pytest.raises(tt.SimulationStopped, match="leaves the plane") as caught:
        tt.simulate(init={"theta_dot": 400.0})
    run = caught.value.run
    assert run.stop == "lift_off" and not run.completed
    assert len(run) >= 2 and np.all(np.isfinite(run.t))
    assert run.events["stop"] == run.t[-1]
    unchecked = tt.simulate(init={"theta_dot": 400.0}, check=False)
    assert unchecked.stop == "lift_off"
    assert np.array_equal(unchecked.theta, run.theta)


def test_an_untrusted_run_raises_unless_unchecked():
    # an atol far above the scale of L (|L| ~ 5e-4): the Jellett integral drifts
    with pytest.raises(tt.UntrustedResult, match="Jellett") as caught:
        tt.simulate(atol=1e-4)
    assert not caught.value.run.trusted
    assert caught.value.run.completed
    run = tt.simulate(atol=1e-4, check=False)
    assert run.outcome["warnings"]


def test_a_bad_description_is_a_located_diagnostic():
    text = "parameters = (R = 0.02 [m], mu = 0.3 [s/m], m = 0.02 [kg], g = 9.81 [m/s^2], I1 = 3e-6 [kg m^2], I3 = 3.2e-6 [kg m^2])\n" \
           "contact = R * (alpah * e3 - ez)\ninertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n"
    with pytest.raises(tt.BodyFileError) as caught:
        tt.Body.from_description(text, name="typo")
    message = str(caught.value)
    assert "unknown symbol `alpah`" in message
    assert "<typo>:2:" in message and "^" in message
    assert isinstance(caught.value, ValueError)
    with pytest.raises(TypeError):
        tt.Body.from_description(b"contact = R", name="bytes")


@pytest.mark.parametrize(
    "states, error, message",
    [
        (np.zeros(6), ValueError, "states must be 2-D"),
        (np.zeros((2, 5)), ValueError, "states has 5 columns; the tippe-top has 6 state coordinates"),
        (np.zeros((2, 6, 1)), ValueError, "got 3 dimensions"),
        (np.array([[0.1, 0, 0, 155, 0, 0], [0.1, 0, math.nan, 155, 0, 0]]), ValueError, "row 1: phi_dot is not finite"),
        (np.array([["a"] * 6]), TypeError, "states must be an array of numbers"),
        ([[0.1, 0, 0, 155, 0, None]], TypeError, "states must be an array of numbers"),
    ],
)
def test_bad_arrays_of_eval(states, error, message):
    with pytest.raises(error) as caught:
        tt.eval("tippe-top", {}, states)
    assert message in str(caught.value)


def test_eval_refuses_a_state_where_the_model_is_not_defined():
    # the Euler form of the egg is singular on its axis (theta = 0)
    with pytest.raises(ValueError, match="row 0: the model is not defined at this state"):
        tt.eval("spinning-egg", {}, np.array([[0.0, 0.0, 80.0, 80.0, 0.0, 0.0]]))


def test_eval_and_describe_name_the_body():
    with pytest.raises(ValueError, match='unknown body "egg"'):
        tt.eval("egg", {}, np.zeros((1, 6)))
    with pytest.raises(ValueError, match='unknown body "egg"'):
        tt.describe("egg")
    with pytest.raises(ValueError, match="unknown param key"):
        tt.eval("tippe-top", {"mass": 1}, np.zeros((1, 6)))
