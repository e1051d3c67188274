//! The cross-checks of the workspace, in one test binary: each module
//! checks one part of the generated bodies against the paper's equations
//! transcribed by hand (`tests/paper`), against an independent derivation
//! (`tests/data`), against each other (limits and reductions) or against
//! physics (invariants, integration). One binary so that the test build
//! links once; `cargo test --test crosscheck MODULE::` runs one module.
//! The stress test is a target of its own (`tests/stress`), run by CI.

mod support;

mod analysis;
mod batch;
mod conservation;
mod inversion;
mod jacobian;
mod limits;
mod monitors;
mod new_body;
mod normal_force;
mod paper_equations;
mod printed_equations;
mod quantities;
mod reductions;
mod rolling;
mod shapes;
mod stiff_method;
mod tumbling;
mod typed_states;
mod validation;
mod vector_form;
mod verifying_limits;
