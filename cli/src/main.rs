//! `dobc`: run the canonical scenarios of Chen & Chen (2010).

mod csv_sink;
mod verify;

use clap::{Parser, Subcommand};
use csv_sink::CsvSink;
use dobc_scenarios::{CANONICAL_NAMES, ScenarioError, ScenarioSpec, Summary, canonical};
use std::fs::File;
use std::io::BufWriter;
use std::path::PathBuf;
use std::process::ExitCode;

/// Disturbance-observer-based sliding-mode control: scenarios and records.
#[derive(Debug, Parser)]
#[command(name = "dobc", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// List the canonical scenarios.
    List,
    /// Run one scenario and write its record to DIR/NAME.csv.
    Run(RunArgs),
    /// Check a scenario's Lyapunov claim along its run and pointwise around it.
    Verify(verify::VerifyArgs),
}

#[derive(Debug, clap::Args)]
struct RunArgs {
    /// Scenario name (see `dobc list`).
    name: String,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Override the horizon (s).
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
    /// Override the RK4 step (s).
    #[arg(long, allow_negative_numbers = true)]
    dt: Option<f64>,
    /// Override the initial state, e.g. `--x0 2,1`.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    x0: Option<Vec<f64>>,
    /// Record every K-th step (the last is always recorded).
    #[arg(long, default_value_t = 1)]
    record_every: usize,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::List => {
            for name in CANONICAL_NAMES {
                let spec = canonical(name).map(|s| s.description).unwrap_or_default();
                println!("{name:<40} {spec}");
            }
            ExitCode::SUCCESS
        }
        Command::Run(args) => match run(&args) {
            Ok(()) => ExitCode::SUCCESS,
            Err(message) => {
                eprintln!("error: {message}");
                ExitCode::FAILURE
            }
        },
        Command::Verify(args) => verify::main(&args),
    }
}

fn apply_overrides(spec: &mut ScenarioSpec, args: &RunArgs) -> Result<(), String> {
    if let Some(t_end) = args.t_end {
        spec.t_end = t_end;
    }
    if let Some(dt) = args.dt {
        match &mut spec.integrator {
            dobc_scenarios::IntegratorSpec::Rk4 { dt: h } => *h = dt,
            other => {
                return Err(format!(
                    "--dt applies to the rk4 integrator, this scenario uses {other:?}"
                ));
            }
        }
    }
    if let Some(x0) = &args.x0 {
        spec.x0 = x0.clone();
    }
    Ok(())
}

fn print_summary(s: &Summary) {
    println!(
        "{}: t = {} s, steps = {}, final |x - x_ref| = {:.3e}, max |u| = {:.4}",
        s.name, s.t_final, s.steps, s.final_error, s.max_abs_u
    );
}

fn run(args: &RunArgs) -> Result<(), String> {
    let mut spec = canonical(&args.name).ok_or_else(|| {
        format!(
            "unknown scenario `{}`; known: {}",
            args.name,
            CANONICAL_NAMES.join(", ")
        )
    })?;
    apply_overrides(&mut spec, args)?;
    std::fs::create_dir_all(&args.out).map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let path = args.out.join(format!("{}.csv", spec.name));
    let file = File::create(&path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut sink = CsvSink::new(BufWriter::new(file));
    let result = dobc_scenarios::run::<f64, _>(&spec, args.record_every, &mut sink);
    sink.finish()
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    match result {
        Ok(summary) => {
            print_summary(&summary);
            println!("record: {}", path.display());
            Ok(())
        }
        Err(ScenarioError::Run(failure)) => {
            print_summary(&failure.summary);
            println!("record (up to the failure): {}", path.display());
            Err(failure.error.to_string())
        }
        Err(e) => {
            // Nothing ran: leave no empty record behind.
            let _ = std::fs::remove_file(&path);
            Err(e.to_string())
        }
    }
}
