//! [`verify_numerically`]: a limit or reduction checked on numbers, at
//! seeded random states and along a sequence of the small parameter.

use std::f64::consts::PI;

use tt_symbolic::Scope;
use tt_symbolic::reduction::{ReductionError, Statement};
use tt_symbolic::{Poly, Var};

use crate::ContactBody;

/// How [`verify_numerically`] samples.
#[derive(Debug, Clone, PartialEq)]
pub struct NumericOptions {
    /// Random states of the second body at which the outputs are compared.
    pub states: usize,
    /// The seed of the states (the same seed, the same states).
    pub seed: u64,
    /// The values of the small parameter, decreasing (ignored without one).
    pub small: Vec<f64>,
}

impl Default for NumericOptions {
    /// 200 states, seed 1, the small parameter at 1e-3, 1e-4 and 1e-5 (in
    /// the body's units: metres for a radius).
    fn default() -> Self {
        NumericOptions {
            states: 200,
            seed: 1,
            small: vec![1e-3, 1e-4, 1e-5],
        }
    }
}

/// One output of the first body compared numerically.
#[derive(Debug, Clone, PartialEq)]
pub struct NumericComparison {
    /// The output's name.
    pub name: String,
    /// Whether the second body has it (`false`: it must vanish).
    pub shared: bool,
    /// The largest error over the states, for each value of the small
    /// parameter (one value without one): relative to the largest `|value|`
    /// of the second body's output over the states; for an output that the
    /// second body has as 0 everywhere (the gliding top's `omega3_dot`) or
    /// does not have, relative to the largest of the second body's rates
    /// (absolute if that is 0 too).
    pub errors: Vec<f64>,
    /// The order fitted to the errors against the small parameter (least
    /// squares on the logarithms of the errors above 1e-12); `None` where
    /// fewer than two are, or there is no small parameter.
    pub order: Option<f64>,
    /// Whether the error is at rounding level (below 1e-9) or, with a small
    /// parameter, falls with it (fitted order at least 1/2) to below 1e-2.
    pub holds: bool,
}

/// What [`verify_numerically`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct NumericReport {
    /// The values of the small parameter.
    pub small: Vec<f64>,
    /// Every output of the first body that the second has, or that must vanish.
    pub comparisons: Vec<NumericComparison>,
}

impl NumericReport {
    /// Whether every comparison holds.
    pub fn holds(&self) -> bool {
        self.comparisons.iter().all(|c| c.holds)
    }

    /// The lowest fitted order over the outputs (`None` if every output agrees
    /// to rounding).
    pub fn order(&self) -> Option<f64> {
        self.comparisons
            .iter()
            .filter_map(|c| c.order)
            .min_by(f64::total_cmp)
    }

    /// The comparison of `name`.
    pub fn get(&self, name: &str) -> Option<&NumericComparison> {
        self.comparisons.iter().find(|c| c.name == name)
    }
}

impl std::fmt::Display for NumericReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let verdict = if self.holds() {
            "holds"
        } else {
            "does NOT hold"
        };
        writeln!(
            f,
            "the reduction {verdict} numerically (small parameter {:?})",
            self.small
        )?;
        for c in &self.comparisons {
            let mark = if c.holds { "ok  " } else { "FAIL" };
            let errors: Vec<String> = c.errors.iter().map(|e| format!("{e:.2e}")).collect();
            let order = c.order.map_or("-".to_string(), |k| format!("{k:.2}"));
            writeln!(
                f,
                "  {mark} {}: errors [{}], order {order}",
                c.name,
                errors.join(", ")
            )?;
        }
        Ok(())
    }
}

/// A deterministic generator (splitmix64) of uniform numbers.
struct Uniform(u64);

impl Uniform {
    fn next(&mut self, low: f64, high: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        low + (high - low) * (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The range a random state coordinate is drawn from: theta in [0.2, 1.3]
/// (away from the poles of the Euler angles and below the horizontal), the
/// rates of the angles within a few rad/s, omega3 within 50 rad/s, the
/// gliding velocities within 0.2 m/s.
fn range(name: &str) -> (f64, f64) {
    match name {
        "theta" => (0.2, 1.3),
        "theta_dot" => (-3.0, 3.0),
        "phi_dot" => (-5.0, 5.0),
        "omega3" => (-50.0, 50.0),
        "nu_x" | "nu_y" => (-0.2, 0.2),
        _ => (-1.0, 1.0),
    }
}

/// The first body's parameter values for the second body's `to` at the
/// small value `small`.
fn parameters<From: ContactBody, To: ContactBody>(
    statement: &Statement,
    values: &[(String, Poly)],
    to: &To,
    small: Option<f64>,
) -> Vec<f64> {
    let given = to.parameters();
    let lookup = |name: &str| -> f64 {
        if statement.small.as_deref() == Some(name) {
            return small.unwrap_or(f64::NAN);
        }
        To::PARAMETERS
            .iter()
            .position(|p| *p == name)
            .map_or(f64::NAN, |i| given[i])
    };
    let env = |v: &Var| match v {
        Var::Param(p) => lookup(p),
        Var::Reciprocal(p) => 1.0 / lookup(p),
        _ => f64::NAN,
    };
    From::PARAMETERS
        .iter()
        .map(|name| match values.iter().find(|(n, _)| n == name) {
            Some((_, value)) => value.eval(&env),
            None => lookup(name),
        })
        .collect()
}

/// Checks `statement` from `From` to `To` on numbers: at `options.states`
/// seeded random states of `To` (each coordinate drawn from a fixed range:
/// theta in [0.2, 1.3], theta_dot within 3 rad/s, phi_dot within 5 rad/s,
/// omega3 within 50 rad/s, nu within 0.2 m/s), with `To`'s parameters those
/// of `to` and `From`'s given by the statement at each value of the small
/// parameter, every output of `From` (`ContactBody::OUTPUTS`) that `To` has
/// is compared with `To`'s, and those of the coordinates the statement sets
/// to 0 must vanish.
///
/// ```
/// use tt_model::limit::{verify_numerically, NumericOptions};
/// use tt_model::{GlidingHst, TippeTop};
/// let hst = GlidingHst { m: 0.02, g: 9.81, l: 0.006, I1: 3e-6, I3: 3.2e-6, mu: 0.3 };
/// let report = verify_numerically::<TippeTop, GlidingHst>(
///     "alpha = -l / R, R -> 0", &hst, &NumericOptions::default())?;
/// assert!(report.holds(), "{report}");
/// let order = report.order().unwrap();
/// assert!((order - 1.0).abs() < 0.1, "{report}"); // first order in R
/// # Ok::<(), tt_model::limit::ReductionError>(())
/// ```
pub fn verify_numerically<From: ContactBody, To: ContactBody>(
    statement: &str,
    to: &To,
    options: &NumericOptions,
) -> Result<NumericReport, ReductionError> {
    let statement = Statement::parse(statement)?;
    // the statement's values as polynomials in the second body's parameters
    let mut names: Vec<String> = To::PARAMETERS.iter().map(|p| p.to_string()).collect();
    if let Some(small) = &statement.small {
        if !From::PARAMETERS.contains(&small.as_str()) {
            return Err(ReductionError::UnknownName {
                name: small.clone(),
                expected: format!(
                    "the small parameter must be a parameter of the first body ({})",
                    From::PARAMETERS.join(", ")
                ),
            });
        }
        names.push(small.clone());
    }
    let scope = Scope {
        params: &names,
        body: "the second body",
        extra: &[],
        roots: None,
    };
    let mut values = Vec::new();
    let mut zero = Vec::new();
    for (name, expr) in &statement.values {
        if From::PARAMETERS.contains(&name.as_str()) {
            let value = scope
                .scalar(expr, name)
                .map_err(|e| ReductionError::UnknownName {
                    name: expr.to_string(),
                    expected: e.message,
                })?;
            values.push((name.clone(), value));
        } else if From::STATE.contains(&name.as_str()) && expr.to_string() == "0" {
            zero.push(name.clone());
        } else {
            return Err(ReductionError::UnknownName {
                name: name.clone(),
                expected: format!(
                    "not a parameter ({}) of the first body, or a state coordinate ({}) set to 0",
                    From::PARAMETERS.join(", "),
                    From::STATE.join(", ")
                ),
            });
        }
    }
    for p in From::PARAMETERS {
        let given = values.iter().any(|(n, _)| n == p)
            || statement.small.as_deref() == Some(*p)
            || To::PARAMETERS.contains(p);
        if !given {
            return Err(ReductionError::Unmapped {
                parameter: p.to_string(),
                candidates: To::PARAMETERS.iter().map(|p| p.to_string()).collect(),
            });
        }
    }
    let left: Vec<String> = From::STATE
        .iter()
        .filter(|s| !zero.contains(&s.to_string()))
        .map(|s| s.to_string())
        .collect();
    let theirs: Vec<String> = To::STATE.iter().map(|s| s.to_string()).collect();
    if left != theirs {
        return Err(ReductionError::DifferentCoordinates {
            from: left,
            to: theirs,
        });
    }
    let smalls: Vec<Option<f64>> = if statement.small.is_some() {
        options.small.iter().map(|&s| Some(s)).collect()
    } else {
        vec![None]
    };
    // the bodies at each small value
    let mut bodies = Vec::new();
    for small in &smalls {
        let p = parameters::<From, To>(&statement, &values, to, *small);
        // formal limits may leave the first body's rules (alpha < 0)
        let body = From::from_parameters_unchecked(&p).map_err(|e| {
            ReductionError::Unsupported(format!(
                "the first body's parameters {p:?} (small parameter {small:?}): {e}"
            ))
        })?;
        bodies.push(body);
    }
    // the states of the second body and the first
    let mut uniform = Uniform(options.seed);
    let states: Vec<Vec<f64>> = (0..options.states)
        .map(|_| {
            To::STATE
                .iter()
                .map(|name| {
                    let (low, high) = range(name);
                    let v = uniform.next(low, high);
                    if *name == "theta" {
                        v.clamp(0.0, PI)
                    } else {
                        v
                    }
                })
                .collect()
        })
        .collect();
    let from_state = |y: &[f64]| -> Vec<f64> {
        From::STATE
            .iter()
            .map(|name| {
                To::STATE
                    .iter()
                    .position(|n| n == name)
                    .map_or(0.0, |i| y[i])
            })
            .collect()
    };
    // every output of both bodies at every state, evaluated once
    let evaluate = |outputs: usize, f: &dyn Fn(&[f64], &mut [f64]), y: &[f64]| {
        let mut out = vec![0.0; outputs];
        f(y, &mut out);
        out
    };
    let expected: Vec<Vec<f64>> = states
        .iter()
        .map(|y| evaluate(To::OUTPUTS.len(), &|y, out| to.outputs(y, out), y))
        .collect();
    let got: Vec<Vec<Vec<f64>>> = bodies
        .iter()
        .map(|body| {
            states
                .iter()
                .map(|y| {
                    evaluate(
                        From::OUTPUTS.len(),
                        &|y, out| body.outputs(y, out),
                        &from_state(y),
                    )
                })
                .collect()
        })
        .collect();
    let mut comparisons = Vec::new();
    let zero_rates: Vec<String> = zero.iter().map(|z| rate_name(z)).collect();
    // the largest size of the second body's rates: the scale of an output
    // that the second body has as 0 (the gliding top's omega3_dot) or drops
    let largest = |j: usize| expected.iter().fold(0.0f64, |s, e| s.max(e[j].abs()));
    let rates_scale = To::OUTPUTS
        .iter()
        .enumerate()
        .filter(|(_, name)| To::RATES.contains(name) || name.ends_with("_dot"))
        .fold(0.0f64, |s, (j, _)| s.max(largest(j)));
    for (k, name) in From::OUTPUTS.iter().enumerate() {
        let theirs = To::OUTPUTS.iter().position(|n| n == name);
        if theirs.is_none() && !zero_rates.contains(&name.to_string()) {
            continue;
        }
        // the output's scale: its largest size in the second body
        let scale = match theirs.map(largest) {
            Some(s) if s > 0.0 => s,
            _ if rates_scale > 0.0 => rates_scale,
            _ => 1.0,
        };
        let errors: Vec<f64> = got
            .iter()
            .map(|body| {
                body.iter().zip(&expected).fold(0.0f64, |worst, (g, e)| {
                    let target = theirs.map_or(0.0, |j| e[j]);
                    let error = (g[k] - target).abs() / scale;
                    if error.is_nan() {
                        f64::INFINITY
                    } else {
                        worst.max(error)
                    }
                })
            })
            .collect();
        let order = statement
            .small
            .as_ref()
            .and_then(|_| fit_order(&options.small, &errors));
        let exact = errors.iter().all(|e| *e < 1e-9);
        let falls = order.is_some_and(|k| k >= 0.5) && errors.last().is_some_and(|e| *e < 1e-2);
        comparisons.push(NumericComparison {
            name: name.to_string(),
            shared: theirs.is_some(),
            errors,
            order: if exact { None } else { order },
            holds: exact || falls,
        });
    }
    Ok(NumericReport {
        small: if statement.small.is_some() {
            options.small.clone()
        } else {
            Vec::new()
        },
        comparisons,
    })
}

/// The name of the rate of state coordinate `name` among the outputs.
fn rate_name(name: &str) -> String {
    match name {
        "theta_dot" => "theta_ddot".into(),
        "phi_dot" => "phi_ddot".into(),
        other => format!("{other}_dot"),
    }
}

/// The slope of log(error) against log(small) by least squares, over the
/// errors above 1e-12; `None` with fewer than two.
fn fit_order(small: &[f64], errors: &[f64]) -> Option<f64> {
    let points: Vec<(f64, f64)> = small
        .iter()
        .zip(errors)
        .filter(|(_, e)| **e > 1e-12 && e.is_finite())
        .map(|(s, e)| (s.ln(), e.ln()))
        .collect();
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orders_are_fitted() {
        let small = [1e-3, 1e-4, 1e-5];
        let first = fit_order(&small, &[2e-3, 2e-4, 2e-5]).unwrap();
        assert!((first - 1.0).abs() < 1e-12);
        let second = fit_order(&small, &[1e-2, 1e-4, 1e-6]).unwrap();
        assert!((second - 2.0).abs() < 1e-12);
        assert_eq!(fit_order(&small, &[1e-15, 1e-16, 0.0]), None);
    }

    #[test]
    fn rate_names() {
        assert_eq!(rate_name("omega3"), "omega3_dot");
        assert_eq!(rate_name("phi_dot"), "phi_ddot");
        assert_eq!(rate_name("nu_y"), "nu_y_dot");
    }
}
