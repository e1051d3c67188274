//! The descriptions that must compile: one test target, a module per
//! description (or family of descriptions), each deriving its bodies and
//! checking them in its tests. (The mistakes that must not compile are the
//! cases under `tests/ui/`: see `tests/compile_fail.rs`.)

mod crate_path;
mod disk_rim;
mod division_by_parameter;
mod eccentric_cylinder;
mod egg_contact;
mod frictionless;
mod gliding_hst;
mod shapes;
mod tippe_top;
mod unused_field;
mod viscous_plus_coulomb;
