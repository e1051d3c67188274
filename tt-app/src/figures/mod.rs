//! The figures: the plots of a run and of a sweep's phase diagram
//! ([`plot`]), and the paper's figures of the tippe top's analysis, the
//! minimal surface F(D, lambda) ([`surface`], Fig. 3) and the effective
//! potential along an inversion ([`potential`], Fig. 4), which share the top
//! of their parameters, the analysis's verdicts and the output file
//! ([`shared`], its items re-exported here).

pub mod plot;
pub mod potential;
pub mod shared;
pub mod surface;

pub use shared::{
    Written, analysis, below_threshold, cannot_invert, colour, create_output, jellett, number,
    tippe_top, write_output,
};
