//! [`SurfaceRequest`] and [`PotentialRequest`]: the paper's figures of the
//! tippe top's analysis (Fig. 3 and Fig. 4).

use std::path::PathBuf;

/// The minimal surface F(D, lambda) (`tt surface`).
#[derive(Debug, Clone)]
pub struct SurfaceRequest {
    /// The figure's file: SVG if it ends in .svg, PNG if in .png.
    pub output: PathBuf,
    /// The tippe top's parameters that differ from the paper's.
    pub params: Vec<(String, f64)>,
    /// The Jellett integral of the marked inversion (default 10
    /// lambda_thres, or the run's with a trajectory).
    pub lambda: Option<f64>,
    /// The CSV of a run whose path (D(t), lambda(t)) is drawn.
    pub trajectory: Option<PathBuf>,
}

/// The effective potential along an inversion (`tt potential`).
#[derive(Debug, Clone)]
pub struct PotentialRequest {
    /// The figure's file: SVG if it ends in .svg, PNG if in .png.
    pub output: PathBuf,
    /// The tippe top's parameters that differ from the paper's.
    pub params: Vec<(String, f64)>,
    /// The Jellett integral (default 10 lambda_thres).
    pub lambda: Option<f64>,
    /// The number of curves, D evenly spaced from D_0 to D_1 (2 to 40).
    pub curves: u32,
    /// The CSV of a run whose theta(t) is marked.
    pub trajectory: Option<PathBuf>,
    /// Theta in degrees instead of radians.
    pub degrees: bool,
}
