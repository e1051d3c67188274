//! [`Code`]: one program of an interpreted body, evaluated by its tape or,
//! with the `jit` feature, by the tape's machine code (`tt-jit`), which
//! computes the same values bit for bit.

use tt_symbolic::tape::Tape;

/// How an [`InterpretedBody`](super::InterpretedBody) evaluates its programs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Evaluation {
    /// By the engine's interpreter ([`tt_symbolic::tape`]).
    Tape,
    /// As machine code for this processor, compiled when the body is built
    /// (once per process for each program: the bodies of one description
    /// with other parameter values share it). Needs the `jit` feature;
    /// without it, or where no code can be made, the interpreter.
    Native,
}

impl Default for Evaluation {
    /// [`Evaluation::Native`] with the `jit` feature, else [`Evaluation::Tape`].
    fn default() -> Evaluation {
        if cfg!(feature = "jit") {
            Evaluation::Native
        } else {
            Evaluation::Tape
        }
    }
}

/// A program compiled for evaluation.
#[derive(Debug)]
pub(super) struct Code {
    tape: Tape,
    #[cfg(feature = "jit")]
    native: Option<(std::sync::Arc<tt_jit::Native>, Vec<f64>)>,
}

impl Code {
    /// `tape`, with its machine code if `evaluation` asks for it and it can be made.
    #[cfg_attr(not(feature = "jit"), allow(unused_variables))]
    pub(super) fn new(tape: Tape, evaluation: Evaluation) -> Code {
        #[cfg(feature = "jit")]
        {
            let native = match evaluation {
                Evaluation::Native => tt_jit::Native::for_tape(&tape)
                    .ok()
                    .map(|code| (code, tape.constants())),
                Evaluation::Tape => None,
            };
            Code { tape, native }
        }
        #[cfg(not(feature = "jit"))]
        Code { tape }
    }

    /// This program with the parameter values of `value`: the tape's
    /// constants computed again, the machine code shared.
    pub(super) fn with_parameters(&self, value: &dyn Fn(&str) -> Option<f64>) -> Code {
        let tape = rebind(&self.tape, value);
        #[cfg(feature = "jit")]
        {
            let native = self
                .native
                .as_ref()
                .map(|(code, _)| (std::sync::Arc::clone(code), tape.constants()));
            Code { tape, native }
        }
        #[cfg(not(feature = "jit"))]
        Code { tape }
    }

    /// How this program is evaluated.
    pub(super) fn evaluation(&self) -> Evaluation {
        #[cfg(feature = "jit")]
        if self.native.is_some() {
            return Evaluation::Native;
        }
        Evaluation::Tape
    }

    /// The number of outputs.
    pub(super) fn len(&self) -> usize {
        self.tape.len()
    }

    /// Evaluates the outputs at `y` into `out`.
    pub(super) fn eval(&self, y: &[f64], out: &mut [f64]) {
        #[cfg(feature = "jit")]
        if let Some((code, constants)) = &self.native {
            return code.eval(constants, y, out);
        }
        self.tape.eval(y, out)
    }

    /// The first output's value at `y`.
    pub(super) fn eval_one(&self, y: &[f64]) -> f64 {
        let mut out = [0.0];
        self.eval(y, &mut out);
        out[0]
    }
}

/// `tape` with the parameter values of `value` (every parameter of a body has one).
pub(crate) fn rebind(tape: &Tape, value: &dyn Fn(&str) -> Option<f64>) -> Tape {
    tape.with_parameters(value)
        .unwrap_or_else(|e| panic!("internal: a parameter of the body has no value: {e}"))
}
