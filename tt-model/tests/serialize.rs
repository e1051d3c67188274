//! `serde::Serialize` (feature `serde`): the states, the options and what a
//! run gives, checked key by key through `serde_json`.
#![cfg(feature = "serde")]

use serde_json::{Value, json};
use tt_model::simulate::{Options, StopReason, VectorEquations, simulate};
use tt_model::{EulerState, TippeTop, VectorState};

fn top() -> TippeTop {
    TippeTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 3.008e-6,
        I3: 3.2e-6,
        mu: 0.3,
    }
}

fn to_value<T: serde::Serialize>(value: &T) -> Value {
    serde_json::to_value(value).expect("serializable")
}

#[test]
fn states_are_objects_of_their_coordinates() {
    let s = EulerState {
        theta: 0.1,
        theta_dot: 0.2,
        phi_dot: 0.3,
        omega3: 155.0,
        nu_x: 0.5,
        nu_y: 0.6,
    };
    assert_eq!(
        serde_json::to_string(&s).unwrap(),
        r#"{"theta":0.1,"theta_dot":0.2,"phi_dot":0.3,"omega3":155.0,"nu_x":0.5,"nu_y":0.6}"#
    );
    let v = VectorState::from_slice(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    assert_eq!(
        to_value(&v),
        json!({"L_x": 1.0, "L_y": 2.0, "L_z": 3.0, "e3_x": 4.0, "e3_y": 5.0, "e3_z": 6.0,
               "r_dot_x": 7.0, "r_dot_y": 8.0})
    );
}

#[test]
fn options_and_stop_reasons() {
    assert_eq!(
        to_value(&Options::default()),
        json!({"t_end": 12.0, "rtol": 1e-10, "atol": 1e-12, "dt": 0.01, "method": "dop853",
               "max_steps": 10_000_000})
    );
    assert_eq!(
        to_value(&StopReason::Completed),
        json!({"kind": "completed"})
    );
    let lift_off = StopReason::LiftOff {
        t: 1.5,
        state: vec![0.1, 0.2],
    };
    assert_eq!(
        to_value(&lift_off),
        json!({"kind": "lift_off", "t": 1.5, "state": [0.1, 0.2]})
    );
    // the tag is the documented kind, for every variant that has one
    let underflow = StopReason::StepSizeUnderflow {
        t: 2.0,
        state: vec![],
    };
    assert_eq!(to_value(&underflow)["kind"], underflow.kind());
}

#[test]
fn an_outcome_serializes_with_its_samples_and_monitors() {
    let options = Options {
        t_end: 0.02,
        ..Options::default()
    };
    let start = EulerState {
        omega3: 155.0,
        ..EulerState::default()
    };
    let outcome = simulate(&VectorEquations::new(top()), start, &options).unwrap();
    let value = to_value(&outcome);
    let keys: Vec<&str> = value
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    for key in [
        "samples",
        "first",
        "last",
        "stop",
        "theta_crosses_half_pi",
        "stats",
        "monitors",
    ] {
        assert!(keys.contains(&key), "{key} in {keys:?}");
    }
    assert_eq!(value["stop"], json!({"kind": "completed"}));
    assert_eq!(value["samples"].as_array().unwrap().len(), 3);
    let first = &value["first"];
    assert_eq!(first["t"], json!(0.0));
    assert_eq!(
        first["euler_state"]["omega3"],
        json!(outcome.first.euler_state.omega3)
    );
    // upright: phi_dot is not defined (NaN), written as null
    assert!(outcome.first.euler_state.phi_dot.is_nan());
    assert_eq!(first["euler_state"]["phi_dot"], Value::Null);
    assert_eq!(first["y"].as_array().unwrap().len(), 8);
    assert_eq!(first["jellett"], json!(outcome.first.jellett.unwrap()));
    assert_eq!(
        value["monitors"]["axis_norm_deviation"],
        json!(outcome.monitors.axis_norm_deviation.unwrap())
    );
    assert_eq!(
        value["stats"]["accepted_steps"],
        json!(outcome.stats.accepted_steps)
    );
}
