//! Command-line arguments and dispatch.

mod doing;
mod fit;
mod forces;
mod hand;
mod object;
mod passive;
mod reach;
mod score;
mod solve;
pub mod synth;

use clap::{Parser, Subcommand};

/// Tendon-aware grasp quality (Fu & Pollard, IROS 2006) and grasp synthesis.
#[derive(Debug, Parser)]
#[command(name = "tendongrasp", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Synthesise grasps: search for the hand's best grasps of an object for a task, ranked by
    /// the tendon-aware quality Q.
    Synth(synth::SynthArgs),
    /// Solve a raw metric problem file: the largest wrench along each task wrench, and Q.
    Solve(solve::SolveArgs),
    /// Score a posed grasp: its contacts and Q over a task.
    Score(score::ScoreArgs),
    /// The extreme forces a posed grasp can apply along the object's axes, against the abstract
    /// contact model.
    Forces(forces::ForcesArgs),
    /// Fit the hand's pads to targets on an object (inverse kinematics) and write the grasp.
    Fit(fit::FitArgs),
    /// Hand models: forward kinematics.
    #[command(subcommand)]
    Hand(hand::HandCommand),
    /// Inspect and sample object meshes (OBJ, STL, PLY).
    #[command(subcommand)]
    Object(object::ObjectCommand),
}

/// Runs the parsed command.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    let command_line: Vec<String> = std::env::args().skip(1).collect();
    let _doing = doing::doing(format!("running `tendongrasp {}`", command_line.join(" ")));
    match cli.command {
        Command::Synth(args) => synth::run(args),
        Command::Solve(args) => solve::run(args),
        Command::Object(command) => object::run(command),
        Command::Hand(command) => hand::run(command),
        Command::Fit(args) => fit::run(args),
        Command::Score(args) => score::run(args),
        Command::Forces(args) => forces::run(args),
    }
}

/// Replaces Rust's panic output (a message and a backtrace hint) with a short report: a panic is
/// a bug in this program, never the user's fault. The report names what was being done (the
/// command line and the file being read, see [`doing`]) and asks for a report.
pub fn install_panic_message() {
    std::panic::set_hook(Box::new(|info| {
        // Output piped into a program that stopped reading (`| head`): end quietly, as a
        // process killed by SIGPIPE would (exit status 141).
        let message = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("");
        if message.contains("Broken pipe") {
            std::process::exit(141);
        }
        let location = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let what = doing::current();
        let what = if what.is_empty() {
            String::new()
        } else {
            format!(" while {what}")
        };
        eprintln!(
            "error: internal error{location}{what}: {message}\nThis is a bug in tendongrasp, not in the input: please report it with the command line and the files it names."
        );
    }));
}
