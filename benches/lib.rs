//! The criterion benchmarks of the workspace are the `[[bench]]` targets of this package; the library is empty.
