//! The run of a built-in body ([`SimulateBuiltin`], visited with the
//! body's type): its parameters and initial state from the request and the
//! registry's defaults, its vector form unless the Euler form is asked, and
//! the notes on a tippe top that cannot invert.

use tt_model::simulate::{EulerEquations, Options, VectorEquations};
use tt_model::{ContactBody, TippeTop, VectorForm};

use crate::Error;
use crate::defaults::values;
use crate::registry::{BodyEntry, BodyName, BodyVisitor};
use crate::requests::{FormName, SimulateRequest};
use crate::simulate::form::{Context, EULER_NAMES, Ran, run_form};
use crate::simulation::Simulation;

/// [`simulate_body`] for a built-in body's type: its vector form unless
/// `--form euler`, the Euler form of a body without one (and `--form vector`
/// refused).
pub(crate) struct SimulateBuiltin<'a, 'b> {
    pub(crate) args: &'a SimulateRequest,
    pub(crate) context: &'a mut Context<'b>,
}

impl BodyVisitor for SimulateBuiltin<'_, '_> {
    type Output = Result<Simulation, Error>;

    fn visit<B: ContactBody>(self, entry: &'static BodyEntry) -> Self::Output {
        if self.args.integration.form == Some(FormName::Vector) {
            return Err(Error::Usage(format!(
                "--form vector: the {} has only the Euler form",
                entry.name
            )));
        }
        simulate_body::<B>(self.args, entry, None, self.context)
    }

    fn visit_vector<B: VectorForm>(self, entry: &'static BodyEntry) -> Self::Output {
        simulate_body(
            self.args,
            entry,
            vector_runner::<B>(self.args),
            self.context,
        )
    }
}

/// Runs a body's vector form from an Euler initial state.
type Runner<B> = fn(B, &[f64], &Options, &mut Context<'_>) -> Result<Ran, Error>;

/// The vector form's runner, unless `--form euler` asks for the Euler form.
fn vector_runner<B: VectorForm>(args: &SimulateRequest) -> Option<Runner<B>> {
    if args.integration.form == Some(FormName::Euler) {
        return None;
    }
    Some(|body, euler0, options, context| {
        let y0 = body.euler_to_vector(euler0);
        let given = B::STATE
            .iter()
            .zip(euler0)
            .filter_map(|(name, value)| {
                let slot = EULER_NAMES.iter().position(|n| n == name)?;
                Some((slot, *value))
            })
            .collect();
        run_form(&VectorEquations::new(body), &y0, given, options, context)
    })
}

/// Builds the body `B` (of the registry entry `entry`) and its initial
/// state (Euler coordinates) from the arguments, and runs the vector form through `vector` if given, else the Euler form.
fn simulate_body<B: ContactBody>(
    args: &SimulateRequest,
    entry: &'static BodyEntry,
    vector: Option<Runner<B>>,
    context: &mut Context<'_>,
) -> Result<Simulation, Error> {
    let parameters = values(
        B::PARAMETERS,
        &args.params,
        "param",
        entry.name,
        &|name, given| entry.default_parameter(name, given),
    )
    .map_err(Error::Usage)?;
    let initial = values(B::STATE, &args.init, "init", entry.name, &|name, given| {
        Some(entry.default_initial(name, given))
    })
    .map_err(Error::Usage)?;
    let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
    let body =
        B::from_parameters(&numbers).map_err(|e| Error::Usage(format!("bad parameters: {e}")))?;
    let y0: Vec<f64> = initial.iter().map(|(_, v)| *v).collect();
    context.planar = !B::STATE.contains(&"omega3");
    let options = args.options();
    let ran = match vector {
        Some(run) => run(body, &y0, &options, context)?,
        None => run_form(
            &EulerEquations::new(body),
            &y0,
            Vec::new(),
            &options,
            context,
        )?,
    };
    let notes = inversion_notes(args.body.builtin(), &numbers, &y0);
    let warnings = ran.outcome.monitors.warnings(&options);
    Ok(Simulation {
        body: entry.name,
        parameters,
        initial,
        options,
        outcome: ran.outcome,
        plot_samples: ran.plot,
        warnings,
        notes,
        output_errors: Vec::new(),
        check: ran.check,
    })
}

/// For a valid tippe top that cannot invert, why (not an error: the run goes
/// on): the moments of inertia outside 1 - alpha < gamma < 1 + alpha, or the
/// Jellett integral below the threshold above which only the inverted spinning
/// state is stable.
fn inversion_notes(body: Option<BodyName>, parameters: &[f64], euler: &[f64]) -> Vec<String> {
    if body != Some(BodyName::TippeTop) || euler.len() != 6 {
        return Vec::new();
    }
    let Ok(top) = TippeTop::from_parameters(parameters) else {
        return Vec::new();
    };
    let Ok(analysis) = tt_model::analysis::TippeTopAnalysis::new(&top) else {
        return Vec::new();
    };
    let mut notes = Vec::new();
    if !analysis.tumbling_at_every_inclination() {
        notes.push(format!(
            "this top cannot invert: gamma = I1/I3 = {:.4} is outside (1 - alpha, 1 + alpha) = ({:.4}, {:.4})",
            analysis.gamma(),
            1.0 - top.alpha,
            1.0 + top.alpha
        ));
    }
    if let Ok(threshold) = analysis.lambda_threshold() {
        let lambda = analysis.jellett(&tt_model::EulerState::from_slice(euler));
        if lambda.abs() <= threshold {
            notes.push(format!(
                "this spin cannot force inversion: |lambda| = {:.4e} is not above the threshold {:.4e} kg m^3/s",
                lambda.abs(),
                threshold
            ));
        }
    }
    notes
}
