//! The run of one form of a body's equations ([`run_form`]): its samples'
//! layout, the plot's panels chosen, the samples streamed to the outputs
//! through a [`Sink`]. Built-in bodies ([`crate::simulate::builtin`]) and
//! body files ([`crate::simulate::file`]) both run through it.

use std::io;

use tt_model::simulate::{
    Check, Dynamics, Observer, Options, Outcome, Sample, Thinned, check_options, compare,
    reference_run, simulate_streaming,
};

use crate::Error;
use crate::figures::plot::panels::Offer;
use crate::output::Layout;
use crate::simulate::outputs::Outputs;
use crate::simulate::sink::{DataWriter, Sink};

/// What a run needs besides the body: where its samples go.
pub(crate) struct Context<'a> {
    pub(crate) outputs: &'a mut Outputs,
    pub(crate) interrupted: &'a dyn Fn() -> bool,
    /// The body's name (for the plot's panels).
    pub(crate) body: &'static str,
    /// Whether the body is planar (no phi_dot, omega3, nu_y).
    pub(crate) planar: bool,
    /// The agreement tolerance of a check against a rerun, if asked for.
    pub(crate) check: Option<f64>,
    /// The data writer after the run, with its first error.
    pub(crate) data: Option<(DataWriter, Option<io::Error>)>,
}

/// What a run gives the command.
pub(crate) struct Ran {
    pub(crate) outcome: Outcome,
    pub(crate) plot: Vec<Sample>,
    pub(crate) check: Option<Check>,
}

/// The observer of a checked run: the sink, and the samples kept for the
/// comparison.
struct Checked<'s, 'a> {
    sink: &'s mut Sink<'a>,
    thinned: Thinned,
}

impl Observer for Checked<'_, '_> {
    fn sample(&mut self, sample: &Sample) {
        self.thinned.keep(sample);
        self.sink.sample(sample);
    }

    fn interrupted(&mut self) -> bool {
        self.sink.interrupted()
    }
}

/// The names of the Euler coordinates.
pub(crate) const EULER_NAMES: [&str; 6] =
    ["theta", "theta_dot", "phi_dot", "omega3", "nu_x", "nu_y"];

/// Runs `model` from `y0` (its own coordinates) with the samples going to
/// the context's outputs; `initial_euler` is the initial state as given
/// (slot, value) where the model's coordinates are not the Euler coordinates.
pub(crate) fn run_form<D: Dynamics>(
    model: &D,
    y0: &[f64],
    initial_euler: Vec<(usize, f64)>,
    options: &Options,
    context: &mut Context<'_>,
) -> Result<Ran, Error> {
    let names = model.state_names();
    let layout = Layout {
        state: if names.iter().all(|n| EULER_NAMES.contains(n)) {
            Vec::new()
        } else {
            names.iter().map(|n| n.to_string()).collect()
        },
        axis: model.axis_norm(y0).is_some(),
        quantities: model
            .quantity_names()
            .iter()
            .map(|n| n.to_string())
            .collect(),
    };
    context.outputs.choose_panels(&Offer {
        body: context.body.to_string(),
        planar: context.planar,
        jellett: model.jellett(y0).is_some(),
        quantities: layout.quantities.clone(),
    })?;
    if context.check.is_some() {
        check_options(options).map_err(|e| Error::Usage(e.to_string()))?;
    }
    let data = context.outputs.data_writer(&layout)?;
    let plotted = context.outputs.plot.is_some();
    let mut sink = Sink::new(options, data, plotted, initial_euler, context.interrupted);
    let usage = |e: tt_model::simulate::InputError| Error::Usage(e.to_string());
    let (outcome, check) = match context.check {
        None => (
            simulate_streaming(model, y0, options, &mut sink).map_err(usage)?,
            None,
        ),
        Some(tolerance) => {
            let mut checked = Checked {
                sink: &mut sink,
                thinned: Thinned::new(options),
            };
            let outcome = simulate_streaming(model, y0, options, &mut checked).map_err(usage)?;
            let thinned = checked.thinned;
            // an interrupted run, or an interrupted rerun, is not checked
            let check = if outcome.stop.kind() == "interrupted" {
                None
            } else {
                let (reference, samples) =
                    reference_run(model, y0, options, context.interrupted).map_err(usage)?;
                let runs = ((&outcome, &thinned), (&reference, &samples));
                (reference.stop.kind() != "interrupted")
                    .then(|| compare(model, options, runs.0, runs.1, tolerance))
            };
            (outcome, check)
        }
    };
    sink.finish(&outcome.last);
    if let Some(data) = sink.data.take() {
        context.data = Some((data, sink.data_error.take()));
    }
    Ok(Ran {
        outcome,
        plot: std::mem::take(&mut sink.plot),
        check,
    })
}
