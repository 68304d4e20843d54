//! `dobc verify` in a build without the `verify` feature: the subcommand
//! exists, takes any arguments, and says how to get it (exit code 2, a
//! usage error: nothing is run). The checks live in dobc-validation, whose
//! numerical stack (faer, proptest, num-dual) is most of a cold build of the
//! CLI, so the main command `dobc reproduce` does not pay for it.

use crate::exit::Failure;
use crate::output::Out;

/// Arguments of `dobc verify` (not parsed in this build).
#[derive(Debug, clap::Args)]
pub struct VerifyArgs {
    /// Scenario name and options (see a build with `--features verify`).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    rest: Vec<String>,
}

/// Explains that this build has no `verify`.
pub fn main(_args: &VerifyArgs, _out: &mut Out) -> Result<(), Failure> {
    Err(Failure::Usage(
        "this dobc was built without `verify`; build it with the feature:\n  \
         cargo run --release -p dobc-cli --features verify -- verify NAME\n  \
         cargo install --path cli --features verify"
            .into(),
    ))
}
