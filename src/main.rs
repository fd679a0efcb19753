//! The `tendongrasp` command line: a thin shell over the library.

mod cli;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    cli::install_panic_message();
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", cli::error_message(&e));
            if e.downcast_ref::<cli::synth::NoGrasp>().is_some() {
                ExitCode::from(cli::synth::NO_GRASP_EXIT)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
