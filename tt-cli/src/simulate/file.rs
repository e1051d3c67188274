//! `tt simulate --body-file PATH`: the run of a body described in a file,
//! built like a built-in body's (its parameters from `--param` and the
//! file's defaults, its initial state from `--init`), integrated in the
//! vector form where the body has one, and written by the same outputs.

use std::path::Path;

use tt_model::interpreted::InterpretedBody;

use super::defaults::{generic_initial, values};
use super::{Context, EULER_NAMES, SimulateError, run_form};
use tt_description::file::BodyFile;

use crate::body_file::{default_of, load};
use crate::cli::{FormName, SimulateArgs};
use crate::simulation::Simulation;

/// A name made to live as long as the process (a run names its body and
/// parameters by `&'static str`, as the built-in bodies' are).
fn leak(s: &str) -> &'static str {
    Box::leak(s.to_string().into_boxed_str())
}

/// Runs the body of the file `path`.
pub(super) fn simulate_file(
    args: &SimulateArgs,
    path: &Path,
    context: &mut Context<'_>,
) -> Result<Simulation, SimulateError> {
    let file = load(path).map_err(|d| SimulateError::BodyFile(d.to_string()))?;
    simulate_loaded(args, &file, context)
}

/// Runs the body of a file already read and derived.
pub(super) fn simulate_loaded(
    args: &SimulateArgs,
    file: &BodyFile,
    context: &mut Context<'_>,
) -> Result<Simulation, SimulateError> {
    let name = leak(&file.name);
    let names: &'static [&'static str] = Box::leak(
        file.parameters
            .iter()
            .map(|p| leak(&p.name))
            .collect::<Vec<_>>()
            .into_boxed_slice(),
    );
    let default = default_of(file);
    let parameters = values(names, &args.params, "param", name, &|n, _| default(n))?;
    let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
    let body = InterpretedBody::new(&file.body, &numbers)
        .map_err(|e| SimulateError::Usage(format!("bad parameters: {e}")))?;
    let state = body.state_names();
    let initial = values(state, &args.init, "init", name, &|n, _| {
        Some(generic_initial(n))
    })?;
    let y0: Vec<f64> = initial.iter().map(|(_, v)| *v).collect();
    context.body = name;
    context.planar = !state.contains(&"omega3");
    let options = args.options();
    let ran = match (args.integration.form, body.vector()) {
        (Some(FormName::Vector), None) => {
            return Err(SimulateError::Usage(format!(
                "--form vector: the body {name} has only the Euler form"
            )));
        }
        (Some(FormName::Euler), _) | (None, None) => {
            run_form(&body.euler(), &y0, Vec::new(), &options, context)?
        }
        (_, Some(vector)) => {
            let y = body.euler_to_vector(&y0).unwrap_or_default();
            let given = state
                .iter()
                .zip(&y0)
                .filter_map(|(name, value)| {
                    let slot = EULER_NAMES.iter().position(|n| n == name)?;
                    Some((slot, *value))
                })
                .collect();
            run_form(&vector, &y, given, &options, context)?
        }
    };
    let warnings = ran.outcome.monitors.warnings(&options);
    Ok(Simulation {
        body: name,
        parameters,
        initial,
        options,
        outcome: ran.outcome,
        plot_samples: ran.plot,
        warnings,
        notes: Vec::new(),
        output_errors: Vec::new(),
    })
}
