//! [`Plan`]: a sweep's definition checked against its body: the axes (or the
//! Latin hypercube) resolved to keys, the run count, each run's values, and
//! the definition as one canonical line (the command line that makes it), so
//! that parts of the same sweep can be recognised.

use crate::output::number::shortest;
use crate::requests::{BodyRef, SweepRequest};
use crate::sweep::body::SweepBody;
use crate::sweep::fingerprint::hex;
use crate::sweep::grid::AxisSpec;
use crate::sweep::keys::{Key, resolve};
use crate::sweep::lhs::LatinHypercube;
use crate::sweep::shard::Shard;

/// The most runs a sweep may have.
pub const MAX_RUNS: usize = 100_000_000;

/// How the runs' values are chosen.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// Every combination of the axes, the last varying fastest.
    Product(Vec<AxisSpec>),
    /// Latin hypercube samples, each run's values made when asked.
    Lhs(LatinHypercube),
}

/// A checked sweep.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The arguments it was made from (with `--body-file-hash` the hash of
    /// the body file's content).
    pub args: SweepRequest,
    /// The body.
    pub body: SweepBody,
    /// The keys varied, in column order.
    pub keys: Vec<Key>,
    /// The values.
    pub design: Design,
    /// The number of runs.
    pub runs: usize,
    /// The part run here.
    pub shard: Shard,
}

impl Plan {
    /// Checks `args` against `body` (the body they name, [`SweepBody::load`]):
    /// at least one axis, known keys, no key twice, not `gamma` with `I1` (or
    /// `I3`), a key varied not also fixed by --param or --init, a run count
    /// within [`MAX_RUNS`].
    pub fn new(args: &SweepRequest, body: SweepBody) -> Result<Plan, String> {
        let (keys_written, design, runs) = if let Some(n) = args.lhs {
            if !args.grids.is_empty() || !args.lists.is_empty() {
                return Err(
                    "--lhs samples the --range keys; it does not combine with --grid or --list"
                        .into(),
                );
            }
            let n = usize::try_from(n)
                .ok()
                .filter(|n| *n <= MAX_RUNS)
                .ok_or_else(|| format!("--lhs {n}: at most {MAX_RUNS} samples"))?;
            let keys: Vec<String> = args.ranges.iter().map(|r| r.key.clone()).collect();
            let ranges: Vec<(f64, f64)> = args.ranges.iter().map(|r| (r.low, r.high)).collect();
            (
                keys,
                Design::Lhs(LatinHypercube::new(&ranges, n, args.seed)?),
                n,
            )
        } else {
            let axes: Vec<AxisSpec> = args.grids.iter().chain(&args.lists).cloned().collect();
            if axes.is_empty() {
                return Err(
                    "nothing to sweep: give at least one --grid KEY=START:END:COUNT, \
                     --list KEY=V1,V2,... or --lhs N with --range KEY=LOW:HIGH"
                        .into(),
                );
            }
            let mut runs = 1usize;
            for axis in &axes {
                runs = runs
                    .checked_mul(axis.values.len())
                    .filter(|&r| r <= MAX_RUNS)
                    .ok_or_else(|| format!("the sweep has more than {MAX_RUNS} runs"))?;
            }
            let keys = axes.iter().map(|a| a.key.clone()).collect();
            (keys, Design::Product(axes), runs)
        };
        let keys = keys_written
            .iter()
            .map(|k| resolve(&body, k))
            .collect::<Result<Vec<Key>, String>>()?;
        for (i, key) in keys.iter().enumerate() {
            if keys[..i].contains(key) {
                return Err(format!("the key {} is swept twice", key.name()));
            }
        }
        if keys.contains(&Key::Gamma)
            && keys
                .iter()
                .any(|k| matches!(k, Key::Param("I1") | Key::Param("I3")))
        {
            return Err(
                "gamma = I1/I3 is swept with I1 = gamma I3 at a fixed I3: do not sweep I1 or I3 with it"
                    .into(),
            );
        }
        for key in &keys {
            let fixed = match key {
                Key::Param(name) => args.params.iter().any(|(k, _)| k == name),
                Key::Gamma => args.params.iter().any(|(k, _)| k == "I1"),
                Key::Init(name) => args.init.iter().any(|(k, _)| k == name),
            };
            if fixed {
                return Err(format!(
                    "the key {} is swept and also fixed by --param/--init",
                    key.name()
                ));
            }
        }
        if args.check {
            tt_model::simulate::check_options(&args.integration.options())
                .map_err(|e| e.to_string())?;
        }
        let mut args = args.clone();
        if let SweepBody::File(file) = &body {
            args.body_file_hash = Some(file.hash);
        }
        Ok(Plan {
            shard: args.shard.unwrap_or(Shard::WHOLE),
            args,
            body,
            keys,
            design,
            runs,
        })
    }

    /// The values of run `index` (0-based), one per key.
    pub fn values(&self, index: usize) -> Vec<f64> {
        match &self.design {
            Design::Lhs(design) => design.point(index),
            Design::Product(axes) => {
                let mut rest = index;
                let mut values = vec![0.0; axes.len()];
                for (slot, axis) in axes.iter().enumerate().rev() {
                    let n = axis.values.len();
                    values[slot] = axis.values[rest % n];
                    rest /= n;
                }
                values
            }
        }
    }

    /// The body.
    pub fn body(&self) -> &SweepBody {
        &self.body
    }

    /// The definition as a command line, without the shard ([`definition`]).
    pub fn definition(&self) -> String {
        definition(&self.args)
    }

    /// The grid's axes, if the sweep is a product of exactly two.
    pub fn two_axes(&self) -> Option<(&AxisSpec, &AxisSpec)> {
        match &self.design {
            Design::Product(axes) if axes.len() == 2 => Some((&axes[0], &axes[1])),
            _ => None,
        }
    }
}

/// The definition of the sweep of `args` as a command line, without the
/// shard: every option that changes a run, numbers in their shortest
/// round-trip form; a body file by its path and the hash of its content.
pub fn definition(args: &SweepRequest) -> String {
    let a = args;
    let i = &a.integration;
    let text = |v: f64| shortest(v).unwrap_or_default();
    let body = match &a.body {
        BodyRef::File(path) => match a.body_file_hash {
            Some(hash) => format!(
                "--body-file {} --body-file-hash {}",
                path.display(),
                hex(hash)
            ),
            None => format!("--body-file {}", path.display()),
        },
        BodyRef::Loaded(loaded) => format!("--body-file <{}>", loaded.file.name),
        BodyRef::Builtin(body) => format!("--body {}", body.name()),
    };
    let mut words = vec![
        body,
        format!("--t-end {}", text(i.t_end)),
        format!("--rtol {}", text(i.rtol)),
        format!("--atol {}", text(i.atol)),
        format!("--dt {}", text(i.dt)),
        format!("--method {}", i.method.name()),
    ];
    if let Some(form) = i.form {
        words.push(format!("--form {}", form.name()));
    }
    words.push(format!("--max-steps {}", i.max_steps));
    for (key, value) in &a.params {
        words.push(format!("--param {key}={}", text(*value)));
    }
    for (key, value) in &a.init {
        words.push(format!("--init {key}={}", text(*value)));
    }
    for axis in &a.grids {
        words.push(format!("--grid {}", axis.canonical()));
    }
    for axis in &a.lists {
        words.push(format!("--list {}", axis.canonical()));
    }
    if let Some(n) = a.lhs {
        words.push(format!("--lhs {n} --seed {}", a.seed));
        for range in &a.ranges {
            words.push(format!("--range {}", range.canonical()));
        }
    }
    if a.check {
        words.push("--check".to_string());
    }
    words.join(" ")
}
