//! The tests of the fixes made to the vendored `differential-equations`
//! (vendor/differential-equations, VENDORED.md), run here because the
//! vendored crate is not a member of the workspace: each fails with the
//! published 0.7.0.

include!("../../vendor/differential-equations/tests/dop853_dense_output.rs");

mod radau5_scalar_tolerance {
    include!("../../vendor/differential-equations/tests/radau5_scalar_tolerance.rs");
}

mod dop853_lazy_dense_output {
    include!("../../vendor/differential-equations/tests/dop853_lazy_dense_output.rs");
}

mod radau5_lu_refresh {
    include!("../../vendor/differential-equations/tests/radau5_lu_refresh.rs");
}
