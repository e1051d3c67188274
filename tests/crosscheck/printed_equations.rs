//! The equations the macro prints (`EQUATIONS_TEXT`, `EQUATIONS_LATEX`) are
//! the equations it generated code for: the text, read back by the engine's
//! own expression parser and evaluated line by line, gives the generated
//! outputs (every unknown, the energy, the Jellett integral, the declared
//! quantities) at random states of every built-in body; the LaTeX is well
//! formed and has one equation per line of the text.

use crate::support;

use rand::Rng;
use std::collections::HashMap;
use tt_model::{
    ContactBody, EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop,
    SpinningEgg, TippeTop, VectorForm,
};
use tt_symbolic::Expr;
use tt_symbolic::expr::{BinOp, ExprKind};
use tt_symbolic::poly::coeff_to_f64;

/// The value of a parsed expression, its names looked up in `env`, and its
/// magnitude: the same evaluation with every sum's terms added in absolute
/// value, the size a value that cancels is measured against.
fn eval(e: &Expr, env: &HashMap<String, (f64, f64)>) -> (f64, f64) {
    match &e.kind {
        ExprKind::Number(n) => (coeff_to_f64(n), coeff_to_f64(n).abs()),
        ExprKind::Symbol(s) => *env
            .get(s)
            .unwrap_or_else(|| panic!("the printed equations use {s}, which is not defined above")),
        ExprKind::Neg(a) => {
            let (x, m) = eval(a, env);
            (-x, m)
        }
        ExprKind::Binary(op, a, b) => {
            let ((x, mx), (y, my)) = (eval(a, env), eval(b, env));
            match op {
                BinOp::Add => (x + y, mx + my),
                BinOp::Sub => (x - y, mx + my),
                BinOp::Mul => (x * y, mx * my),
                BinOp::Div => (x / y, mx / y.abs()),
                BinOp::Pow => {
                    assert_eq!(y, y.round(), "integer powers only");
                    (x.powi(y as i32), mx.powi(y as i32))
                }
            }
        }
        ExprKind::Call(f, args) if args.len() == 1 => {
            let (x, m) = eval(&args[0], env);
            match f.as_str() {
                "sin" => (x.sin(), x.sin().abs()),
                "cos" => (x.cos(), x.cos().abs()),
                "sqrt" => (x.sqrt(), m.sqrt()),
                _ => panic!("unknown function {f}"),
            }
        }
        other => panic!("not an expression of the printed equations: {other:?}"),
    }
}

/// The lines `name = expression` of the text, parsed.
fn lines(text: &str) -> Vec<(String, Expr)> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (name, rhs) = l
                .split_once(" = ")
                .unwrap_or_else(|| panic!("not name = expression: {l}"));
            let expr = Expr::parse(rhs).unwrap_or_else(|e| panic!("{l}: {e}"));
            (name.to_string(), expr)
        })
        .collect()
}

/// A body with random parameters in [0.2, 2] (alpha in [0, 1)) that keep its rules.
fn random_body<B: ContactBody>(r: &mut rand::rngs::StdRng) -> (B, Vec<f64>) {
    for _ in 0..10_000 {
        let values: Vec<f64> = B::PARAMETERS
            .iter()
            .map(|p| match *p {
                "alpha" => r.random_range(0.0..1.0),
                "h" => r.random_range(0.0..1.0),
                _ => r.random_range(0.2..2.0),
            })
            .collect();
        if let Ok(body) = B::from_parameters(&values) {
            return (body, values);
        }
    }
    panic!("no random parameters keep the rules")
}

/// The text evaluated at 1000 random states equals the generated outputs to
/// 1e-12, relative to the magnitude of the printed expression (a value that
/// cancels, as the Jellett integral can, is measured against its terms);
/// returns the largest relative difference.
fn text_matches_generated<B: ContactBody>(name: &str, text: &str, seed: u64) -> f64 {
    let parsed = lines(text);
    // one line per unknown and per output, none twice
    for output in B::OUTPUTS {
        let n = parsed.iter().filter(|(l, _)| l == output).count();
        assert_eq!(n, 1, "{name}: {output} has {n} lines in\n{text}");
    }
    for rate in B::RATES.iter().skip(1) {
        assert!(
            parsed.iter().any(|(l, _)| l == rate),
            "{name}: no line for {rate}"
        );
    }
    let mut r = support::rng(seed);
    let mut worst: f64 = 0.0;
    let mut out = vec![0.0; B::OUTPUTS.len()];
    for _ in 0..support::CASES {
        let (body, values) = random_body::<B>(&mut r);
        let y: Vec<f64> = B::STATE
            .iter()
            .map(|s| match *s {
                "theta" => r.random_range(0.2..std::f64::consts::PI - 0.2),
                _ => r.random_range(-3.0..3.0),
            })
            .collect();
        body.outputs(&y, &mut out);
        let mut env: HashMap<String, (f64, f64)> = HashMap::new();
        for (p, v) in B::PARAMETERS.iter().zip(&values) {
            env.insert(p.to_string(), (*v, v.abs()));
        }
        for (s, v) in B::STATE.iter().zip(&y) {
            env.insert(s.to_string(), (*v, v.abs()));
        }
        for (line, expr) in &parsed {
            let v = eval(expr, &env);
            env.insert(line.clone(), v);
        }
        for (output, generated) in B::OUTPUTS.iter().zip(&out) {
            let (printed, magnitude) = env[*output];
            let d = support::relative_difference(printed, *generated, magnitude);
            assert!(
                d < 1e-12,
                "{name}: {output} printed {printed:e}, generated {generated:e} at params {values:?}, state {y:?}"
            );
            worst = worst.max(d);
        }
    }
    worst
}

/// The vector form's text evaluated at 1000 random states (the vector states
/// of random Euler states) equals the generated vector form: its eight rates,
/// g_n, the energy and the Jellett integral.
fn vector_text_matches_generated<B: VectorForm>(name: &str, text: &str, seed: u64) -> f64 {
    const NAMES: [&str; 8] = [
        "L_x", "L_y", "L_z", "e3_x", "e3_y", "e3_z", "r_dot_x", "r_dot_y",
    ];
    const RATES: [&str; 8] = [
        "L_x_dot", "L_y_dot", "L_z_dot", "e3_x_dot", "e3_y_dot", "e3_z_dot", "r_ddot_x", "r_ddot_y",
    ];
    let parsed = lines(text);
    for rate in RATES.iter().chain(&["g_n", "energy"]) {
        let n = parsed.iter().filter(|(l, _)| l == rate).count();
        assert_eq!(n, 1, "{name}: {rate} has {n} lines in\n{text}");
    }
    let mut r = support::rng(seed);
    let mut worst: f64 = 0.0;
    for _ in 0..support::CASES {
        let (body, values) = random_body::<B>(&mut r);
        let euler: Vec<f64> = B::STATE
            .iter()
            .map(|s| match *s {
                "theta" => r.random_range(0.2..std::f64::consts::PI - 0.2),
                _ => r.random_range(-3.0..3.0),
            })
            .collect();
        let y = body.euler_to_vector(&euler);
        let mut rates = [0.0; 8];
        body.vector_rhs(&y, &mut rates);
        let mut generated: Vec<(&str, f64)> = RATES.iter().copied().zip(rates).collect();
        generated.push(("g_n", body.vector_normal_force(&y)));
        generated.push(("energy", body.vector_total_energy(&y)));
        if parsed.iter().any(|(l, _)| l == "jellett") {
            generated.push(("jellett", body.vector_jellett_integral(&y)));
        }
        let mut env: HashMap<String, (f64, f64)> = HashMap::new();
        for (p, v) in B::PARAMETERS.iter().zip(&values) {
            env.insert(p.to_string(), (*v, v.abs()));
        }
        for (s, v) in NAMES.iter().zip(&y) {
            env.insert(s.to_string(), (*v, v.abs()));
        }
        for (line, expr) in &parsed {
            let v = eval(expr, &env);
            env.insert(line.clone(), v);
        }
        for (output, value) in generated {
            let (printed, magnitude) = env[output];
            let d = support::relative_difference(printed, value, magnitude);
            assert!(
                d < 1e-12,
                "{name} (vector form): {output} printed {printed:e}, generated {value:e} at params {values:?}, state {y:?}"
            );
            worst = worst.max(d);
        }
    }
    worst
}

/// Names the LaTeX must write as symbols, not as upright words.
const UNCONVERTED: [&str; 16] = [
    "alpha", "mu", "theta", "phi", "omega", "nu", "lambda", "dot", "ddot", "sin", "cos", "sqrt",
    "eps", "epsilon", "gamma", "Delta",
];

/// The LaTeX is well formed: balanced braces and brackets, every `\frac`
/// with two groups, no name left in ASCII, and one equation for each line of
/// the text.
fn latex_is_well_formed(name: &str, latex: &str, text: &str) {
    assert!(latex.starts_with("\\begin{align*}\n") && latex.ends_with("\\end{align*}\n"));
    let body = latex
        .trim_start_matches("\\begin{align*}\n")
        .trim_end_matches("\\end{align*}\n");
    let equations: Vec<&str> = body.lines().collect();
    let text_lines = text.lines().filter(|l| !l.trim().is_empty()).count();
    assert_eq!(
        equations.len(),
        text_lines,
        "{name}: one equation per line of the text"
    );
    for (i, eq) in equations.iter().enumerate() {
        assert_eq!(eq.matches("&=").count(), 1, "{name}: {eq}");
        assert_eq!(
            eq.ends_with(" \\\\"),
            i + 1 < equations.len(),
            "{name}: {eq}"
        );
        let mut depth = 0i32;
        for c in eq.chars() {
            depth += match c {
                '{' => 1,
                '}' => -1,
                _ => 0,
            };
            assert!(depth >= 0, "{name}: unbalanced braces in {eq}");
        }
        assert_eq!(depth, 0, "{name}: unbalanced braces in {eq}");
        assert_eq!(
            eq.matches("\\left(").count(),
            eq.matches("\\right)").count(),
            "{eq}"
        );
        // every \frac takes two groups
        for (at, _) in eq.match_indices("\\frac") {
            let rest = &eq[at + 5..];
            assert!(
                rest.starts_with('{'),
                "{name}: \\frac without a group in {eq}"
            );
            let mut depth = 0;
            let mut end = 0;
            for (k, c) in rest.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            end = k;
                            break;
                        }
                    }
                    _ => {}
                }
            }
            assert!(
                rest[end + 1..].starts_with('{'),
                "{name}: \\frac with one group in {eq}"
            );
        }
        // no ASCII names: after the commands (\theta, \mathrm{...}) only single letters
        let mut stripped = String::new();
        let mut chars = eq.chars().peekable();
        while let Some(c) = chars.next() {
            if c == '\\' {
                let mut command = String::new();
                while let Some(&n) = chars.peek() {
                    if n.is_ascii_alphabetic() {
                        command.push(n);
                        chars.next();
                    } else {
                        break;
                    }
                }
                if command == "mathrm" {
                    // an upright name is a declared quantity's, never a symbol the
                    // paper writes otherwise (`\mathrm{alpha}` for `\alpha`)
                    let word: String = chars.by_ref().skip(1).take_while(|&n| n != '}').collect();
                    assert!(
                        !UNCONVERTED.contains(&word.as_str()),
                        "{name}: `{word}` left upright in {eq}"
                    );
                }
                stripped.push(' ');
            } else {
                stripped.push(c);
            }
        }
        for word in stripped.split(|c: char| !c.is_ascii_alphabetic()) {
            assert!(word.len() <= 1, "{name}: `{word}` is left in ASCII in {eq}");
        }
    }
}

macro_rules! every_body {
    ($($ty:ident, $name:literal, $seed:literal;)*) => {
        #[test]
        fn the_printed_text_is_the_generated_code() {
            $(
                let worst = text_matches_generated::<$ty>($name, $ty::EQUATIONS_TEXT, $seed);
                eprintln!("{}: largest relative difference {worst:e}", $name);
            )*
        }

        #[test]
        fn the_printed_latex_is_well_formed() {
            $( latex_is_well_formed($name, $ty::EQUATIONS_LATEX, $ty::EQUATIONS_TEXT); )*
        }
    };
}

macro_rules! every_vector_form {
    ($($ty:ident, $name:literal, $seed:literal;)*) => {
        #[test]
        fn the_printed_vector_form_is_the_generated_code() {
            $(
                let worst = vector_text_matches_generated::<$ty>($name, $ty::VECTOR_EQUATIONS_TEXT, $seed);
                eprintln!("{} (vector form): largest relative difference {worst:e}", $name);
            )*
        }

        #[test]
        fn the_printed_vector_latex_is_well_formed() {
            $( latex_is_well_formed($name, $ty::VECTOR_EQUATIONS_LATEX, $ty::VECTOR_EQUATIONS_TEXT); )*
        }
    };
}

every_vector_form! {
    TippeTop, "tippe-top", 21;
    GlidingHst, "gliding-hst", 22;
    RollingTippeTop, "rolling-tippe-top", 24;
    SpinningEgg, "spinning-egg", 25;
    EulerDisk, "euler-disk", 26;
    EulerDiskGliding, "euler-disk-gliding", 27;
}

every_body! {
    TippeTop, "tippe-top", 1;
    GlidingHst, "gliding-hst", 2;
    EccentricCylinder, "eccentric-cylinder", 3;
    RollingTippeTop, "rolling-tippe-top", 4;
    SpinningEgg, "spinning-egg", 5;
    EulerDisk, "euler-disk", 6;
    EulerDiskGliding, "euler-disk-gliding", 7;
}

/// The paper's (g_n_TT_euler) and (ddth), transcribed in tests/paper, are
/// what the printed tippe top's equations give: the cross-check of the
/// printer against the paper itself.
#[test]
fn the_printed_tippe_top_is_the_papers() {
    let parsed = lines(TippeTop::EQUATIONS_TEXT);
    let mut r = support::rng(11);
    for _ in 0..support::CASES {
        let top = support::random_tippe_top(&mut r);
        let s = support::random_state(&mut r);
        let paper = tt_paper::tippe_top::rates(&support::paper_tt(&top), &support::paper_state(&s));
        let mut env: HashMap<String, (f64, f64)> = HashMap::new();
        for (p, v) in TippeTop::PARAMETERS.iter().zip(top.parameters()) {
            env.insert(p.to_string(), (v, v.abs()));
        }
        for (k, v) in TippeTop::STATE.iter().zip(s.to_array()) {
            env.insert(k.to_string(), (v, v.abs()));
        }
        for (line, expr) in &parsed {
            let v = eval(expr, &env);
            env.insert(line.clone(), v);
        }
        for (name, value) in support::paper_euler_rates(&paper) {
            let (printed, magnitude) = env[name];
            let d = support::relative_difference(printed, value, magnitude);
            assert!(d < 1e-10, "{name}: printed {printed}, paper {value}");
        }
    }
}
