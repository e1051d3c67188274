//! The run of one form of a body's equations ([`run_form`]): its samples'
//! layout, the plot's panels chosen, the samples streamed to the outputs
//! through a [`Sink`]. Built-in bodies ([`crate::simulate::builtin`]) and
//! body files ([`crate::simulate::file`]) both run through it.

use std::io;

use tt_model::simulate::{Dynamics, Options, Outcome, Sample, simulate_streaming};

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
    /// The data writer after the run, with its first error.
    pub(crate) data: Option<(DataWriter, Option<io::Error>)>,
}

/// What a run gives the command.
pub(crate) struct Ran {
    pub(crate) outcome: Outcome,
    pub(crate) plot: Vec<Sample>,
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
    let data = context.outputs.data_writer(&layout)?;
    let plotted = context.outputs.plot.is_some();
    let mut sink = Sink::new(options, data, plotted, initial_euler, context.interrupted);
    let outcome = simulate_streaming(model, y0, options, &mut sink)
        .map_err(|e| Error::Usage(e.to_string()))?;
    sink.finish(&outcome.last);
    if let Some(data) = sink.data.take() {
        context.data = Some((data, sink.data_error.take()));
    }
    Ok(Ran {
        outcome,
        plot: std::mem::take(&mut sink.plot),
    })
}
