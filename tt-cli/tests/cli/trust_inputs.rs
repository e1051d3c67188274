//! Inputs that must not crash or exhaust the machine: deep or long body files, expressions that grow, files of any size or kind.
