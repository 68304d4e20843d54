//! `dobc`: reproduce Chen & Chen (2010), and run its scenarios or your own.
//! The command is the package's library target (src/lib.rs, [`dobc_cli::main`]).

fn main() -> std::process::ExitCode {
    dobc_cli::main()
}
