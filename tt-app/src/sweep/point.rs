//! One run's parameters and initial state: the body's defaults, overridden by
//! `--param` / `--init`, overridden by the run's values of the swept keys
//! (as `tt simulate` merges them: [`crate::defaults`]).

use crate::defaults::values;
use crate::sweep::keys::Key;
use crate::sweep::plan::Plan;

/// A run's parameters and initial state, in the body's order.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The parameters.
    pub parameters: Vec<(&'static str, f64)>,
    /// The initial state.
    pub initial: Vec<(&'static str, f64)>,
}

impl Point {
    /// The parameters' values.
    pub fn parameter_values(&self) -> Vec<f64> {
        self.parameters.iter().map(|(_, v)| *v).collect()
    }

    /// The initial state's values.
    pub fn initial_values(&self) -> Vec<f64> {
        self.initial.iter().map(|(_, v)| *v).collect()
    }
}

/// The parameters and initial state of run `index`; an error (a usage error
/// of the sweep as a whole) for an unknown `--param`/`--init` key.
pub fn point(plan: &Plan, index: usize) -> Result<Point, String> {
    let body = plan.body();
    let (param_names, state_names) = (body.parameter_names(), body.state_names());
    let swept = plan.values(index);
    let mut params = plan.args.params.clone();
    let mut init = plan.args.init.clone();
    let mut gamma = None;
    for (key, value) in plan.keys.iter().zip(&swept) {
        match key {
            Key::Param(name) => params.push((name.to_string(), *value)),
            Key::Init(name) => init.push((name.to_string(), *value)),
            Key::Gamma => gamma = Some(*value),
        }
    }
    let defaults = |name: &str, given: &dyn Fn(&str) -> f64| body.default_parameter(name, given);
    let resolve = |params: &[(String, f64)]| {
        values(param_names, params, "param", body.name(), &defaults).map_err(|e| e.to_string())
    };
    let parameters = match gamma {
        None => resolve(&params)?,
        Some(gamma) => {
            // I3 as resolved (given or default; no default depends on I1,
            // which gamma sets, so it needs none); then I1 follows it
            let mut first = params.clone();
            first.push(("I1".to_string(), f64::NAN));
            let i3 = resolve(&first)?
                .iter()
                .find(|(n, _)| *n == "I3")
                .map_or(f64::NAN, |(_, v)| *v);
            params.push(("I1".to_string(), gamma * i3));
            resolve(&params)?
        }
    };
    let initial = values(state_names, &init, "init", body.name(), &|name, given| {
        Some(body.default_initial(name, given))
    })
    .map_err(|e| e.to_string())?;
    Ok(Point {
        parameters,
        initial,
    })
}
