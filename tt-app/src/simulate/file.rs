//! `tt simulate --body-file PATH`: the run of a body described in a file,
//! built like a built-in body's (its parameters from `--param` and the
//! file's defaults, its initial state from `--init`), integrated in the
//! vector form where the body has one, and written by the same outputs.

use std::path::Path;

use super::form::{Context, EULER_NAMES, run_form};
use crate::Error;
use crate::defaults::{file_initial, values};

use crate::body_file::{default_of, load};
use crate::loaded_file::LoadedFile;
use crate::requests::{FormName, SimulateRequest};
use crate::simulation::Simulation;

/// A name made to live as long as the process, once per distinct name (a
/// run names its body and parameters by `&'static str`, as the built-in
/// bodies' are).
fn leak(s: &str) -> &'static str {
    tt_model::interned::name(s)
}

/// Runs the body of the file `path`.
pub(super) fn simulate_file(
    args: &SimulateRequest,
    path: &Path,
    context: &mut Context<'_>,
) -> Result<Simulation, Error> {
    let file = load(path).map_err(|d| Error::BodyFile(d.to_string()))?;
    simulate_loaded(args, &LoadedFile::new(file), context)
}

/// Runs the body of a file already read and derived.
pub(super) fn simulate_loaded(
    args: &SimulateRequest,
    loaded: &LoadedFile,
    context: &mut Context<'_>,
) -> Result<Simulation, Error> {
    let file = &loaded.file;
    let name = leak(&file.name);
    let names: &'static [&'static str] = tt_model::interned::list(
        file.parameters
            .iter()
            .map(|p| leak(&p.name))
            .collect::<Vec<_>>(),
    );
    let default = default_of(file);
    let parameters =
        values(names, &args.params, "param", name, &|n, _| default(n)).map_err(Error::Usage)?;
    let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
    let body = loaded
        .body(&numbers)
        .map_err(|e| Error::Usage(format!("bad parameters: {e}")))?;
    let state = body.state_names();
    let initial = values(state, &args.init, "init", name, &|n, _| {
        Some(file_initial(&file.initial, n))
    })
    .map_err(Error::Usage)?;
    let y0: Vec<f64> = initial.iter().map(|(_, v)| *v).collect();
    context.body = name;
    context.planar = !state.contains(&"omega3");
    let options = args.options();
    let ran = match (args.integration.form, body.vector()) {
        (Some(FormName::Vector), None) => {
            return Err(Error::Usage(format!(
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
        check: ran.check,
    })
}
