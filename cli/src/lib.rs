//! The `dobc` command (its binary, src/main.rs, calls [`main`]): reproduce
//! Chen & Chen (2010), and run its scenarios or your own.
//!
//! * `dobc reproduce [--out DIR]` runs every canonical scenario and writes
//!   their records, the paper's Figures 1–14 (and more) as SVG and PNG, and
//!   `summary.md` / `summary.json` with the metrics and the checks against
//!   the paper's figures.
//! * `dobc run NAME` or `dobc run --config FILE.toml` runs one scenario into
//!   `DIR/NAME.csv` (and `DIR/NAME.status.json`); `dobc run NAME
//!   --dump-config` prints it as TOML.
//! * `dobc verify NAME` (or `--config FILE.toml`) checks a scenario's
//!   Lyapunov claim along its run (built with the `verify` feature; without
//!   it the subcommand says how to get it).
//! * `dobc compare NAME --observers ndo,eso,…` runs one scenario with several
//!   observers (or controllers) and writes their records, `compare.md` /
//!   `compare.json` and overlay figures.
//! * `dobc sweep NAME --samples N --seed S [--vary KEY=LO..HI …]` runs a
//!   Monte Carlo sweep into `DIR/sweep.csv`, `sweep.md`, `sweep.json`;
//!   `--shard K/M` and `dobc sweep merge` split it over machines.
//! * `dobc list` names the canonical scenarios.
//!
//! Every output file is written under a temporary name and renamed into
//! place ([atomic output](dobc_io#atomic-output)); the exit codes are in
//! [`exit::EXIT_CODES`].

mod compare;
mod exit;
mod interrupt;
mod limits;
mod output;
mod record;
mod reproduce;
mod run;
mod sampling;
mod sweep;
#[cfg(feature = "verify")]
mod verify;
#[cfg(not(feature = "verify"))]
#[path = "verify_absent.rs"]
mod verify;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use dobc_scenarios::{CANONICAL_NAMES, ScenarioSpec, VARIANT_NAMES, canonical};
use exit::Failure;
use output::Out;
use std::path::Path;
use std::process::ExitCode;

const ABOUT: &str = "Disturbance-observer-based sliding-mode control (Chen & Chen 2010): \
reproduce the paper, run scenarios (canonical or from TOML files) into CSV records, \
and check their Lyapunov claims.";

const AFTER_HELP: &str = "\
Examples:
  dobc list                                   the canonical scenarios
  dobc run pendulum-sat --out out             writes out/pendulum-sat.csv
  dobc run pendulum-sat --dump-config > mine.toml
  dobc run --config mine.toml --out out       a scenario from a file
  dobc verify pendulum-constant-disturbance   check Theorem 1 along the run
  dobc compare pendulum-tracking --observers ndo,eso,harmonic --out cmp
  dobc compare arm-tracking --out cmp         the observers on the 3-state arm
  dobc reproduce --out out                    every scenario, figure and summary
  dobc sweep pendulum-sat --samples 400 --seed 7   Monte Carlo over x(0) and d

Run `dobc help COMMAND` for a command's options.";

/// The `dobc` command line.
#[derive(Debug, Parser)]
#[command(name = "dobc", version, about = ABOUT, after_help = AFTER_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Reproduce the paper: run every scenario, draw the figures, write summary.md and summary.json.
    Reproduce(reproduce::ReproduceArgs),
    /// List the canonical scenarios.
    List,
    /// Run one scenario (canonical, or from a TOML file) and write its record to DIR/NAME.csv.
    Run(run::RunArgs),
    /// Check a scenario's Lyapunov claim along its run and pointwise around it.
    Verify(verify::VerifyArgs),
    /// Run one scenario with several observers and compare them (records, compare.md, compare.json, figures).
    Compare(compare::CompareArgs),
    /// Monte Carlo: run a scenario at sampled initial states, disturbances and parameters (DIR/sweep.csv, .md, .json).
    Sweep(sweep::SweepArgs),
}

/// Runs the `dobc` command on the process's arguments: what the binary's
/// `main` (src/main.rs) calls. The command lives in this library target so
/// that cargo compiles it, with the verifiers' dual-number loops it
/// instantiates, beside dobc-scenarios' code generation (a library waits
/// only for its dependencies' metadata, a binary for their whole build);
/// docs/performance.md#build-cost has the rebuild times.
pub fn main() -> ExitCode {
    let command = Cli::command().after_long_help(format!("{AFTER_HELP}\n\n{}", exit::EXIT_CODES));
    let cli = match command.try_get_matches().and_then(|m| Cli::from_arg_matches(&m)) {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version go to standard output (exit 0); usage errors
            // to standard error (exit 2). A closed pipe is not an error.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let mut out = Out::default();
    let result = match cli.command {
        Command::List => {
            list(&mut out);
            Ok(())
        }
        Command::Run(args) => {
            interrupt::install();
            run::main(&args, &mut out)
        }
        Command::Reproduce(args) => {
            interrupt::install();
            reproduce::main(&args, &mut out)
        }
        Command::Verify(args) => {
            interrupt::install();
            verify::main(&args, &mut out)
        }
        Command::Compare(args) => {
            interrupt::install();
            compare::main(&args, &mut out)
        }
        Command::Sweep(args) => {
            interrupt::install();
            sweep::main(&args, &mut out)
        }
    };
    // A failed write to standard output is an I/O error unless the command
    // failed already (its own failure is the one to report).
    let result = result.and_then(|()| out.finish());
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            if !failure.message().is_empty() {
                errln!("error: {}", failure.message());
            }
            failure.exit_code()
        }
    }
}

fn list(out: &mut Out) {
    for name in CANONICAL_NAMES.iter().chain(VARIANT_NAMES) {
        let spec = canonical(name).map(|s| s.description).unwrap_or_default();
        outln!(out, "{name:<40} {spec}");
    }
}

/// The scenario named `name`, or the one in the file `config`.
fn load_spec(name: Option<&str>, config: Option<&Path>, command: &str) -> Result<ScenarioSpec, Failure> {
    match (name, config) {
        (_, Some(path)) => {
            dobc_scenarios::load_toml_file(path).map_err(|e| Failure::Usage(format!("{}: {e}", path.display())))
        }
        (Some(name), None) => canonical(name).ok_or_else(|| {
            Failure::Usage(format!(
                "unknown scenario `{name}`; known: {}, {} (or give a scenario file with --config FILE.toml)",
                CANONICAL_NAMES.join(", "),
                VARIANT_NAMES.join(", ")
            ))
        }),
        (None, None) => Err(Failure::Usage(format!(
            "`dobc {command}` needs a scenario: a NAME (see `dobc list`) or --config FILE.toml\n\n\
             Usage: dobc {command} NAME [OPTIONS]\n       dobc {command} --config FILE.toml [OPTIONS]\n\n\
             For more information, try 'dobc {command} --help'."
        ))),
    }
}

/// Parses a whole number ≥ 1 (for counts), also written as a whole float
/// (`4e9`), so that `-1` or `0` is refused naming the bound rather than as an
/// unknown flag.
fn count_at_least_one(s: &str) -> Result<u64, String> {
    if let Ok(v) = s.trim().parse::<i128>() {
        return if (1..=u64::MAX as i128).contains(&v) {
            Ok(v as u64)
        } else {
            Err(format!("{v} must be a whole number >= 1"))
        };
    }
    match s.trim().parse::<f64>() {
        Ok(v) if v >= 1.0 && v.fract() == 0.0 && v <= u64::MAX as f64 => Ok(v as u64),
        Ok(v) => Err(format!("{v} must be a whole number >= 1")),
        Err(_) => Err(format!("`{s}` is not a whole number (>= 1 expected)")),
    }
}

/// Refuses a list flag (`--controllers sta,sta`, `--set k=1 --set k=2`)
/// that names an entry twice, naming the flag and the entry: a duplicate
/// would run twice, or silently keep only the last value.
fn refuse_duplicates<'a>(flag: &str, entries: impl IntoIterator<Item = &'a str>) -> Result<(), Failure> {
    let mut seen = std::collections::BTreeSet::new();
    for e in entries {
        if !seen.insert(e) {
            return Err(Failure::Usage(format!("{flag}: `{e}` is given twice")));
        }
    }
    Ok(())
}

/// Parses a number (any sign: the bounds are checked by the scenario's
/// validation, which names the key).
fn number(s: &str) -> Result<f64, String> {
    s.trim().parse::<f64>().map_err(|_| format!("`{s}` is not a number"))
}
