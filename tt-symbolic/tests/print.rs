//! The printed equations read back exactly: the text of each line, parsed by
//! `Expr::parse` and evaluated by the engine's own `Scope` into a polynomial,
//! is the derived polynomial (the energy, the Jellett integral) or solves its
//! equation (an unknown of a single equation), with no number in between.

use tt_symbolic::print::Equations;
use tt_symbolic::solve::Solution;
use tt_symbolic::{Coord, Derivation, Description, Expr, Poly, Var};
use tt_symbolic::{Scope, Value};

const BODIES: [&str; 3] = [
    "name = TippeTop; params = m, g, R, alpha, I1, I3, mu; contact = R*(alpha*e3 - ez); \
     inertia = axisymmetric(I1, I3); friction = viscous(mu)",
    "name = GlidingHst; params = m, g, l, I1, I3, mu; contact = -l*e3; \
     inertia = axisymmetric(I1, I3); friction = viscous(mu)",
    "name = Cylinder; params = m, g, R, alpha, I, mu; contact = R*(alpha*e3 - ez); \
     inertia = planar(I); friction = viscous(mu); motion = planar",
];

fn derive(text: &str) -> Derivation {
    let d = Description::parse(text).expect("parses");
    Derivation::new(d.check().expect("checks")).expect("derives")
}

/// The names a printed line may use, as polynomials: the state and the unknowns.
fn names(solution: &Solution) -> Vec<(&'static str, Value)> {
    let mut out: Vec<(&'static str, Value)> = Coord::ALL
        .iter()
        .map(|c| (c.name(), Value::Scalar(Poly::var(Var::State(*c)))))
        .collect();
    for u in &solution.unknowns {
        let name = match u {
            Var::Rate(c) => c.rate_name(),
            Var::NormalForce => "g_n",
            _ => continue,
        };
        out.push((name, Value::Scalar(Poly::var(u.clone()))));
    }
    out
}

fn read(line: &str, d: &Derivation, extra: &[(&str, Value)]) -> Poly {
    let scope = Scope {
        params: &d.model.params,
        body: &d.model.name,
        extra,
        roots: None,
    };
    let expr = Expr::parse(line).unwrap_or_else(|e| panic!("{line}: {e}"));
    scope
        .scalar(&expr, "a printed line")
        .unwrap_or_else(|e| panic!("{line}: {e}"))
}

#[test]
fn the_energy_and_jellett_integral_read_back_exactly() {
    for text in BODIES {
        let d = derive(text);
        let printed = Equations::new(&d, &[]);
        let extra = names(&d.solution);
        let line = |name: &str| {
            printed
                .functions
                .iter()
                .find(|l| l.name.text == name)
                .map(|l| tt_symbolic::print::text::text(&l.value))
        };
        let energy = read(&line("energy").expect("an energy"), &d, &extra);
        assert!((&energy - &d.energy).is_zero(), "{}", d.model.name);
        if let Some(lambda) = &d.jellett {
            let printed = read(&line("jellett").expect("a Jellett integral"), &d, &extra);
            assert!((&printed - lambda).is_zero(), "{}", d.model.name);
        }
    }
}

#[test]
fn single_equations_are_solved_exactly() {
    for text in BODIES {
        let d = derive(text);
        let printed = Equations::new(&d, &[]);
        let extra = names(&d.solution);
        let mut checked = 0;
        for block in d.solution.blocks.iter().filter(|b| b.unknowns.len() == 1) {
            let u = &d.solution.unknowns[block.unknowns[0]];
            let line = printed
                .unknowns
                .iter()
                .find(|l| l.name.text == u.to_string())
                .expect("a line for every unknown");
            let text = tt_symbolic::print::text::text(&line.value);
            // a quotient by sin(theta) is not a polynomial: those are checked numerically
            let expr = Expr::parse(&text).expect("parses");
            let scope = Scope {
                params: &d.model.params,
                body: &d.model.name,
                extra: &extra,
                roots: None,
            };
            let Ok(value) = scope.scalar(&expr, "a printed line") else {
                continue;
            };
            let residual = &(&block.matrix[0][0] * &value) - &block.rhs[0];
            assert!(residual.is_zero(), "{u}: {text}");
            checked += 1;
        }
        assert!(checked >= 1, "{}", d.model.name);
    }
}

#[test]
fn a_sign_flipped_in_the_text_is_seen() {
    // the check above can fail: jellett read back with a sign changed is not the derived one
    let d = derive(BODIES[0]);
    let printed = Equations::new(&d, &[]);
    let text = printed.text();
    let line = text
        .lines()
        .find(|l| l.starts_with("jellett = "))
        .expect("jellett");
    let flipped = line["jellett = ".len()..].replacen(" - ", " + ", 1);
    let read_back = read(&flipped, &d, &names(&d.solution));
    assert!(!(&read_back - d.jellett.as_ref().expect("the tippe top has one")).is_zero());
}
