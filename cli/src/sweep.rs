//! `dobc sweep NAME`: Monte Carlo over a scenario's keys
//! ([`dobc_study::sweep`]), and `dobc sweep merge`: shard outputs joined.

use crate::exit::Failure;
use crate::limits::estimated_steps;
use crate::output::Out;
use crate::record::Progress;
use crate::{errln, outln};
use dobc_study::sweep::{
    DEFAULT_RANK_BY, DEFAULT_SWEEP_MAX_STEPS, ScenarioSource, Shard, SweepDefinition, SweepError, SweepPlan,
    SweepReport, VaryRange, default_ranges, merge, write_sweep,
};
use std::path::{Path, PathBuf};
use std::time::Instant;

const AFTER_HELP: &str = "\
Runs the scenario at --samples points: for each sample, every varied key
gets a value drawn uniformly in its range from (--seed, sample index)
alone, so the same seed gives the same sweep.csv byte for byte on any
number of threads and any split into shards. A key is any number of the
scenario by its dotted path in the scenario file (see --dump-config of
`dobc run`): x0[0], truth.disturbance[0].amplitude, plant.pole_mass,
controller.eta, integrator.dt, ...; a key that is a whole number (a seed,
a count) takes the whole numbers in [LO, HI], ends included.

Without --vary, the default ranges: x0[0] and x0[1] in [-1, 1] (rad and
rad/s, pendulum and gyro alike; the arm's x0[0] in [-0.5, 0.5] rad, x0[1]
and x0[2] in [-1, 1]), and every disturbance term's amplitude (a
constant's value, a ramp's slope) from 0 to twice the scenario's.

Writes into DIR:
  sweep.csv         one row per sample: sample, the values drawn, outcome
                    (completed | failed | invalid), error_class, t_last,
                    steps, settling_time, iae, ise, max_abs_u,
                    total_variation_u, rms_d_tilde_late, max_abs_e_steady,
                    final_abs_e, error
  sweep.md, .json   success rate, failures by class, metric statistics,
                    the worst case with the command that reruns it alone,
                    outcomes over each range
  sweep-worst.toml  the worst sample as a scenario file
  sweep-*.svg/png   histogram of the --rank-by metric; the metric against
                    each varied key
Everything goes through a hidden staging folder, the summaries last.

Failed samples are results, not errors: the sweep exits 0 whatever its
samples' outcomes, unless --min-success-rate R is given and fewer than R of
them complete (exit 1).

Work is bounded before anything runs: the steps of one sample (at the ends
of the ranges that make it longest) times --samples must stay within
--max-steps (default 1e9, for the whole sweep); a sample of an adaptive
integrator that needs more than its share (--max-steps / --samples) stops
with the error class step-limit.

Beyond one machine: --shard K/M runs the K-th of M contiguous slices of the
samples; `dobc sweep merge DIR... --out DIR` joins the shard folders into
the same sweep.csv and summaries one machine writes, e.g. a Slurm array:
  #SBATCH --array=1-8
  dobc sweep pendulum-sat --samples 100000 --seed 7 --max-steps 4e9 \\
      --shard $SLURM_ARRAY_TASK_ID/8 --out shard-$SLURM_ARRAY_TASK_ID
then: dobc sweep merge shard-* --out sweep

Examples:
  dobc sweep pendulum-sat --samples 400 --seed 7
  dobc sweep pendulum-sat --samples 1000 --seed 1 --threads 2 \\
      --vary 'x0[0]=-1..1' --vary 'truth.disturbance[0].amplitude=0..2'
  dobc sweep --config mine.toml --samples 200 --seed 3 --vary plant.pole_mass=0.05..0.3
  dobc sweep pendulum-sat --samples 400 --seed 7 --shard 2/4 --out shard-2";

const MERGE_AFTER_HELP: &str = "\
Joins the output folders of `dobc sweep ... --shard K/M` (every K from 1 to
M, once) into DIR: sweep.csv byte for byte as one machine writes it, and
the summaries and figures computed from it. Refused, naming the folder: a
folder without a finished sweep, shards of different sweeps (dobc version,
scenario, --seed, --samples, --vary, --rank-by, --max-steps), a missing or
repeated shard, a damaged sweep.csv.

Example:
  dobc sweep merge shard-1 shard-2 shard-3 shard-4 --out sweep";

/// Arguments of `dobc sweep`.
#[derive(Debug, clap::Args)]
#[command(
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    after_help = AFTER_HELP,
    after_long_help = format!("{AFTER_HELP}\n\n{}", crate::exit::EXIT_CODES)
)]
pub struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    #[command(flatten)]
    run: SweepRunArgs,
}

#[derive(Debug, clap::Subcommand)]
enum SweepCommand {
    /// Join the output folders of the shards of one sweep into the single-machine sweep.csv and summaries.
    Merge(MergeArgs),
}

/// Arguments of `dobc sweep NAME`.
#[derive(Debug, clap::Args)]
struct SweepRunArgs {
    /// Scenario name (see `dobc list`); or give --config FILE.toml.
    #[arg(conflicts_with = "config")]
    name: Option<String>,
    /// Sweep the scenario described in this TOML file.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// Samples in the whole sweep (all shards).
    #[arg(long, value_name = "N", required = true, allow_hyphen_values = true, value_parser = crate::count_at_least_one)]
    samples: Option<u64>,
    /// Seed: each sample's values depend on (seed, sample index) alone.
    #[arg(long, value_name = "S", required = true)]
    seed: Option<u64>,
    /// Vary KEY (a dotted key path of the scenario file) uniformly in [LO, HI); repeat for more keys.
    #[arg(long, value_name = "KEY=LO..HI", allow_hyphen_values = true, value_parser = parse_vary)]
    vary: Vec<VaryRange>,
    /// Worker threads (default: the number of CPUs).
    #[arg(long, value_name = "K", allow_hyphen_values = true, value_parser = crate::count_at_least_one)]
    threads: Option<u64>,
    /// Run only the K-th of M slices of the samples (K = 1..M), for a batch engine.
    #[arg(long, value_name = "K/M", value_parser = parse_shard)]
    shard: Option<Shard>,
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out")]
    out: PathBuf,
    /// The metric the worst completed sample is ranked by and the histogram shows: settling_time, iae, ise, max_abs_u, total_variation_u, rms_d_tilde_late, max_abs_e_steady or final_abs_e.
    #[arg(long, value_name = "METRIC", default_value = DEFAULT_RANK_BY)]
    rank_by: String,
    /// Refuse sweeps of more integration steps than this, all samples together.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SWEEP_MAX_STEPS, allow_hyphen_values = true, value_parser = crate::count_at_least_one)]
    max_steps: u64,
    /// Exit 1 when fewer than this fraction of the samples complete (0 to 1).
    #[arg(long, value_name = "R", default_value_t = 0.0, allow_hyphen_values = true, value_parser = crate::number)]
    min_success_rate: f64,
}

/// Arguments of `dobc sweep merge`.
#[derive(Debug, clap::Args)]
#[command(after_help = MERGE_AFTER_HELP, after_long_help = format!("{MERGE_AFTER_HELP}\n\n{}", crate::exit::EXIT_CODES))]
struct MergeArgs {
    /// The shard folders (each written by `dobc sweep ... --shard K/M`).
    #[arg(required = true, value_name = "DIR")]
    dirs: Vec<PathBuf>,
    /// Output folder (created if missing; not one of the shard folders).
    #[arg(long, value_name = "DIR", required = true)]
    out: PathBuf,
    /// Exit 1 when fewer than this fraction of the samples complete (0 to 1).
    #[arg(long, value_name = "R", default_value_t = 0.0, allow_hyphen_values = true, value_parser = crate::number)]
    min_success_rate: f64,
}

/// The most worker threads `--threads` takes.
const MAX_THREADS: u64 = 1024;

fn parse_vary(s: &str) -> Result<VaryRange, String> {
    s.parse()
}

fn parse_shard(s: &str) -> Result<Shard, String> {
    s.parse()
}

fn check_rate(r: f64) -> Result<(), Failure> {
    if !(0.0..=1.0).contains(&r) {
        return Err(Failure::Usage(format!(
            "--min-success-rate {r}: must be between 0 and 1"
        )));
    }
    Ok(())
}

fn sweep_error(e: SweepError) -> Failure {
    match e {
        SweepError::Input(m) => Failure::Usage(m),
        e @ (SweepError::Io { .. } | SweepError::Json(_)) => Failure::Io(e.to_string()),
    }
}

/// Runs `dobc sweep` or `dobc sweep merge`.
pub fn main(args: &SweepArgs, out: &mut Out) -> Result<(), Failure> {
    match &args.command {
        Some(SweepCommand::Merge(m)) => merge_main(m, out),
        None => sweep_main(&args.run, out),
    }
}

/// The steps one sample needs at most over the ranges: at the end of each
/// range that makes the run longest (t_end / h grows separately in each
/// key, so that corner is the longest of the whole box). A corner that is
/// not a valid scenario falls back to the longest single-key end.
fn steps_per_sample(plan: &SweepPlan) -> f64 {
    match plan.corner_by(estimated_steps) {
        Ok(corner) => estimated_steps(&corner),
        Err(_) => plan
            .definition()
            .vary
            .iter()
            .flat_map(|r| [r.lo, r.hi].map(|v| (r, v)))
            .filter_map(|(r, v)| {
                let mut values: Vec<f64> = plan.definition().vary.iter().map(|q| 0.5 * (q.lo + q.hi)).collect();
                let i = plan.definition().vary.iter().position(|q| q.key == r.key)?;
                values[i] = v;
                plan.spec_with(&values).ok().map(|s| estimated_steps(&s))
            })
            .fold(estimated_steps(&plan.definition().spec), f64::max),
    }
}

fn sweep_main(args: &SweepRunArgs, out: &mut Out) -> Result<(), Failure> {
    check_rate(args.min_success_rate)?;
    let spec = crate::load_spec(args.name.as_deref(), args.config.as_deref(), "sweep")?;
    let (Some(samples), Some(seed)) = (args.samples, args.seed) else {
        return Err(Failure::Usage("`dobc sweep` needs --samples N and --seed S".into()));
    };
    let source = match (&args.config, &args.name) {
        (Some(path), _) => ScenarioSource::Config {
            path: path.display().to_string(),
        },
        (None, name) => ScenarioSource::Canonical {
            name: name.clone().unwrap_or_default(),
        },
    };
    let default = args.vary.is_empty();
    let vary = if default {
        default_ranges(&spec)
    } else {
        args.vary.clone()
    };
    if vary.is_empty() {
        return Err(Failure::Usage(format!(
            "`{}` has no default ranges (no state, no disturbance term): give --vary KEY=LO..HI",
            spec.name
        )));
    }
    let definition = SweepDefinition {
        dobc_version: env!("CARGO_PKG_VERSION").to_string(),
        source,
        spec,
        seed,
        samples,
        vary,
        default_ranges: default,
        rank_by: args.rank_by.clone(),
        sample_step_cap: args.max_steps / samples,
    };
    let plan = SweepPlan::new(definition).map_err(Failure::Usage)?;
    let name = plan.definition().spec.name.clone();
    let per_sample = steps_per_sample(&plan);
    let total = per_sample * samples as f64;
    if total > args.max_steps as f64 {
        return Err(Failure::Usage(format!(
            "`{name}`: {samples} samples of up to {per_sample:.0} integration steps each need {total:.3e} steps, \
             above the limit of {}; take fewer samples or a shorter horizon, or raise the limit with --max-steps N",
            args.max_steps
        )));
    }
    let shard = args.shard.unwrap_or_else(Shard::whole);
    shard.check_against(samples).map_err(Failure::Usage)?;
    let threads = match args.threads {
        Some(k) if k > MAX_THREADS => {
            return Err(Failure::Usage(format!("--threads {k}: at most {MAX_THREADS}")));
        }
        // At most MAX_THREADS: fits a usize.
        Some(k) => k as usize,
        None => std::thread::available_parallelism().map_or(1, usize::from),
    };
    let slice = shard.slice(samples);
    let mut progress = Progress::new((slice.end - slice.start) as f64, &format!("{name}: sweep")).with_stride(1);
    let start = Instant::now();
    let report = write_sweep(&plan, shard, threads, &args.out, |done| progress.update(done as f64));
    progress.finish();
    let report = report.map_err(sweep_error)?;
    print_report(out, &report, &args.out);
    outln!(
        out,
        "took {:.2} s on {threads} thread{}",
        start.elapsed().as_secs_f64(),
        if threads == 1 { "" } else { "s" }
    );
    verdict(&report, args.min_success_rate)
}

fn merge_main(args: &MergeArgs, out: &mut Out) -> Result<(), Failure> {
    check_rate(args.min_success_rate)?;
    let report = merge(&args.dirs, &args.out).map_err(sweep_error)?;
    print_report(out, &report, &args.out);
    verdict(&report, args.min_success_rate)
}

fn print_report(out: &mut Out, r: &SweepReport, dir: &Path) {
    let what = match r.shard {
        Some(s) => format!("shard {s} (samples {} to {})", r.first_sample, r.end_sample - 1),
        None => format!("{} samples", r.samples),
    };
    let classes = if r.failures_by_class.is_empty() {
        String::new()
    } else {
        format!(
            " ({})",
            r.failures_by_class
                .iter()
                .map(|(c, n)| format!("{c}: {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    outln!(
        out,
        "{}: {what}, seed {}: {} completed ({:.2} %), {} failed, {} invalid{classes}",
        r.sweep.spec.name,
        r.sweep.seed,
        r.completed,
        100.0 * r.success_rate,
        r.failed,
        r.invalid
    );
    if let Some(w) = &r.worst {
        let how = match (&w.error_class, w.t_last) {
            (Some(c), Some(t)) => format!("failed at t = {t} s ({c})"),
            _ => format!(
                "completed, {} = {}",
                r.sweep.rank_by,
                w.rank_value.map_or("-".into(), |v| format!("{v:.4e}"))
            ),
        };
        outln!(out, "worst: sample {}, {how}; rerun it alone: {}", w.sample, w.rerun);
    }
    let drawn = r.figures.iter().filter(|f| f.result.is_ok()).count();
    outln!(
        out,
        "wrote {}, {}, {}{} and {drawn} figure{}",
        dir.join("sweep.csv").display(),
        dir.join("sweep.md").display(),
        dir.join("sweep.json").display(),
        r.worst_file
            .as_ref()
            .map_or(String::new(), |f| format!(", {}", dir.join(f).display())),
        if drawn == 1 { "" } else { "s" }
    );
    for f in &r.figures {
        if let Err(e) = &f.result {
            errln!("figure {}: FAILED: {e}", f.file);
        }
    }
}

fn verdict(r: &SweepReport, min_rate: f64) -> Result<(), Failure> {
    if r.figures.iter().any(|f| f.result.is_err()) {
        return Err(Failure::Failed("some figures could not be drawn".into()));
    }
    if r.success_rate < min_rate {
        return Err(Failure::Failed(format!(
            "success rate {:.2} % is below --min-success-rate {min_rate}",
            100.0 * r.success_rate
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    /// `--rank-by`'s help lists exactly the metric columns.
    #[test]
    fn rank_by_help_names_every_metric() {
        let names: Vec<&str> = dobc_study::sweep::METRICS.iter().map(|m| m.name).collect();
        assert_eq!(
            names.join(", "),
            "settling_time, iae, ise, max_abs_u, total_variation_u, rms_d_tilde_late, max_abs_e_steady, final_abs_e"
        );
    }
}
