//! `dobc run`: one scenario into `DIR/NAME.csv` and `DIR/NAME.status.json`.

use crate::exit::Failure;
use crate::limits::{DEFAULT_MAX_RECORD_GB, DEFAULT_MAX_STEPS_RUN, check_record, check_steps, estimated_rows};
use crate::output::Out;
use crate::record::RecordSink;
use crate::{errln, outln};
use dobc_core::{EvalError, SimError};
use dobc_io::{AtomicFile, RunStatus};
use dobc_scenarios::{IntegratorSpec, ScenarioError, ScenarioSpec, SpecEditor, Summary};
use std::path::PathBuf;

const AFTER_HELP: &str = "\
The record DIR/NAME.csv has one header line, then one row per RK4 step
(with --sample-period: per sample; every K-th with --record-every K, and
always the last), values in shortest round-trip form:
  t, x1, x2, x1_ref, x2_ref, u, d, d_hat, sigma
(the contract columns), then the truth's parts delta_f_1, delta_f_2,
g1_delta_u_1, g1_delta_u_2, d_lumped, and, for the adaptive scenarios,
W_hat_norm, eps_hat, rho_hat_1 … rho_hat_p. An empty field is a signal the
scenario does not have (d_hat, sigma without observer or controller).

Sampled-data loop (--sample-period, or a [sampling] table in the file):
observer and controller run once a sample at the measured x, u is held
until the next sample through the actuator's limits, and the plant is
integrated in between (RK4, ceil(Ts/dt) substeps a sample). A row is a
sample: x the true state, u the held u applied from that sample, d the
true disturbance, d_hat and sigma as the controller computed them from the
measured x; the record adds u_cmd (the command before the actuator) and
x1_meas, x2_meas (the measured x). --u-max, --u-rate-max, --noise-std,
--quantum, --seed and --delay-samples need a sampled-data loop.

Beside it, DIR/NAME.status.json says how the run ended: \"status\":
\"completed\", or \"failed\" with the time of the last row and the error.
A failed run (for example `--x0 2,1` on pendulum-sat: the pole passes
|x1| = pi/2, where the input has no authority) keeps its record up to the
failure and exits 1. Both files are written under a temporary name and
renamed into place: an interrupted run leaves an earlier record untouched.

Examples:
  dobc run pendulum-sat --out out
  dobc run pendulum-sat --x0 -0.2,0.1 --t-end 10
  dobc run pendulum-sat --set 'truth.disturbance[0].amplitude=0.5' --set plant.pole_mass=0.2
  dobc run gyro-adaptive --record-every 10 --out out
  dobc run pendulum-sign --sample-period 1e-3 --out out
  dobc run pendulum-sat --sample-period 1e-3 --noise-std 1e-3 --seed 7 --u-max 2.5
  dobc run pendulum-sat --dump-config > mine.toml
  dobc run --config mine.toml --out out";

/// Arguments of `dobc run`.
#[derive(Debug, clap::Args)]
#[command(after_help = AFTER_HELP, after_long_help = format!("{AFTER_HELP}\n\n{}", crate::exit::EXIT_CODES))]
pub struct RunArgs {
    /// Scenario name (see `dobc list`); or give --config FILE.toml.
    #[arg(conflicts_with = "config")]
    name: Option<String>,
    /// Run the scenario described in this TOML file (see --dump-config for the layout).
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// Print the scenario as commented TOML (after any overrides) instead of running it.
    #[arg(long)]
    dump_config: bool,
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// Override the horizon (s).
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = crate::number)]
    t_end: Option<f64>,
    /// Override the RK4 step (s).
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = crate::number)]
    dt: Option<f64>,
    /// Override the initial state, e.g. --x0 -0.2,0.1.
    #[arg(long, value_name = "X1,X2", value_delimiter = ',', allow_hyphen_values = true, value_parser = crate::number)]
    x0: Option<Vec<f64>>,
    #[command(flatten)]
    sampling: crate::sampling::SamplingArgs,
    /// Record every K-th step (the last is always recorded).
    #[arg(long, value_name = "K", default_value = "1", allow_hyphen_values = true, value_parser = crate::count_at_least_one)]
    record_every: u64,
    /// Refuse runs of more integration steps than this.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_STEPS_RUN, allow_hyphen_values = true, value_parser = crate::count_at_least_one)]
    max_steps: u64,
    /// Refuse records estimated larger than this (GB, 10^9 bytes).
    #[arg(long, value_name = "GB", default_value_t = DEFAULT_MAX_RECORD_GB, allow_hyphen_values = true, value_parser = crate::number)]
    max_record_gb: f64,
    /// Set one number of the scenario by its dotted key path, e.g. `--set 'x0[0]=-0.3' --set controller.eta=2` (repeatable; after the other overrides).
    #[arg(long, value_name = "KEY=VALUE", allow_hyphen_values = true, value_parser = parse_set)]
    set: Vec<(String, f64)>,
}

/// `KEY=VALUE` of `--set`.
fn parse_set(s: &str) -> Result<(String, f64), String> {
    let (key, value) = s
        .split_once('=')
        .ok_or_else(|| format!("`{s}`: expected KEY=VALUE, e.g. 'x0[0]=-0.3'"))?;
    let v = crate::number(value)?;
    Ok((key.trim().to_string(), v))
}

fn apply_overrides(spec: &mut ScenarioSpec, args: &RunArgs) -> Result<(), Failure> {
    if let Some(t_end) = args.t_end {
        spec.t_end = t_end;
    }
    if let Some(dt) = args.dt {
        match &mut spec.integrator {
            IntegratorSpec::Rk4 { dt: h } => *h = dt,
            IntegratorSpec::DormandPrince45 { .. } | IntegratorSpec::Dop853 { .. } => {
                return Err(Failure::Usage(
                    "--dt applies to the rk4 integrator; this scenario uses an adaptive one \
                     (edit its integrator tolerances or h_max in its file instead)"
                        .into(),
                ));
            }
        }
    }
    if let Some(x0) = &args.x0 {
        spec.x0 = x0.clone();
    }
    // The sampling flags first, so that `--set sampling.KEY=…` can edit the
    // table `--sample-period` creates.
    args.sampling.apply(spec)?;
    if !args.set.is_empty() {
        crate::refuse_duplicates("--set", args.set.iter().map(|(k, _)| k.as_str()))?;
        let pairs: Vec<(&str, f64)> = args.set.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let editor = SpecEditor::new(spec).map_err(|e| Failure::Usage(e.to_string()))?;
        *spec = editor
            .with_values(&pairs)
            .map_err(|e| Failure::Usage(format!("--set: {e}")))?;
    }
    Ok(())
}

fn print_summary(out: &mut Out, s: &Summary) {
    let evaluations = s
        .evaluations
        .map_or_else(String::new, |n| format!(", rhs evaluations = {n}"));
    outln!(
        out,
        "{}: t = {} s, steps = {}{evaluations}, final |x - x_ref| = {:.3e}, max |u| = {:.4}, integration took {:.3} ms",
        s.name,
        s.t_final,
        s.steps,
        s.final_error,
        s.max_abs_u,
        s.elapsed.as_secs_f64() * 1e3
    );
}

/// A hint naming the key to change, for errors a key's value causes only
/// once the loop runs.
fn hint(spec: &ScenarioSpec, error: &SimError) -> String {
    match error {
        SimError::Eval(EvalError::ObserverGainNotPositive { .. }) => match &spec.observer {
            dobc_scenarios::ObserverSpec::Ndo { l } => format!(
                "\nhint: observer.l = {l:?} gives lambda(x) = l . g2(x) <= 0 here; the NDO needs lambda(x) > 0 (eq. 13)"
            ),
            _ => String::new(),
        },
        _ => String::new(),
    }
}

/// Runs `dobc run`.
pub fn main(args: &RunArgs, out: &mut Out) -> Result<(), Failure> {
    let mut spec = crate::load_spec(args.name.as_deref(), args.config.as_deref(), "run")?;
    apply_overrides(&mut spec, args)?;
    if args.dump_config {
        let text = dobc_scenarios::to_toml(&spec).map_err(|e| Failure::Usage(e.to_string()))?;
        out.text(format_args!("{text}"));
        return Ok(());
    }
    // Too much work, a bad name and bad values are refused before any file
    // is created. The work bound comes first so that it names its override
    // flag; a bad horizon or step estimates to 0 steps and is named by the
    // validation.
    check_steps(&spec, args.max_steps, "--max-steps")?;
    dobc_io::check_record_name(&spec.name).map_err(|e| Failure::Usage(e.to_string()))?;
    dobc_scenarios::validate(&spec).map_err(|e| Failure::Usage(e.to_string()))?;
    let record_every = usize::try_from(args.record_every)
        .map_err(|_| Failure::Usage(format!("--record-every {}: too large", args.record_every)))?;
    if let Some(warning) = check_record(&spec, estimated_rows(&spec), record_every, args.max_record_gb)? {
        errln!("{warning}");
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| Failure::Io(format!("cannot create {}: {e}", args.out.display())))?;
    let path = args.out.join(format!("{}.csv", spec.name));
    let io = |what: &str, e: std::io::Error| Failure::Io(format!("cannot {what} {}: {e}", path.display()));
    let file = AtomicFile::create(&path).map_err(|e| io("create", e))?;
    let max_rows = args.max_steps / args.record_every + 2;
    let mut sink = RecordSink::new(file, spec.t_end, max_rows, &spec.name);
    let result = dobc_scenarios::run(&spec, record_every, &mut sink);
    let rows = sink.rows;
    // A failed write ends the run with a recorder error: that is an I/O
    // error, not a failed run, and nothing is committed.
    if let Err(ScenarioError::Run(f)) = &result
        && let SimError::Record(e) = &f.error
    {
        return Err(io("write", std::io::Error::new(e.kind(), e.to_string())));
    }
    let file = sink.finish().map_err(|e| io("write", e))?;
    match result {
        Ok(summary) => {
            let status = RunStatus::new(
                &file_name(&spec),
                &summary.name,
                spec.t_end,
                summary.t_final,
                summary.steps,
                rows,
                None,
            );
            status.commit_with(file).map_err(|e| io("write", e))?;
            print_summary(out, &summary);
            outln!(out, "record: {} (completed)", path.display());
            Ok(())
        }
        Err(ScenarioError::Run(failure)) => {
            let message = failure.error.to_string();
            let status = RunStatus::new(
                &file_name(&spec),
                &failure.summary.name,
                spec.t_end,
                failure.summary.t_final,
                failure.summary.steps,
                rows,
                Some(message.clone()),
            );
            status.commit_with(file).map_err(|e| io("write", e))?;
            print_summary(out, &failure.summary);
            outln!(
                out,
                "record (up to the failure, marked failed in {}): {}",
                RunStatus::path_for(&path).display(),
                path.display()
            );
            Err(Failure::Failed(format!("{message}{}", hint(&spec, &failure.error))))
        }
        // Nothing ran: the temporary is dropped, no file is left.
        Err(e) => Err(Failure::Usage(e.to_string())),
    }
}

fn file_name(spec: &ScenarioSpec) -> String {
    format!("{}.csv", spec.name)
}
