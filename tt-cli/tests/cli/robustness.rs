//! Property tests of the readers of user input: `tt eval`'s JSON lines and the
//! `--param`/`--init` parsers of `tt simulate`. On arbitrary input they never
//! panic, and every bad input gets an answer in the error format: a line
//! `{"error": "line N: ..."}` for `tt eval`, a message and exit status 2 for
//! the command line.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use serde_json::{Map, Value};

use clap::Parser;
use tt::cli::{Cli, Command};
use tt_app::eval::eval_stream;
use tt_app::inputs::{parse_key_value, parse_positive};
use tt_app::registry::BodyName;
use tt_app::simulate::simulate_command;
use tt_app::transcript::{Answer, check};
use tt_model::simulate::StopReason;
use tt_model::{
    ContactBody, EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop,
    SpinningEgg, TippeTop,
};

/// The parameter and state names of `body`.
fn names(body: BodyName) -> (&'static [&'static str], &'static [&'static str]) {
    match body {
        BodyName::TippeTop => (TippeTop::PARAMETERS, TippeTop::STATE),
        BodyName::GlidingHst => (GlidingHst::PARAMETERS, GlidingHst::STATE),
        BodyName::EccentricCylinder => (EccentricCylinder::PARAMETERS, EccentricCylinder::STATE),
        BodyName::RollingTippeTop => (RollingTippeTop::PARAMETERS, RollingTippeTop::STATE),
        BodyName::SpinningEgg => (SpinningEgg::PARAMETERS, SpinningEgg::STATE),
        BodyName::EulerDisk => (EulerDisk::PARAMETERS, EulerDisk::STATE),
        BodyName::EulerDiskGliding => (EulerDiskGliding::PARAMETERS, EulerDiskGliding::STATE),
    }
}

/// The output names of `body`.
fn outputs(body: BodyName) -> &'static [&'static str] {
    match body {
        BodyName::TippeTop => TippeTop::OUTPUTS,
        BodyName::GlidingHst => GlidingHst::OUTPUTS,
        BodyName::EccentricCylinder => EccentricCylinder::OUTPUTS,
        BodyName::RollingTippeTop => RollingTippeTop::OUTPUTS,
        BodyName::SpinningEgg => SpinningEgg::OUTPUTS,
        BodyName::EulerDisk => EulerDisk::OUTPUTS,
        BodyName::EulerDiskGliding => EulerDiskGliding::OUTPUTS,
    }
}

/// Runs the evaluator on `input` and checks the answer format
/// ([`tt_app::transcript::check`]), that good answers have the output names of a
/// body, and that the summary agrees. Returns the answers, with their line numbers.
fn evaluate(
    input: &[u8],
    default: Option<BodyName>,
) -> Result<Vec<(usize, Answer)>, TestCaseError> {
    let mut out = Vec::new();
    let summary = eval_stream(default, input, &mut out).expect("writing to a Vec cannot fail");
    let text = String::from_utf8(out).expect("the answers are UTF-8");
    let answers = check(input, &text).map_err(TestCaseError::fail)?;
    let mut bad = 0;
    for (_, answer) in &answers {
        match answer {
            Answer::Error(_) => bad += 1,
            Answer::Outputs(object) => {
                // serde_json's map sorts its keys: compare as sets
                let keys: Vec<&str> = object.keys().map(String::as_str).collect();
                prop_assert!(
                    BodyName::ALL
                        .into_iter()
                        .any(|b| sorted(outputs(b)) == keys),
                    "{:?} are not the outputs of a body",
                    keys
                );
            }
        }
    }
    prop_assert_eq!(summary.answered, answers.len());
    prop_assert!(!summary.output_closed);
    prop_assert_eq!(summary.bad, bad);
    prop_assert_eq!(summary.exit_code(), if bad > 0 { 2 } else { 0 });
    Ok(answers)
}

/// `names`, sorted.
fn sorted(names: &[&'static str]) -> Vec<&'static str> {
    let mut names = names.to_vec();
    names.sort_unstable();
    names
}

fn body_name() -> impl Strategy<Value = BodyName> {
    prop::sample::select(BodyName::ALL.to_vec())
}

/// Keys that the readers know, and others.
fn key() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec![
            "params",
            "state",
            "body",
            "m",
            "g",
            "R",
            "alpha",
            "I1",
            "I3",
            "a",
            "b",
            "h",
            "I",
            "mu",
            "l",
            "theta",
            "theta_dot",
            "phi_dot",
            "omega3",
            "nu_x",
            "nu_y",
        ])
        .prop_map(str::to_string),
        any::<String>(),
    ]
}

/// Any JSON number, including ones that do not fit an f64 once written out.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("JSON has no NaN or infinity", |v| v.is_finite()),
        -10.0..10.0f64,
        Just(0.0),
    ]
}

/// An arbitrary JSON value, with the readers' keys in its objects.
fn json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        number().prop_map(Value::from),
        any::<i64>().prop_map(Value::from),
        any::<String>().prop_map(Value::String),
        body_name().prop_map(|b| Value::String(b.name().to_string())),
    ];
    leaf.prop_recursive(3, 24, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
            prop::collection::vec((key(), inner), 0..6)
                .prop_map(|members| Value::Object(members.into_iter().collect::<Map<_, _>>())),
        ]
    })
}

/// A valid request for `body`: paper-like parameters and a state away from
/// the Euler-angle singularity, inside the body's domain.
fn valid_request(body: BodyName) -> impl Strategy<Value = Value> {
    let (parameters, state) = names(body);
    let params = prop::collection::vec(0.1..1.0f64, parameters.len());
    let coordinates = prop::collection::vec(-1.0..1.0f64, state.len());
    (params, coordinates).prop_map(move |(p, s)| {
        let scale = |name: &str, u: f64| match name {
            "m" => 0.02 * (1.0 + u),
            "g" => 9.81,
            "R" | "l" | "a" => 0.02 * (1.0 + u),
            // the egg: prolate (b >= a), its centre of mass inside (h < a)
            "b" => 0.04 * (1.0 + u),
            "h" => 0.01 * u,
            "alpha" => 0.3 * u,
            "I1" => 3.0e-6,
            "I3" | "I" => 3.2e-6 * (0.5 + u),
            _ => u,
        };
        let params: Map<String, Value> = parameters
            .iter()
            .zip(&p)
            .map(|(n, &u)| (n.to_string(), Value::from(scale(n, u))))
            .collect();
        let state: Map<String, Value> = state
            .iter()
            .zip(&s)
            .map(|(n, &u)| {
                let v = match *n {
                    // the gliding top's centre of mass is above its tip only for theta < pi/2
                    "theta" if body == BodyName::GlidingHst => 0.9 + 0.6 * u,
                    "theta" => 1.5 + 1.2 * u,
                    "omega3" => 150.0 * u,
                    _ => u,
                };
                (n.to_string(), Value::from(v))
            })
            .collect();
        serde_json::json!({"params": params, "state": state, "body": body.name()})
    })
}

/// One change to a valid request.
#[derive(Debug, Clone)]
enum Mutation {
    /// Remove the `index`-th key of a section (params, state or the line).
    Remove(usize, usize),
    /// Replace the `index`-th value of a section by any JSON value.
    Replace(usize, usize, Value),
    /// Add a member to a section.
    Add(usize, String, Value),
    /// Write the `index`-th value of a section as this number text (e.g. 1e999).
    RawNumber(usize, usize, String),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let section = 0..3usize;
    let index = 0..8usize;
    prop_oneof![
        (section.clone(), index.clone()).prop_map(|(s, i)| Mutation::Remove(s, i)),
        (section.clone(), index.clone(), json()).prop_map(|(s, i, v)| Mutation::Replace(s, i, v)),
        (section.clone(), key(), json()).prop_map(|(s, k, v)| Mutation::Add(s, k, v)),
        (
            section,
            index,
            "-?[0-9]{1,3}(\\.[0-9]{0,3})?([eE][+-]?[0-9]{1,4})?"
        )
            .prop_map(|(s, i, t)| Mutation::RawNumber(s, i, t)),
    ]
}

/// The placeholder a raw number text replaces after serialisation.
const RAW: &str = "__raw_number__";

/// The params (0), state (1) or the whole line (2) of a request, if it is an object.
fn section(request: &mut Value, s: usize) -> Option<&mut Map<String, Value>> {
    match s {
        0 => request.get_mut("params")?.as_object_mut(),
        1 => request.get_mut("state")?.as_object_mut(),
        _ => request.as_object_mut(),
    }
}

/// Applies `m` to `request` and writes the line; a raw number is spliced into the text.
fn mutated_line(mut request: Value, m: &Mutation) -> String {
    let mut raw = None;
    let replacement = match m {
        Mutation::Replace(s, i, v) => Some((*s, *i, v.clone())),
        Mutation::RawNumber(s, i, text) => {
            raw = Some(text.clone());
            Some((*s, *i, Value::String(RAW.to_string())))
        }
        _ => None,
    };
    match m {
        Mutation::Remove(s, i) => {
            if let Some(map) = section(&mut request, *s)
                && let Some(k) = map.keys().nth(i % map.len().max(1)).cloned()
            {
                map.remove(&k);
            }
        }
        Mutation::Add(s, k, v) => {
            if let Some(map) = section(&mut request, *s) {
                map.insert(k.clone(), v.clone());
            }
        }
        Mutation::Replace(..) | Mutation::RawNumber(..) => {}
    }
    if let Some((s, i, value)) = replacement
        && let Some(map) = section(&mut request, s)
    {
        let n = map.len().max(1);
        if let Some(slot) = map.values_mut().nth(i % n) {
            *slot = value;
        }
    }
    let text = serde_json::to_string(&request).expect("a Value serialises");
    match raw {
        Some(number) => text.replacen(&format!("\"{RAW}\""), &number, 1),
        None => text,
    }
}

/// The runner's settings: `cases` per property from a fixed seed, so that
/// every run checks the same inputs (a failure names its input; nothing is
/// written to disk).
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(0x7117_7e55),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config(512))]

    /// Any bytes at all: no panic, one well-formed answer per non-blank line.
    #[test]
    fn eval_answers_any_bytes(input in prop::collection::vec(any::<u8>(), 0..300), default in prop::option::of(body_name())) {
        evaluate(&input, default)?;
    }

    /// Any text, lines included.
    #[test]
    fn eval_answers_any_text(input in any::<String>(), default in prop::option::of(body_name())) {
        evaluate(input.as_bytes(), default)?;
    }

    /// Any JSON values, one per line.
    #[test]
    fn eval_answers_any_json(values in prop::collection::vec(json(), 1..6), default in prop::option::of(body_name())) {
        let input: String = values.iter().map(|v| format!("{v}\n")).collect();
        evaluate(input.as_bytes(), default)?;
    }

    /// A valid request is answered with the body's outputs; one change to it
    /// is answered with outputs or an error line, never a panic or a bad line.
    #[test]
    fn eval_answers_near_valid_requests(
        (body, request) in body_name().prop_flat_map(|b| (Just(b), valid_request(b))),
        mutations in prop::collection::vec(mutation(), 1..3),
    ) {
        let good = serde_json::to_string(&request).expect("serialises");
        let answers = evaluate(format!("{good}\n").as_bytes(), None)?;
        let Answer::Outputs(object) = &answers[0].1 else {
            return Err(TestCaseError::fail(format!("a valid line was refused: {good} -> {:?}", answers[0].1)));
        };
        let keys: Vec<&str> = object.keys().map(String::as_str).collect();
        prop_assert_eq!(keys, sorted(outputs(body)));
        let mut lines = String::new();
        let mut current = request;
        for m in &mutations {
            let line = mutated_line(current.clone(), m);
            if let Ok(next) = serde_json::from_str::<Value>(&line) {
                current = next;
            }
            lines.push_str(&line);
            lines.push('\n');
        }
        evaluate(lines.as_bytes(), None)?;
    }

    /// A valid request with one of its keys (of the line, its params or its
    /// state) written a second time is an error that names the key.
    #[test]
    fn eval_refuses_a_key_twice(
        (body, request) in body_name().prop_flat_map(|b| (Just(b), valid_request(b))),
        s in 0..3usize,
        index in 0..8usize,
        value in json(),
    ) {
        let (line, message) = repeated_key(&request, s, index, &value);
        let answers = evaluate(format!("{line}\n").as_bytes(), Some(body))?;
        prop_assert_eq!(&answers[0].1, &Answer::Error(message), "{}", line);
    }

    /// Lines of other whitespace than ASCII space, tab and CR, and lines
    /// with a byte-order mark, are answered (with an error), each in its place.
    #[test]
    fn eval_answers_odd_whitespace_and_byte_order_marks(
        pieces in prop::collection::vec(prop::sample::select(vec![
            "", " ", "\t", "\r", "\u{c}", "\u{b}", "\u{a0}", "\u{2028}", "\u{2029}", "\u{3000}", "\u{feff}", "{}",
        ]), 0..12),
        default in prop::option::of(body_name()),
    ) {
        let input: String = pieces.concat().replace("{}", "{}\n");
        let answers = evaluate(input.as_bytes(), default)?;
        for (number, answer) in &answers {
            let line = input.split('\n').nth(number - 1).expect("the line is there");
            prop_assert!(matches!(answer, Answer::Error(_)), "{:?}", line);
            if line.starts_with('\u{feff}') {
                prop_assert_eq!(
                    answer,
                    &Answer::Error("starts with a UTF-8 byte-order mark (U+FEFF); remove it".to_string())
                );
            }
        }
    }

    /// `--param`/`--init`: any text gives a finite value under a trimmed,
    /// non-empty key, or a message.
    #[test]
    fn key_value_parser_answers_any_text(text in any::<String>()) {
        match parse_key_value(&text) {
            Ok((key, value)) => {
                prop_assert!(value.is_finite());
                prop_assert!(!key.is_empty() && key.trim() == key);
                let (given, _) = text.split_once('=').expect("a pair has a '='");
                prop_assert_eq!(given.trim(), key.as_str());
            }
            Err(message) => prop_assert!(!message.is_empty()),
        }
    }

    /// `KEY=NUMBER` is read exactly when the number is finite.
    #[test]
    fn key_value_parser_reads_numbers(key in "[A-Za-z_][A-Za-z0-9_]{0,6}", value in any::<f64>(), pad in " {0,2}") {
        let parsed = parse_key_value(&format!("{pad}{key}{pad}={pad}{value}{pad}"));
        if value.is_finite() {
            prop_assert_eq!(parsed, Ok((key, value)));
        } else {
            prop_assert!(parsed.is_err());
        }
    }

    /// The positive-number options.
    #[test]
    fn positive_parser_answers_any_text(text in any::<String>()) {
        match parse_positive(&text) {
            Ok(v) => prop_assert!(v.is_finite() && v > 0.0),
            Err(message) => prop_assert!(!message.is_empty()),
        }
    }

    /// The whole command line with arbitrary --param/--init/--t-end values:
    /// parsed, or refused by clap with exit status 2.
    #[test]
    fn command_line_answers_any_values(param in any::<String>(), init in any::<String>(), t_end in any::<String>()) {
        let args = [
            "tt".to_string(),
            "simulate".to_string(),
            format!("--param={param}"),
            format!("--init={init}"),
            format!("--t-end={t_end}"),
        ];
        if let Err(e) = Cli::try_parse_from(args) {
            prop_assert_eq!(e.exit_code(), 2, "{}", e);
        }
    }
}

/// Any pair of a parameter or coordinate name (or another key) and a finite value.
fn assignment(body: BodyName) -> impl Strategy<Value = (bool, String, f64)> {
    let (parameters, state) = names(body);
    let known: Vec<String> = parameters
        .iter()
        .chain(state)
        .map(|s| s.to_string())
        .collect();
    (
        any::<bool>(),
        prop_oneof![4 => prop::sample::select(known), 1 => "[a-z_]{1,5}"],
        prop_oneof![
            number(),
            -1.0e3..1.0e3f64,
            (-8i32..8).prop_map(|e| 10f64.powi(e)),
        ],
    )
}

proptest! {
    #![proptest_config(config(48))]

    /// `tt simulate` with arbitrary finite parameters and initial values (a
    /// short run): a result whose samples are finite and whose CSV holds only
    /// finite numbers or empty fields, or a usage error (exit status 2) with
    /// a message. Never a panic.
    #[test]
    fn simulate_answers_any_parameters(
        (body, assignments) in body_name().prop_flat_map(|b| (Just(b), prop::collection::vec(assignment(b), 0..4))),
    ) {
        let mut args = vec!["tt".to_string(), "simulate".to_string(), format!("--body={}", body.name())];
        for (is_param, key, value) in &assignments {
            let flag = if *is_param { "param" } else { "init" };
            args.push(format!("--{flag}={key}={value}"));
        }
        // a body whose time scale is far below the run's (g = 1e113) takes
        // every step it may: keep that to a test's budget
        args.extend(["--t-end=0.05".to_string(), "--dt=0.01".to_string(), "--max-steps=100000".to_string()]);
        let folder = tempfile::tempdir().map_err(|e| TestCaseError::fail(e.to_string()))?;
        let csv = folder.path().join("run.csv");
        args.push(format!("--output={}", csv.display()));
        let cli = Cli::try_parse_from(&args).map_err(|e| TestCaseError::fail(format!("{args:?}: {e}")))?;
        let Command::Simulate(simulate) = cli.command else {
            return Err(TestCaseError::fail("not the simulate command"));
        };
        match simulate_command(&simulate.request()) {
            Ok(simulation) => {
                let undefined_at_end = matches!(simulation.outcome.stop, StopReason::InvalidModel { .. });
                for (i, sample) in simulation.plot_samples.iter().enumerate() {
                    prop_assert!(sample.y.iter().all(|v| v.is_finite()), "{:?}", sample.y);
                    prop_assert!(sample.energy.is_finite());
                    // g_n is not defined where its denominator vanishes, at the stop
                    let last = i + 1 == simulation.plot_samples.len();
                    prop_assert!(sample.g_n.is_finite() || (last && undefined_at_end), "{:?}", sample);
                }
                let text = std::fs::read_to_string(&csv).map_err(|e| TestCaseError::fail(e.to_string()))?;
                let mut lines = text.lines();
                let width = lines.next().map_or(0, |header| header.split(',').count());
                for line in lines {
                    let fields: Vec<&str> = line.split(',').collect();
                    prop_assert_eq!(fields.len(), width, "{}", line);
                    for field in fields.iter().filter(|f| !f.is_empty()) {
                        let value: f64 = field.parse().map_err(|_| TestCaseError::fail(format!("{field:?} in {line}")))?;
                        prop_assert!(value.is_finite(), "{}", line);
                    }
                }
            }
            Err(e) => {
                prop_assert_eq!(e.exit_code(), 2, "{}", e);
                prop_assert!(!e.to_string().is_empty());
            }
        }
    }
}

/// `request` written with the `index`-th key of section `s` (params, state or
/// the line) given a second time, with `value`; and the error message that
/// names the key.
fn repeated_key(request: &Value, s: usize, index: usize, value: &Value) -> (String, String) {
    let mut request = request.clone();
    let map = section(&mut request, s).expect("a valid request has its sections");
    let key = map.keys().nth(index % map.len()).expect("a key").clone();
    let member = format!("{}:{},", Value::from(key.as_str()), value);
    let message = match s {
        0 => format!("duplicate params key \"{key}\""),
        1 => format!("duplicate state key \"{key}\""),
        _ => format!("duplicate key \"{key}\""),
    };
    let text = |v: &Value| serde_json::to_string(v).expect("a Value serialises");
    let line = match s {
        0 | 1 => {
            let name = if s == 0 { "params" } else { "state" };
            let inner = text(&request[name]);
            let mut outer = request.clone();
            outer[name] = Value::from("__section__");
            text(&outer).replacen("\"__section__\"", &format!("{{{member}{}", &inner[1..]), 1)
        }
        _ => format!("{{{member}{}", &text(&request)[1..]),
    };
    (line, message)
}
