//! The human-readable summary printed by `tt simulate`.

use crate::simulation::Simulation;

/// The summary: what was run, the final state, the monitors, the work, why
/// the run stopped, and a `warning:` line for each monitor showing that the
/// result cannot be trusted.
pub fn summary(simulation: &Simulation) -> String {
    let outcome = &simulation.outcome;
    let mut lines = Vec::new();
    lines.push(format!(
        "{} from t = 0 to {} s ({}, rtol {:e}, atol {:e})",
        simulation.body,
        simulation.options.t_end,
        simulation.options.method,
        simulation.options.rtol,
        simulation.options.atol
    ));
    lines.extend(simulation.notes.iter().cloned());
    lines.push(match outcome.theta_crosses_half_pi {
        Some(t) => format!("theta first crosses pi/2 at t = {t:.6} s"),
        None => "theta does not cross pi/2".to_string(),
    });
    lines.push(format!(
        "final (t = {:.6} s): theta = {:.9} rad, omega3 = {:.9} rad/s",
        outcome.last.t,
        outcome.last.theta(),
        outcome.last.omega3()
    ));
    lines.push(format!(
        "energy lost: {:.6e} J ({:.4}% of {:.6e} J)",
        outcome.energy_lost(),
        100.0 * outcome.energy_lost() / outcome.first.energy,
        outcome.first.energy
    ));
    lines.push(match outcome.monitors.jellett_drift {
        Some(drift) if outcome.monitors.jellett_drift_absolute => {
            format!("largest drift of the Jellett integral (lambda(0) = 0): {drift:.3e} kg m^3/s")
        }
        Some(drift) => format!("largest relative drift of the Jellett integral: {drift:.3e}"),
        None => "Jellett integral: none for this body".to_string(),
    });
    lines.push(format!(
        "largest energy increase: {:.3e} J ({:.3e} relative)",
        outcome.monitors.energy_increase, outcome.monitors.energy_increase_relative
    ));
    if let Some(deviation) = outcome.monitors.axis_norm_deviation {
        lines.push(format!("largest | |e3| - 1 |: {deviation:.3e}"));
    }
    let stats = &outcome.stats;
    lines.push(format!(
        "steps: {} ({} accepted, {} rejected), rhs evaluations: {}, jacobian evaluations: {}",
        stats.steps(),
        stats.accepted_steps,
        stats.rejected_steps,
        stats.rhs_evaluations,
        stats.jacobian_evaluations
    ));
    lines.push(format!("wall time: {:.3} ms", 1e3 * stats.wall_time));
    lines.push(format!("stop: {}", outcome.stop));
    if let Some(signal) = crate::simulate::signals::during_write(&outcome.stop) {
        lines.push(format!(
            "signal: {} arrived after the run reached its stop, while the outputs were written; \
             they were written whole",
            signal.name()
        ));
    }
    for warning in &simulation.warnings {
        lines.push(format!("warning: {warning}"));
    }
    let mut text = lines.join("\n");
    text.push('\n');
    text
}
