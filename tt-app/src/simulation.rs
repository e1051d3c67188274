//! [`Simulation`]: one `tt simulate` run as the outputs see it (what it was
//! made from, its outcome, the samples kept for the plot, the monitors'
//! verdict), below the command that makes it and the files that write it.

use tt_model::simulate::{Check, MonitorWarning, Options, Outcome, Sample};

/// A run that was made: what it was made from and its outcome.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The body's name.
    pub body: &'static str,
    /// The parameters, in the body's order.
    pub parameters: Vec<(&'static str, f64)>,
    /// The initial state, in the body's order.
    pub initial: Vec<(&'static str, f64)>,
    /// The options.
    pub options: Options,
    /// The outcome (its `samples` are empty: they were written as they came).
    pub outcome: Outcome,
    /// The samples kept for the plot: every one for runs of up to
    /// [`crate::simulate::sink::PLOT_POINTS`] samples, evenly thinned beyond, and the final state.
    pub plot_samples: Vec<Sample>,
    /// What the monitors say against the tolerance (empty if the run can be trusted).
    pub warnings: Vec<MonitorWarning>,
    /// What the paper's analysis says of this run (for the tippe top: whether it can invert).
    pub notes: Vec<String>,
    /// The outputs that could not be written (the run itself is complete).
    pub output_errors: Vec<String>,
    /// The comparison with the rerun at a tighter tolerance, if asked for.
    pub check: Option<Check>,
}

impl Simulation {
    /// Whether the run was checked against its rerun and they disagree.
    pub fn check_disagrees(&self) -> bool {
        self.check.as_ref().is_some_and(|c| !c.agrees)
    }
}
