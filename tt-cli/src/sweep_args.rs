//! The command line of `tt sweep` and `tt sweep merge`, and the reader of a
//! sweep's definition line (the same arguments) that `tt sweep merge` hands
//! to tt-app ([`parse_definition`]).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use tt_app::requests::SweepRequest;
use tt_app::sweep::fingerprint::parse_hex;
use tt_app::sweep::grid::{AxisSpec, RangeSpec, parse_grid, parse_list, parse_range};
use tt_app::sweep::shard::Shard;

use crate::body_arg::BodyArg;
use crate::integration_args::IntegrationArgs;
use tt_app::inputs::parse_key_value;

/// `tt sweep [RUN OPTIONS]` or `tt sweep merge PARTS...`.
#[derive(Debug, Clone, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SweepCommand {
    /// Merge the parts of a sharded sweep.
    #[command(subcommand)]
    pub action: Option<SweepAction>,
    /// The sweep to run (boxed: the command line's other commands are smaller).
    #[command(flatten)]
    pub run: Box<SweepArgs>,
}

/// The subcommands of `tt sweep`.
#[derive(Debug, Clone, Subcommand)]
pub enum SweepAction {
    /// Join the CSV files of `tt sweep --shard I/N` into the CSV of the whole
    /// sweep (byte for byte the file the unsharded sweep writes), and draw
    /// its phase diagram. The parts must be of the same sweep (the definition
    /// in their first line), every part 1 to N exactly once, each complete;
    /// the body file of a sweep of one is read again, and must be unchanged.
    /// Exits with 2 if they are not, 1 if a file cannot be read or written.
    Merge(MergeArgs),
}

/// The arguments of `tt sweep merge`.
#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// The parts (the CSV files of `tt sweep --shard I/N`), in any order.
    #[arg(value_name = "PART.csv", required = true)]
    pub parts: Vec<PathBuf>,
    /// Write the merged CSV to PATH.
    #[arg(long, value_name = "PATH.csv")]
    pub output: Option<PathBuf>,
    /// Draw the phase diagram to PATH (.svg or .png; a sweep over two axes of --grid or --list).
    #[arg(long, value_name = "PATH")]
    pub plot: Option<PathBuf>,
}

/// The arguments of a sweep. The integration options are `tt simulate`'s
/// ([`IntegrationArgs`]), their help worded for a sweep's runs.
#[derive(Debug, Clone, Args)]
#[command(
    mut_arg("t_end", |a| a.help("The end time of every run (s)")),
    mut_arg("rtol", |a| a.help("The relative tolerance")),
    mut_arg("atol", |a| a.help("The absolute tolerance")),
    mut_arg("dt", |a| a.help("The interval at which the classifier looks at a run (s)")),
    mut_arg("form", |a| a.help("The form of the equations (default: vector where the body has it)")),
    mut_arg("max_steps", |a| a.help("The most solver steps a run may take (it is then classified invalid)"))
)]
pub struct SweepArgs {
    /// The body.
    #[arg(long, value_enum, default_value = "tippe-top")]
    pub body: BodyArg,
    /// A body described in a file instead of --body (docs/body-files.md),
    /// read and derived when the sweep starts: its keys are its parameters
    /// (and gamma where it has I1 and I3) and its state, its defaults the file's.
    #[arg(long, value_name = "PATH", conflicts_with = "body")]
    pub body_file: Option<PathBuf>,
    /// The FNV-1a hash of the body file's content that the sweep's definition
    /// line records: a file whose content has another hash is refused.
    #[arg(long, value_name = "HEX", requires = "body_file", value_parser = parse_hex, hide = true)]
    pub body_file_hash: Option<u64>,
    /// An axis: KEY=START:END:COUNT, COUNT evenly spaced values from START to
    /// END, both included (repeatable; the runs are every combination of the
    /// axes, the first axis of --grid, then --list, varying slowest). KEY is
    /// a parameter (`alpha`), `gamma` (= I1/I3: I3 keeps its value, I1 =
    /// gamma I3) or an initial coordinate (`init.omega3`, or plain `omega3`).
    #[arg(long = "grid", value_name = "KEY=START:END:COUNT", value_parser = parse_grid)]
    pub grids: Vec<AxisSpec>,
    /// An axis of given values: KEY=V1,V2,... (repeatable; after the --grid axes).
    #[arg(long = "list", value_name = "KEY=V1,V2,...", value_parser = parse_list)]
    pub lists: Vec<AxisSpec>,
    /// Latin hypercube sampling: N points over the --range keys (instead of --grid/--list).
    #[arg(long, value_name = "N", requires = "ranges", value_parser = clap::value_parser!(u64).range(1..=100_000_000))]
    pub lhs: Option<u64>,
    /// A key's interval for --lhs, KEY=LOW:HIGH (repeatable).
    #[arg(long = "range", value_name = "KEY=LOW:HIGH", value_parser = parse_range, requires = "lhs")]
    pub ranges: Vec<RangeSpec>,
    /// The seed of --lhs (the same seed, the same points).
    #[arg(long, default_value_t = 0, requires = "lhs")]
    pub seed: u64,
    /// A parameter held fixed, KEY=VALUE (repeatable; as in tt simulate).
    #[arg(long = "param", value_name = "KEY=VALUE", value_parser = parse_key_value)]
    pub params: Vec<(String, f64)>,
    /// An initial coordinate held fixed, KEY=VALUE (repeatable; as in tt simulate).
    #[arg(long = "init", value_name = "KEY=VALUE", value_parser = parse_key_value)]
    pub init: Vec<(String, f64)>,
    /// How each run is integrated (as in tt simulate).
    #[command(flatten)]
    pub integration: IntegrationArgs,
    /// Run only part I of N (1-based: `--shard $SLURM_ARRAY_TASK_ID/N` with
    /// `--array=1-N`): the runs whose index is I - 1 modulo N.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<Shard>,
    /// The number of threads (default: every core).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: Option<u16>,
    /// Write one CSV row per run to PATH.
    #[arg(long, value_name = "PATH.csv", default_value = "sweep.csv")]
    pub output: PathBuf,
    /// Draw the phase diagram to PATH (.svg or .png; a sweep over two axes of --grid or --list).
    #[arg(long, value_name = "PATH")]
    pub plot: Option<PathBuf>,
    /// Go on with a part of this sweep written before (by a sweep stopped
    /// with Ctrl-C or SIGTERM): its rows are checked and kept, only the runs
    /// after them are made. It may be the --output itself, replaced only
    /// when the new file is complete.
    #[arg(long, value_name = "PART.csv")]
    pub resume: Option<PathBuf>,
    /// Run each point again at rtol and atol 100 times smaller and write
    /// that run's class in a column `class_at_check`: the cells whose class
    /// depends on the tolerance show. Exits with 4 if any does.
    #[arg(long)]
    pub check: bool,
}

/// A sweep's definition line read back as arguments.
#[derive(Debug, Parser)]
#[command(name = "tt sweep", no_binary_name = true)]
struct Definition {
    #[command(flatten)]
    args: SweepArgs,
}

/// Reads the definition line of a sweep's part (the words after
/// `# tt sweep `) as `tt sweep` arguments: its request, or the kind of
/// clap's error.
pub fn parse_definition(line: &str) -> Result<SweepRequest, String> {
    Definition::try_parse_from(line.split_whitespace())
        .map(|definition| definition.args.request())
        .map_err(|e| e.kind().to_string())
}
