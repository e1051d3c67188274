//! Integration of the generated equations of motion (work in progress: see issue 3).
