//! Body files (`--body-file`) against the compiled bodies: each built-in
//! body's file is made from the compiled body itself (its `description()`,
//! `PARAMETERS` and `tt simulate`'s defaults), read and derived at run time,
//! and its interpreted equations compared with the compiled ones.
//!
//! The tolerance is relative, per value: |interpreted - compiled| <= 1e-12
//! max(|compiled|, 1e-300) at 1000 seeded random states per body, for every
//! output (the highest derivatives, g_n, the energy, the Jellett integral, the
//! declared quantities), the right-hand side of both forms, g_n and the energy
//! of the vector form and the domain's conditions. The interpreter does the
//! same operations as the generated Rust, in the same order, so what is found
//! is bitwise equality; the trajectories are compared sample by sample for
//! exact equality.

use crate::support;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use support::{stderr, stdout, temp_path, tt};
use tt_app::registry::BodyName;
use tt_description::file::BodyFile;
use tt_model::interpreted::{Evaluation, InterpretedBody};
use tt_model::simulate::{Dynamics, EulerEquations, Options, VectorEquations, simulate};
use tt_model::{
    ContactBody, EccentricCylinder, EulerDisk, EulerDiskGliding, EulerState, GlidingHst,
    RollingTippeTop, SpinningEgg, TippeTop, VectorForm,
};
use tt_symbolic::Description;

/// The relative tolerance of every comparison.
const TOLERANCE: f64 = 1e-12;

/// The body file of the compiled body `B`, with `body`'s defaults.
fn file_of<B: ContactBody>(body: BodyName) -> (String, BodyFile) {
    let description = Description::parse(B::description()).expect("the description reads");
    let defaults = body.default_parameters();
    let text = tt_description::text::body_file(&description, &|name| {
        defaults.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
    });
    let file = tt_description::file::parse(&text, "builtin.body", &description.name)
        .unwrap_or_else(|d| panic!("{text}\n{d}"));
    (text, file)
}

/// Asserts `a` agrees with `b` within [`TOLERANCE`]; returns whether bitwise equal.
fn agree(what: &str, a: f64, b: f64) -> bool {
    let same = a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    assert!(
        same || (a - b).abs() <= TOLERANCE * b.abs().max(1e-300),
        "{what}: interpreted {a:e}, compiled {b:e}"
    );
    same
}

/// A random state of the Euler form with coordinates `names`.
fn random_state(r: &mut StdRng, names: &[&str]) -> Vec<f64> {
    names
        .iter()
        .map(|name| match *name {
            "theta" => r.random_range(0.15..3.0),
            "theta_dot" => r.random_range(-3.0..3.0),
            "phi_dot" => r.random_range(-20.0..20.0),
            "omega3" => r.random_range(-150.0..150.0),
            _ => r.random_range(-0.5..0.5),
        })
        .collect()
}

/// Compares the file's body with `B` at 1000 states: counts of values compared and bitwise equal.
fn compare_euler<B: ContactBody>(
    body: BodyName,
    seed: u64,
    evaluation: Evaluation,
) -> (BodyFile, B, usize, usize) {
    let (_, file) = file_of::<B>(body);
    let values: Vec<f64> = body.default_parameters().iter().map(|(_, v)| *v).collect();
    let compiled = B::from_parameters(&values).expect("valid defaults");
    let interpreted =
        InterpretedBody::with_evaluation(&file.body, &values, evaluation).expect("valid defaults");
    assert_eq!(interpreted.evaluation(), evaluation, "{}", body.name());
    assert_eq!(interpreted.parameter_names(), B::PARAMETERS);
    assert_eq!(interpreted.state_names(), B::STATE);
    assert_eq!(interpreted.output_names(), B::OUTPUTS);
    assert_eq!(interpreted.domain_conditions(), B::DOMAIN);
    let euler = EulerEquations::new(B::from_parameters(&values).expect("valid"));
    let form = interpreted.euler();
    let mut r = StdRng::seed_from_u64(seed);
    let (mut compared, mut equal) = (0, 0);
    let mut count = |same: bool| {
        compared += 1;
        equal += usize::from(same);
    };
    let n = B::STATE.len();
    for _ in 0..1000 {
        let y = random_state(&mut r, B::STATE);
        let mut out = vec![0.0; B::OUTPUTS.len()];
        compiled.outputs(&y, &mut out);
        for ((name, a), b) in B::OUTPUTS.iter().zip(interpreted.outputs_of(&y)).zip(&out) {
            count(agree(name, a, *b));
        }
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        form.rhs(&y, &mut a);
        euler.rhs(&y, &mut b);
        for (a, b) in a.iter().zip(&b) {
            count(agree("rhs", *a, *b));
        }
        count(agree(
            "g_n",
            form.normal_force(&y),
            compiled.normal_force(&y),
        ));
        count(agree(
            "g_n_denominator",
            form.normal_force_denominator(&y),
            compiled.normal_force_denominator(&y),
        ));
        count(agree("energy", form.energy(&y), compiled.total_energy(&y)));
        let (mut ja, mut jb) = (vec![0.0; n * n], vec![0.0; n * n]);
        assert!(form.jacobian(&y, &mut ja) && compiled.jacobian(&y, &mut jb));
        for (a, b) in ja.iter().zip(&jb) {
            count(agree("jacobian", *a, *b));
        }
        let (mut da, mut db) = (vec![0.0; B::DOMAIN.len()], vec![0.0; B::DOMAIN.len()]);
        form.domain(&y, &mut da);
        compiled.domain(&y, &mut db);
        for (a, b) in da.iter().zip(&db) {
            count(agree("domain", *a, *b));
        }
    }
    (file, compiled, compared, equal)
}

/// The vector form at 1000 states, and a short run of each form.
fn compare_vector<B: VectorForm>(
    body: BodyName,
    seed: u64,
    evaluation: Evaluation,
) -> (usize, usize) {
    let (file, compiled, mut compared, mut equal) = compare_euler::<B>(body, seed, evaluation);
    let values = compiled.parameters();
    let interpreted =
        InterpretedBody::with_evaluation(&file.body, &values, evaluation).expect("valid");
    let form = interpreted.vector().expect("a vector form");
    let vector = VectorEquations::new(B::from_parameters(&values).expect("valid"));
    let mut r = StdRng::seed_from_u64(seed + 1);
    for _ in 0..1000 {
        let e = random_state(&mut r, B::STATE);
        let y = compiled.euler_to_vector(&e);
        let mine = interpreted.euler_to_vector(&e).expect("a vector form");
        for (a, b) in mine.iter().zip(&y) {
            compared += 1;
            equal += usize::from(agree("euler_to_vector", *a, *b));
        }
        let (mut a, mut b) = ([0.0; 8], [0.0; 8]);
        form.rhs(&y, &mut a);
        vector.rhs(&y, &mut b);
        let (mut ja, mut jb) = ([0.0; 64], [0.0; 64]);
        form.jacobian(&y, &mut ja);
        vector.jacobian(&y, &mut jb);
        let mut pairs: Vec<(&str, f64, f64)> = a
            .iter()
            .zip(&b)
            .map(|(a, b)| ("vector rhs", *a, *b))
            .chain(ja.iter().zip(&jb).map(|(a, b)| ("vector jacobian", *a, *b)))
            .collect();
        pairs.push(("vector g_n", form.normal_force(&y), vector.normal_force(&y)));
        pairs.push(("vector energy", form.energy(&y), vector.energy(&y)));
        let (ea, eb) = (
            form.euler_state(&y).to_array(),
            vector.euler_state(&y).to_array(),
        );
        pairs.extend(ea.iter().zip(&eb).map(|(a, b)| ("vector_to_euler", *a, *b)));
        if let (Some(a), Some(b)) = (form.jellett(&y), vector.jellett(&y)) {
            pairs.push(("vector jellett", a, b));
        }
        for (what, a, b) in pairs {
            compared += 1;
            equal += usize::from(agree(what, a, b));
        }
    }
    (compared, equal)
}

#[test]
fn every_builtin_body_read_from_its_file_computes_what_the_compiled_body_computes() {
    // both evaluations: the machine code (the default) and the interpreter
    for evaluation in [Evaluation::Native, Evaluation::Tape] {
        every_builtin_body_agrees(evaluation);
    }
}

/// Each built-in body's file, evaluated as `evaluation` says, against the compiled body.
fn every_builtin_body_agrees(evaluation: Evaluation) {
    let results = [
        (
            "tippe-top",
            compare_vector::<TippeTop>(BodyName::TippeTop, 1, evaluation),
        ),
        (
            "gliding-hst",
            compare_vector::<GlidingHst>(BodyName::GlidingHst, 2, evaluation),
        ),
        (
            "rolling-tippe-top",
            compare_vector::<RollingTippeTop>(BodyName::RollingTippeTop, 3, evaluation),
        ),
        (
            "spinning-egg",
            compare_vector::<SpinningEgg>(BodyName::SpinningEgg, 4, evaluation),
        ),
        (
            "euler-disk",
            compare_vector::<EulerDisk>(BodyName::EulerDisk, 5, evaluation),
        ),
        (
            "euler-disk-gliding",
            compare_vector::<EulerDiskGliding>(BodyName::EulerDiskGliding, 6, evaluation),
        ),
        ("eccentric-cylinder", {
            let (_, _, compared, equal) =
                compare_euler::<EccentricCylinder>(BodyName::EccentricCylinder, 7, evaluation);
            (compared, equal)
        }),
    ];
    for (name, (compared, equal)) in results {
        // what the interpreter is built to give: the compiled arithmetic, bit for bit
        assert_eq!(
            equal, compared,
            "{name} ({evaluation:?}): {equal} of {compared} values bitwise equal"
        );
    }
}

/// A short run of each form, interpreted and compiled: the same samples.
fn same_run<B: VectorForm>(body: BodyName, start: EulerState) {
    let (_, file) = file_of::<B>(body);
    let values: Vec<f64> = body.default_parameters().iter().map(|(_, v)| *v).collect();
    let compiled = B::from_parameters(&values).expect("valid");
    let interpreted = InterpretedBody::new(&file.body, &values).expect("valid");
    let options = Options {
        t_end: 0.2,
        ..Options::default()
    };
    let a = simulate(&interpreted.vector().expect("vector"), start, &options).expect("runs");
    let b = simulate(&VectorEquations::new(compiled), start, &options).expect("runs");
    let compiled = B::from_parameters(&values).expect("valid");
    assert_eq!(a.samples.len(), 21, "{}", body.name());
    assert_eq!(a.samples, b.samples, "{}: vector form", body.name());
    assert_eq!(a.stats.steps(), b.stats.steps());
    let a = simulate(&interpreted.euler(), start, &options).expect("runs");
    let b = simulate(&EulerEquations::new(compiled), start, &options).expect("runs");
    assert_eq!(a.samples, b.samples, "{}: Euler form", body.name());
}

#[test]
fn a_short_run_gives_the_compiled_bodys_samples_exactly() {
    let top = EulerState {
        theta: 0.1,
        omega3: 155.0,
        ..EulerState::default()
    };
    same_run::<TippeTop>(BodyName::TippeTop, top);
    same_run::<GlidingHst>(BodyName::GlidingHst, top);
    let egg = EulerState {
        theta: 1.4,
        phi_dot: 80.0,
        omega3: 80.0 * 1.4f64.cos(),
        ..EulerState::default()
    };
    same_run::<SpinningEgg>(BodyName::SpinningEgg, egg);
    let disk = EulerState {
        theta: 1.0,
        omega3: 20.0,
        ..EulerState::default()
    };
    same_run::<EulerDisk>(BodyName::EulerDisk, disk);
}

/// Writes `text` to a body file of the test `test`.
fn body_file(test: &str, text: &str) -> String {
    let path = temp_path(test, "bad.body");
    std::fs::write(&path, text).expect("write the body file");
    path.display().to_string()
}

/// `tt simulate --body-file` on `text` exits with 2 and points at `line:column`.
fn refused_at(test: &str, text: &str, line: usize, column: usize, message: &str) {
    let path = body_file(test, text);
    let output = tt(&["simulate", "--body-file", &path, "--t-end", "0.01"]);
    let err = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: "), "{err}");
    assert!(
        err.contains(&format!(" --> {path}:{line}:{column}\n")),
        "{err}"
    );
    assert!(err.contains(message), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // the caret is under the offending column of the quoted line
    let caret = err
        .lines()
        .find(|l| l.trim_start().starts_with('|') && l.contains('^'))
        .expect("a caret line");
    let bar = caret.find('|').expect("the gutter");
    assert_eq!(caret.find('^').expect("a caret") - bar - 1, column, "{err}");
}

const SPHERE: &str =
    "parameters = (m = 0.02, g = 9.81, R = 0.02, I1 = 3.2e-6, I3 = 3.2e-6, mu = 0.3)\n";

#[test]
fn an_unknown_key_is_refused_at_the_key() {
    refused_at(
        "unknown-key",
        &format!(
            "{SPHERE}shape = sphere(R)\ninertia = axisymmetric(I1, I3)\nfricton = viscous(mu)\n"
        ),
        4,
        1,
        "unknown key `fricton`",
    );
}

#[test]
fn a_reserved_parameter_name_is_refused_at_the_name() {
    refused_at(
        "reserved",
        "parameters = (m, g, R, I1, I3, mu,\n              theta = 0.1)\nshape = sphere(R), inertia = axisymmetric(I1, I3), friction = viscous(mu)\n",
        2,
        15,
        "a parameter may not be called `theta`",
    );
}

#[test]
fn a_syntax_error_is_refused_where_it_is() {
    refused_at(
        "syntax",
        &format!(
            "{SPHERE}# a sphere\nshape = sphere(R) inertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n"
        ),
        3,
        19,
        "expected `,` or a line break between entries",
    );
    refused_at(
        "syntax-operator",
        &format!(
            "{SPHERE}shape = sphere(R)\ninertia = axisymmetric(I1, I3)\nfriction = viscous(mu * )\n"
        ),
        4,
        25,
        "unexpected end of input, expected an expression",
    );
}

#[test]
fn a_parameter_missing_from_the_list_is_refused_where_it_is_used() {
    refused_at(
        "missing",
        "parameters = (m, g, I1, I3, mu)\nshape = sphere(R)\ninertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n",
        2,
        16,
        "R",
    );
}

#[test]
fn a_negative_default_mass_is_refused_at_its_value() {
    refused_at(
        "negative-mass",
        "parameters = (\n    m = -0.05 [kg]\n    g = 9.81, R = 0.02, I1 = 3.2e-6, I3 = 3.2e-6, mu = 0.3\n)\nshape = sphere(R), inertia = axisymmetric(I1, I3), friction = viscous(mu)\n",
        2,
        9,
        "the default m = -0.05 breaks the rule m > 0",
    );
}

/// The workspace's root, where the examples are.
fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace")
        .to_path_buf()
}

#[test]
fn the_egg_example_runs_end_to_end_and_writes_csv() {
    let csv = temp_path("egg", "egg.csv");
    let egg = root().join("examples/bodies/egg.body");
    let output = tt(&[
        "simulate",
        "--body-file",
        &egg.display().to_string(),
        "--init",
        "theta=1.4",
        "--init",
        "phi_dot=80",
        "--init",
        "omega3=13.6",
        "--t-end",
        "0.5",
        "--output",
        &csv.display().to_string(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(
        stdout(&output).starts_with("egg from t = 0 to 0.5 s"),
        "{}",
        stdout(&output)
    );
    let text = std::fs::read_to_string(&csv).expect("the CSV");
    let mut lines = text.lines();
    assert!(
        lines
            .next()
            .expect("a header")
            .starts_with("t,theta,theta_dot,phi_dot,omega3,nu_x,nu_y,g_n,energy")
    );
    assert_eq!(lines.count(), 51);
}

/// The first data row of the CSV at `path`, by column name.
fn first_row(path: &std::path::Path) -> std::collections::HashMap<String, f64> {
    let text = std::fs::read_to_string(path).expect("the CSV");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let row = lines.next().expect("a first row");
    header
        .iter()
        .zip(row.split(','))
        .filter_map(|(k, v)| Some((k.to_string(), v.parse().ok()?)))
        .collect()
}

#[test]
fn a_run_starts_from_the_files_init_and_init_flags_override_it() {
    let egg = root()
        .join("examples/bodies/egg.body")
        .display()
        .to_string();
    let csv = temp_path("egg-init", "egg.csv");
    let run = |extra: &[&str]| {
        let mut args = vec!["simulate", "--body-file", &egg, "--t-end", "0.02"];
        let path = csv.display().to_string();
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--output", &path]);
        let output = tt(&args);
        assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
        first_row(&csv)
    };
    // the file's init = (theta = 1.4, phi_dot = 80, omega3 = 13.6), the rest 0
    let row = run(&[]);
    for (name, value) in [
        ("theta", 1.4),
        ("theta_dot", 0.0),
        ("phi_dot", 80.0),
        ("omega3", 13.6),
        ("nu_x", 0.0),
        ("nu_y", 0.0),
    ] {
        assert_eq!(row[name], value, "{name}: {row:?}");
    }
    // --init replaces one coordinate, the others stay the file's
    let row = run(&["--init", "theta=1.45"]);
    assert_eq!(
        (row["theta"], row["phi_dot"], row["omega3"]),
        (1.45, 80.0, 13.6)
    );
    // describe shows the file's initial state
    let output = tt(&["describe", "--body-file", &egg]);
    assert!(
        stdout(&output).contains(
            "default (the file's init): theta = 1.4, theta_dot = 0, phi_dot = 80, omega3 = 13.6"
        ),
        "{}",
        stdout(&output)
    );
    // a file without init starts where the tippe top does
    let top = root()
        .join("examples/bodies/coulomb-top.body")
        .display()
        .to_string();
    let path = csv.display().to_string();
    let output = tt(&[
        "simulate",
        "--body-file",
        &top,
        "--t-end",
        "0.02",
        "--output",
        &path,
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let row = first_row(&csv);
    assert_eq!(
        (row["theta"], row["omega3"], row["phi_dot"]),
        (0.1, 155.0, 0.0)
    );
}

#[test]
fn a_sweep_over_a_file_starts_each_run_from_its_init() {
    let egg = root()
        .join("examples/bodies/egg.body")
        .display()
        .to_string();
    let out = temp_path("egg-sweep", "sweep.csv").display().to_string();
    let options = ["--t-end", "0.05", "--rtol", "1e-6"];
    let mut args = vec![
        "sweep",
        "--body-file",
        &egg,
        "--list",
        "mu=0.2,0.3",
        "--output",
        &out,
    ];
    args.extend_from_slice(&options);
    let output = tt(&args);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = std::fs::read_to_string(&out).expect("the sweep's CSV");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let row: Vec<&str> = lines.next().expect("run 0").split(',').collect();
    // run 0 (mu = 0.2) ends where tt simulate's run of the file at mu = 0.2
    // ends: both start from the file's init
    let csv = temp_path("egg-sweep", "run.csv").display().to_string();
    let mut args = vec![
        "simulate",
        "--body-file",
        &egg,
        "--param",
        "mu=0.2",
        "--output",
        &csv,
    ];
    args.extend_from_slice(&options);
    let output = tt(&args);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let run = std::fs::read_to_string(&csv).expect("the run's CSV");
    let last: Vec<&str> = run.lines().last().expect("a last row").split(',').collect();
    assert_eq!(row[column("theta_final")], last[1], "{text}\n{run}");
    assert!(
        row[column("theta_final")].parse::<f64>().unwrap() > 1.0,
        "{text}"
    );
}

#[test]
fn eval_describe_and_equations_take_a_body_file() {
    let egg = root()
        .join("examples/bodies/egg.body")
        .display()
        .to_string();
    let output = tt(&["describe", "--body-file", &egg]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.contains("  I1  1.3e-5        kg m^2"), "{text}");
    let output = tt(&["equations", "--body-file", &egg]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(stdout(&output).contains("g_n = "));
    let line = r#"{"params":{"m":0.05,"g":9.81,"a":0.02,"b":0.03,"I1":1.3e-5,"I3":8e-6,"mu":0.3},"state":{"theta":1.4,"theta_dot":0,"phi_dot":80,"omega3":13.6,"nu_x":0,"nu_y":0}}"#;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(["eval", "--body-file", &egg])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("start tt");
    use std::io::Write;
    let mut stdin = child.stdin.take().expect("stdin");
    writeln!(stdin, "{line}").expect("write");
    writeln!(stdin, "{}", line.replace("}}", "},\"body\":\"egg\"}")).expect("write");
    drop(stdin);
    let output = child.wait_with_output().expect("tt eval");
    assert_eq!(output.status.code(), Some(0), "{}", stdout(&output));
    // the egg's own body, compiled: SpinningEgg with h = 0
    let compiled = SpinningEgg::from_parameters(&[0.05, 9.81, 0.02, 0.03, 0.0, 1.3e-5, 8e-6, 0.3])
        .expect("valid");
    let y = [1.4, 0.0, 80.0, 13.6, 0.0, 0.0];
    let g_n = compiled.normal_force(&y);
    let answers = stdout(&output);
    for answer in answers.lines() {
        let value: serde_json::Value = serde_json::from_str(answer).expect("JSON");
        let got = value["g_n"].as_f64().expect("g_n");
        assert!((got - g_n).abs() <= 1e-12 * g_n, "{answer}");
    }
    assert_eq!(answers.lines().count(), 2);
}

/// The outputs, both forms' right-hand sides and Jacobians, g_n and the
/// domain of `body` at `y` (Euler state) as bits.
fn fingerprint(body: &InterpretedBody, y: &[f64]) -> Vec<u64> {
    let mut values = body.outputs_of(y);
    let euler = body.euler();
    let n = euler.dim();
    let (mut rates, mut jac, mut domain) = (
        vec![0.0; n],
        vec![0.0; n * n],
        vec![0.0; body.domain_conditions().len()],
    );
    euler.rhs(y, &mut rates);
    euler.jacobian(y, &mut jac);
    euler.domain(y, &mut domain);
    values.extend(rates.iter().chain(&jac).chain(&domain));
    values.push(euler.normal_force(y));
    if let (Some(form), Some(v)) = (body.vector(), body.euler_to_vector(y)) {
        let (mut rates, mut jac) = ([0.0; 8], [0.0; 64]);
        form.rhs(&v, &mut rates);
        form.jacobian(&v, &mut jac);
        values.extend(rates.iter().chain(&jac).chain(&v));
        values.extend([form.normal_force(&v), form.energy(&v)]);
    }
    values.iter().map(|v| v.to_bits()).collect()
}

/// `with_parameters` of a body built for other values is the body `new`
/// builds for them, bit for bit, in both evaluations; a value a rule refuses
/// is refused with the same error.
fn rebinds<B: ContactBody>(body: BodyName, seed: u64) {
    let (_, file) = file_of::<B>(body);
    let defaults: Vec<f64> = body.default_parameters().iter().map(|(_, v)| *v).collect();
    let mut r = StdRng::seed_from_u64(seed);
    // every parameter moved by up to 10 % (the rules of the defaults still hold)
    let moved: Vec<f64> = defaults
        .iter()
        .map(|v| v * r.random_range(0.9..1.1))
        .collect();
    for evaluation in [Evaluation::Native, Evaluation::Tape] {
        let base = InterpretedBody::with_evaluation(&file.body, &defaults, evaluation).unwrap();
        let fresh = InterpretedBody::with_evaluation(&file.body, &moved, evaluation).unwrap();
        let rebound = base.with_parameters(&moved).expect("valid values");
        assert_eq!(rebound.parameters(), &moved[..]);
        assert_eq!(rebound.evaluation(), evaluation);
        let (mut differ, mut states) = (0, 0);
        for _ in 0..200 {
            let y = random_state(&mut r, B::STATE);
            let expected = fingerprint(&fresh, &y);
            assert_eq!(
                fingerprint(&rebound, &y),
                expected,
                "{} at {y:?}",
                body.name()
            );
            differ += usize::from(fingerprint(&base, &y) != expected);
            states += 1;
        }
        assert_eq!(
            differ,
            states,
            "{}: the parameters change every state's values",
            body.name()
        );
        // a mass of -1 breaks the rule m > 0 of every body
        let m = B::PARAMETERS
            .iter()
            .position(|p| *p == "m")
            .expect("a mass");
        let mut bad = moved.clone();
        bad[m] = -1.0;
        assert_eq!(
            base.with_parameters(&bad).unwrap_err().to_string(),
            InterpretedBody::new(&file.body, &bad)
                .unwrap_err()
                .to_string()
        );
        assert!(base.with_parameters(&moved[1..]).is_err(), "a value short");
    }
}

#[test]
fn a_body_with_other_parameters_is_the_body_built_for_them() {
    rebinds::<TippeTop>(BodyName::TippeTop, 11);
    rebinds::<SpinningEgg>(BodyName::SpinningEgg, 12);
    rebinds::<RollingTippeTop>(BodyName::RollingTippeTop, 13);
    rebinds::<EccentricCylinder>(BodyName::EccentricCylinder, 14);
}

#[test]
fn bodies_made_again_from_one_description_reuse_its_names() {
    // A loop of runs over one description (a notebook, a map over
    // parameters) must not take memory per body for its names.
    let (_, file) = file_of::<TippeTop>(BodyName::TippeTop);
    let values: Vec<f64> = BodyName::TippeTop
        .default_parameters()
        .iter()
        .map(|(_, v)| *v)
        .collect();
    let first = InterpretedBody::new(&file.body, &values).expect("valid");
    let mut heavier = values.clone();
    heavier[0] *= 2.0;
    let second = InterpretedBody::new(&file.body, &heavier).expect("valid");
    assert!(std::ptr::eq(first.state_names(), second.state_names()));
    assert!(std::ptr::eq(first.output_names(), second.output_names()));
    assert_eq!(first.output_names(), TippeTop::OUTPUTS);
    // and a different list is its own
    let other = tt_model::interned::list(vec!["theta", "omega3"]);
    assert!(!std::ptr::eq(other, first.state_names()));
}
