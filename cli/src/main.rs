//! `dobc`: reproduce Chen & Chen (2010), and run its scenarios or your own.
//!
//! * `dobc reproduce [--out DIR]` runs every canonical scenario and writes
//!   their records, the paper's Figures 1–14 (and more) as SVG and PNG, and
//!   `summary.md` / `summary.json` with the metrics and the checks against
//!   the paper's figures.
//! * `dobc run NAME` or `dobc run --config FILE.toml` runs one scenario into
//!   `DIR/NAME.csv`; `dobc run NAME --dump-config` prints it as TOML.
//! * `dobc verify NAME` checks a scenario's Lyapunov claim along its run.
//! * `dobc compare NAME --observers ndo,eso,…` runs one scenario with several
//!   observers and writes their records, `compare.md` / `compare.json` and
//!   overlay figures.
//! * `dobc list` names the canonical scenarios.

mod compare;
mod verify;

use clap::{Parser, Subcommand};
use dobc_scenarios::{CANONICAL_NAMES, CsvSink, ScenarioError, ScenarioSpec, Summary, VARIANT_NAMES, canonical};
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
    /// Reproduce the paper: run every scenario, draw the figures, write summary.md and summary.json.
    Reproduce(ReproduceArgs),
    /// List the canonical scenarios.
    List,
    /// Run one scenario (canonical, or from a TOML file) and write its record to DIR/NAME.csv.
    Run(RunArgs),
    /// Check a scenario's Lyapunov claim along its run and pointwise around it.
    Verify(verify::VerifyArgs),
    /// Run one scenario with several observers and compare them (records, compare.md, compare.json, figures).
    Compare(compare::CompareArgs),
}

#[derive(Debug, clap::Args)]
struct ReproduceArgs {
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Shorten every scenario to this horizon (s); the paper checks are then not meaningful.
    #[arg(long, allow_negative_numbers = true)]
    t_end: Option<f64>,
}

#[derive(Debug, clap::Args)]
struct RunArgs {
    /// Scenario name (see `dobc list`).
    #[arg(required_unless_present = "config", conflicts_with = "config")]
    name: Option<String>,
    /// Run the scenario described in this TOML file (see `--dump-config` for the layout).
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// Print the scenario as TOML (after any overrides) instead of running it.
    #[arg(long)]
    dump_config: bool,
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
    let result = match cli.command {
        Command::List => {
            for name in CANONICAL_NAMES.iter().chain(VARIANT_NAMES) {
                let spec = canonical(name).map(|s| s.description).unwrap_or_default();
                println!("{name:<40} {spec}");
            }
            Ok(())
        }
        Command::Run(args) => run(&args),
        Command::Reproduce(args) => reproduce(&args),
        Command::Compare(args) => compare::main(&args),
        // verify has three outcomes (holds, fails, no claim): its own exit code.
        Command::Verify(args) => return verify::main(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn reproduce(args: &ReproduceArgs) -> Result<(), String> {
    let start = std::time::Instant::now();
    let options = dobc_reproduce::Options {
        t_end: args.t_end,
        ..dobc_reproduce::Options::new(&args.out)
    };
    let report = dobc_reproduce::reproduce(&options).map_err(|e| e.to_string())?;
    let elapsed = start.elapsed();
    for s in &report.scenarios {
        let verdict = if s.pass { "pass" } else { "FAIL" };
        let outcome = match &s.outcome {
            dobc_reproduce::Outcome::Completed => "completed".to_string(),
            dobc_reproduce::Outcome::Failed { t, .. } => format!("failed at t = {t:.3} s"),
        };
        println!("{:<40} {outcome:<28} {verdict}", s.name);
    }
    let drawn = report
        .figures
        .iter()
        .filter(|f| matches!(f.status, dobc_reproduce::FigureStatus::Rendered { .. }))
        .count();
    println!("figures: {drawn} drawn (SVG + PNG)");
    for (file, reason) in report.skipped_figures() {
        println!("  {file}: skipped: {reason}");
    }
    for f in &report.figures {
        if let dobc_reproduce::FigureStatus::Failed { error } = &f.status {
            println!("  {}: FAILED: {error}", f.file);
        }
    }
    println!(
        "summary: {} and {}",
        args.out.join("summary.md").display(),
        args.out.join("summary.json").display()
    );
    println!("took {:.2} s", elapsed.as_secs_f64());
    if !report.all_figures_drawn {
        return Err("some figures could not be drawn".into());
    }
    if !report.all_checks_pass {
        return Err(format!(
            "some checks against the paper fail: see {}",
            args.out.join("summary.md").display()
        ));
    }
    Ok(())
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

fn load_spec(args: &RunArgs) -> Result<ScenarioSpec, String> {
    if let Some(path) = &args.config {
        return dobc_scenarios::load_toml_file(path).map_err(|e| format!("{}: {e}", path.display()));
    }
    let name = args.name.as_deref().unwrap_or_default();
    canonical(name).ok_or_else(|| {
        format!(
            "unknown scenario `{name}`; known: {}, {}",
            CANONICAL_NAMES.join(", "),
            VARIANT_NAMES.join(", ")
        )
    })
}

fn run(args: &RunArgs) -> Result<(), String> {
    let mut spec = load_spec(args)?;
    apply_overrides(&mut spec, args)?;
    if args.dump_config {
        print!("{}", dobc_scenarios::to_toml(&spec).map_err(|e| e.to_string())?);
        return Ok(());
    }
    // A bad value is reported before any file is created.
    dobc_scenarios::validate(&spec).map_err(|e| e.to_string())?;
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
