//! `tt simulate --plot`: an SVG of theta, energy, g_n and omega3 against t,
//! in stacked panels (plotters' SVG backend: no fonts or bitmaps needed).

use plotters::prelude::*;
use tt_model::simulate::Sample;

use crate::simulation::Simulation;

/// The size of the picture (pixels).
const SIZE: (u32, u32) = (900, 1200);

/// A panel: its axis label and how to read its quantity from a sample.
struct Panel {
    label: &'static str,
    value: fn(&Sample) -> f64,
}

const PANELS: [Panel; 4] = [
    Panel {
        label: "theta [rad]",
        value: |s| s.theta(),
    },
    Panel {
        label: "energy [J]",
        value: |s| s.energy,
    },
    Panel {
        label: "g_n [N]",
        value: |s| s.g_n,
    },
    Panel {
        label: "omega3 [rad/s]",
        value: |s| s.omega3(),
    },
];

/// The range of the finite `values`, widened a little (and made non-empty).
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (low, high) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if low > high {
        return (-1.0, 1.0);
    }
    let pad = if high > low {
        0.05 * (high - low)
    } else {
        0.05 * low.abs().max(1e-12)
    };
    (low - pad, high + pad)
}

/// The plot of `simulation` (its [`Simulation::plot_samples`]) as SVG text.
pub fn render_svg(simulation: &Simulation) -> Result<String, String> {
    let mut svg = String::new();
    draw(&mut svg, simulation)?;
    Ok(svg)
}

/// Draws the plot of `simulation` into `svg`.
fn draw(svg: &mut String, simulation: &Simulation) -> Result<(), String> {
    let samples = &simulation.plot_samples;
    let t_end = samples
        .last()
        .map_or(simulation.options.t_end, |s| s.t)
        .max(simulation.options.dt);
    let root = SVGBackend::with_string(svg, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let title = format!(
        "tt simulate: {} ({})",
        simulation.body,
        simulation.outcome.stop.kind()
    );
    let root = root
        .titled(&title, ("sans-serif", 20))
        .map_err(|e| e.to_string())?;
    let areas = root.split_evenly((PANELS.len(), 1));
    for (panel, area) in PANELS.iter().zip(&areas) {
        let (low, high) = range(samples.iter().map(panel.value));
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..t_end, low..high)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("t [s]")
            .y_desc(panel.label)
            .y_label_formatter(&|v| format!("{v:.3e}"))
            .draw()
            .map_err(|e| e.to_string())?;
        let points = samples
            .iter()
            .map(|s| (s.t, (panel.value)(s)))
            .filter(|(_, v)| v.is_finite());
        chart
            .draw_series(LineSeries::new(points, &BLUE))
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        assert_eq!(range([].into_iter()), (-1.0, 1.0));
        assert_eq!(range([f64::NAN].into_iter()), (-1.0, 1.0));
        let (lo, hi) = range([1.0, 3.0, f64::INFINITY].into_iter());
        assert!(lo < 1.0 && hi > 3.0 && hi < 4.0);
        let (lo, hi) = range([2.0, 2.0].into_iter());
        assert!(lo < 2.0 && hi > 2.0);
    }
}
