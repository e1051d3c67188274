//! The paper's symbols: how each variable of the engine is spelled in text
//! (the description language, which [`crate::Expr::parse`] reads back) and in
//! LaTeX (`theta_dot` is `\dot{\theta}`, `I1` is `I_{1}`, `alpha` is `\alpha`).

use super::tree::Symbol;
use crate::var::{Coord, Var, VecCoord};

const GREEK: [&str; 24] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Delta",
];

/// A name as LaTeX writes it: Greek letters as commands (`eps` as
/// `\varepsilon`), a trailing number or the part after `_` as a subscript,
/// longer words upright.
///
/// ```
/// use tt_symbolic::print::names::latex_name;
/// assert_eq!(latex_name("I1"), "I_{1}");
/// assert_eq!(latex_name("alpha"), "\\alpha");
/// assert_eq!(latex_name("mu_c"), "\\mu_{c}");
/// assert_eq!(latex_name("rolling_energy"), "\\mathrm{rolling}_{\\mathrm{energy}}");
/// ```
pub fn latex_name(name: &str) -> String {
    let (base, sub) = match name.find('_') {
        Some(i) if i > 0 && i + 1 < name.len() => (&name[..i], Some(&name[i + 1..])),
        _ => {
            let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
            if digits > 0 && digits < name.len() {
                let (b, d) = name.split_at(name.len() - digits);
                (b, Some(d))
            } else {
                (name, None)
            }
        }
    };
    let word = |w: &str| -> String {
        if w == "eps" {
            "\\varepsilon".to_string()
        } else if GREEK.contains(&w) {
            format!("\\{w}")
        } else if w.chars().count() == 1 || w.chars().all(|c| c.is_ascii_digit()) {
            w.to_string()
        } else {
            format!("\\mathrm{{{}}}", w.replace('_', "\\_"))
        }
    };
    match sub {
        Some(s) => format!("{}_{{{}}}", word(base), word(s)),
        None => word(base),
    }
}

fn symbol(text: &str, latex: &str) -> Symbol {
    Symbol {
        text: text.to_string(),
        latex: latex.to_string(),
        trig: false,
    }
}

fn coord_latex(c: Coord) -> &'static str {
    match c {
        Coord::ThetaDot => "\\dot{\\theta}",
        Coord::PhiDot => "\\dot{\\varphi}",
        Coord::Omega3 => "\\omega_{3}",
        Coord::NuX => "\\nu_{x}",
        Coord::NuY => "\\nu_{y}",
    }
}

fn rate_latex(c: Coord) -> &'static str {
    match c {
        Coord::ThetaDot => "\\ddot{\\theta}",
        Coord::PhiDot => "\\ddot{\\varphi}",
        Coord::Omega3 => "\\dot{\\omega}_{3}",
        Coord::NuX => "\\dot{\\nu}_{x}",
        Coord::NuY => "\\dot{\\nu}_{y}",
    }
}

/// The name of the auxiliary `k` (a square root or a quotient), as the
/// printed equations define it: `w1`, `w2`, ...
pub fn aux_symbol(k: u16) -> Symbol {
    symbol(&format!("w{}", k + 1), &format!("w_{{{}}}", k + 1))
}

/// The spellings of a variable of the equations of motion.
pub fn var_symbol(v: &Var) -> Symbol {
    match v {
        Var::State(c) => symbol(c.name(), coord_latex(*c)),
        Var::Rate(c) => symbol(c.rate_name(), rate_latex(*c)),
        Var::Sin => Symbol {
            text: "sin(theta)".into(),
            latex: "\\sin\\theta".into(),
            trig: true,
        },
        Var::Cos => Symbol {
            text: "cos(theta)".into(),
            latex: "\\cos\\theta".into(),
            trig: true,
        },
        Var::Theta => symbol("theta", "\\theta"),
        Var::NormalForce => symbol("g_n", "g_{n}"),
        Var::ContactForce(0) => symbol("F_x", "F_{x}"),
        Var::ContactForce(_) => symbol("F_y", "F_{y}"),
        Var::Param(p) | Var::Reciprocal(p) => symbol(p, &latex_name(p)),
        Var::Vector(c) => symbol(c.name(), vector_latex(*c)),
        Var::Aux(k) => aux_symbol(*k),
        Var::Inverse(k) => symbol(
            &format!("inverse{k}"),
            &format!("\\mathrm{{inverse}}_{{{k}}}"),
        ),
    }
}

/// Where a variable goes in a printed product: the parameters first (in the
/// order of the body's fields), then the unknowns, the velocities, the
/// auxiliaries and last sin(theta), cos(theta), as the paper writes
/// `m R alpha g_n nu_x sin(theta)`.
pub fn display_rank(v: &Var, params: &[String]) -> (u8, usize) {
    match v {
        Var::Param(p) | Var::Reciprocal(p) => (
            0,
            params.iter().position(|q| **q == **p).unwrap_or(usize::MAX),
        ),
        Var::NormalForce => (1, 0),
        Var::ContactForce(k) => (1, 1 + usize::from(*k)),
        Var::Rate(c) => (2, *c as usize),
        Var::State(c) => (3, *c as usize),
        Var::Vector(c) => (3, 10 + *c as usize),
        Var::Aux(k) => (4, usize::from(*k)),
        Var::Inverse(k) => (4, 1000 + usize::from(*k)),
        Var::Theta => (5, 0),
        Var::Sin => (5, 1),
        Var::Cos => (5, 2),
    }
}

fn vector_latex(c: VecCoord) -> &'static str {
    match c {
        VecCoord::LX => "L_{x}",
        VecCoord::LY => "L_{y}",
        VecCoord::LZ => "L_{z}",
        VecCoord::E3X => "e_{3x}",
        VecCoord::E3Y => "e_{3y}",
        VecCoord::E3Z => "e_{3z}",
        VecCoord::VX => "\\dot{r}_{x}",
        VecCoord::VY => "\\dot{r}_{y}",
    }
}

/// The spellings of the time derivative of a coordinate of the vector form.
pub fn vector_rate_symbol(c: VecCoord) -> Symbol {
    let latex = match c {
        VecCoord::LX => "\\dot{L}_{x}",
        VecCoord::LY => "\\dot{L}_{y}",
        VecCoord::LZ => "\\dot{L}_{z}",
        VecCoord::E3X => "\\dot{e}_{3x}",
        VecCoord::E3Y => "\\dot{e}_{3y}",
        VecCoord::E3Z => "\\dot{e}_{3z}",
        VecCoord::VX => "\\ddot{r}_{x}",
        VecCoord::VY => "\\ddot{r}_{y}",
    };
    symbol(c.rate_name(), latex)
}
