//! Placeholder until the generated bodies exist.
fn main() {}
