//! Machine code for the engine's tapes ([`tt_symbolic::tape`]): a body
//! described in a file is derived when the program starts and has no Rust
//! the compiler could optimise, so its hottest programs (the right-hand
//! side) are compiled to machine code for the processor it runs on, through
//! [Cranelift](https://cranelift.dev), instead of being interpreted.
//!
//! [`Native::compile`] lowers a tape's [`Listing`](tt_symbolic::tape::Listing)
//! to a function `(constants, state, outputs)`: the same `f64` operations on
//! the same operands in an order that respects every dependency (Cranelift
//! neither reassociates nor contracts floating-point operations), with the
//! sine and cosine of theta from Rust's `f64::sin` and `f64::cos`, so the
//! machine code computes what the tape computes, bit for bit. The constants
//! (the parameters and what is computed from them alone) are read at each
//! call from the tape's [`Tape::constants`](tt_symbolic::tape::Tape::constants),
//! so one compiled function serves every parameter set: [`Native::for_tape`]
//! keeps each compiled listing for the life of the process.
//!
//! ```
//! use std::collections::HashMap;
//! use tt_jit::Native;
//! use tt_symbolic::dag::{Dag, Program};
//! use tt_symbolic::tape::Tape;
//! use tt_symbolic::{Coord, Poly, Var};
//! // p = R * nu_x * sin(theta) - 3
//! let p = &(&(&Poly::param("R") * &Poly::var(Var::State(Coord::NuX))) * &Poly::var(Var::Sin))
//!     - &Poly::int(3);
//! let mut dag = Dag::default();
//! let id = dag.poly(&p, &HashMap::new());
//! let program = Program { dag, outputs: vec![("p".into(), id)] };
//! let state = [Var::Theta, Var::State(Coord::NuX)];
//! let tape = Tape::compile(&program, &["p"], &state, &|name| (name == "R").then_some(2.0)).unwrap();
//! let native = Native::for_tape(&tape).unwrap();
//! let constants = tape.constants();
//! let (y, mut out) = ([0.5, 5.0], [0.0]);
//! native.eval(&constants, &y, &mut out);
//! assert_eq!(out[0], tape.eval_one(&y));
//! assert_eq!(out[0], 2.0 * 5.0 * 0.5f64.sin() - 3.0);
//! ```

#![warn(missing_docs)]

mod cache;
mod error;
mod lower;
mod native;

pub use error::JitError;
pub use native::Native;
