//! Command-line arguments and dispatch.

mod batch;
mod doing;
mod export;
mod fit;
mod flags;
mod forces;
mod hand;
mod import;
mod object;
mod packages;
mod paper;
mod passive;
mod rank;
mod reach;
mod render;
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
    /// Rank a set of grasps by a metric and compare the ranking with other metrics'.
    Rank(rank::RankArgs),
    /// Fit the hand's pads to targets on an object (inverse kinematics) and write the grasp.
    Fit(fit::FitArgs),
    /// Write a posed grasp for other tools: a MuJoCo scene that holds it, DexGraspBench's input.
    Export(export::ExportArgs),
    /// Read a dataset's grasps (DexGraspNet, BODex, DexGraspBench) into grasp files.
    Import(import::ImportArgs),
    /// A picture of a posed grasp: the object and the hand's collision geometry, shaded by
    /// depth, contacts marked, optionally the contact forces (PNG or SVG).
    Render(render::RenderArgs),
    /// Regenerate the experiments of Fu & Pollard (IROS 2006): figures, grasps and tables.
    Paper(paper::PaperArgs),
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
        Command::Export(args) => export::run(args),
        Command::Import(args) => import::run(args),
        Command::Score(args) => score::run(args),
        Command::Forces(args) => forces::run(args),
        Command::Render(args) => render::run(args),
        Command::Paper(args) => paper::run(args),
        Command::Rank(args) => rank::run(args),
    }
}

/// The message of a command's error: the error and its causes, joined by `: ` (as anyhow's
/// `{:#}`), each cause once. An error whose own text already quotes its source (a wrapper
/// `"the grasp's metric problem: {0}"` over the metric's error, rayon's thread-pool error over
/// the OS error) would otherwise print the source twice.
pub fn error_message(error: &anyhow::Error) -> String {
    let mut message = error.to_string();
    let mut previous = message.clone();
    for cause in error.chain().skip(1) {
        let text = cause.to_string();
        if !previous.contains(&text) {
            message += ": ";
            message += &text;
        }
        previous = text;
    }
    message
}

/// Where a command takes the mesh's scale from, for the advice of a large-mesh warning.
#[derive(Debug, Clone, Copy)]
pub enum ScaleSetting<'a> {
    /// A flag (`--scale`, `--object-scale`).
    Flag(&'a str),
    /// The `object_scale` field of a file ("the grasp file").
    Field(&'a str),
}

/// A mesh loader's warning with its scale advice ([`tendongrasp::object::MILLIMETRE_ADVICE`]) for the command: the setting the command
/// reads the scale from, and the value it should have for a file in millimetres (the current
/// `scale` / 1000). Other warnings are returned as they are.
pub fn scale_warning(warning: &str, scale: f64, setting: ScaleSetting) -> String {
    let value = scale / 1000.0;
    let advice = match setting {
        ScaleSetting::Flag(flag) => format!("pass {flag} {value}"),
        ScaleSetting::Field(file) => format!("set `object_scale` to {value} in {file}"),
    };
    warning.replace(tendongrasp::object::MILLIMETRE_ADVICE, &advice)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// An error whose text quotes its source, as `thiserror`'s `"…: {0}"` with `#[from]`.
    #[derive(Debug, thiserror::Error)]
    #[error("outer: {0}")]
    struct Quoting(#[from] std::io::Error);

    #[test]
    fn each_cause_is_printed_once() {
        let quoting = anyhow::Error::from(Quoting(std::io::Error::other("inner")));
        assert_eq!(error_message(&quoting), "outer: inner");
        let wrapped = anyhow::Error::from(std::io::Error::other("inner")).context("while reading");
        assert_eq!(error_message(&wrapped), "while reading: inner");
    }

    #[test]
    fn the_scale_advice_names_the_setting() {
        let w =
            "m.obj: the mesh is 3.0 m across; if the file is in millimetres, pass --scale 0.001";
        assert!(scale_warning(w, 1.0, ScaleSetting::Flag("--object-scale"))
            .ends_with("pass --object-scale 0.001"));
        assert!(scale_warning(w, 1000.0, ScaleSetting::Flag("--scale")).ends_with("pass --scale 1"));
        assert!(scale_warning(w, 2.0, ScaleSetting::Field("the grasp file"))
            .ends_with("set `object_scale` to 0.002 in the grasp file"));
        assert_eq!(
            scale_warning("other", 1.0, ScaleSetting::Flag("--scale")),
            "other"
        );
    }
}
