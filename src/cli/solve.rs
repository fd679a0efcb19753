//! `tendongrasp solve FILE [--json]`.

use anyhow::Context;
use clap::Args;
use std::path::PathBuf;
use tendongrasp::format::{quality_json, read_problem};
use tendongrasp::metric::{
    direction_solver, evaluate_quality, Backend, FrictionModel, Problem, Quality,
};

/// Arguments of `solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    /// The problem file (JSON): contacts, optional jacobian and actuation, task wrenches.
    file: PathBuf,
    /// Print the result as JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// The LP back end: the simplex (pyramid friction only) or clarabel (any model). Default:
    /// the simplex for pyramids, clarabel for the exact cone.
    #[arg(long, value_enum)]
    backend: Option<BackendArg>,
}

/// The back ends a user can name.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum BackendArg {
    Simplex,
    Clarabel,
}

pub fn run(args: SolveArgs) -> anyhow::Result<()> {
    let _doing = super::doing::doing(format!("solving {}", args.file.display()));
    let spec = read_problem(&args.file)?;
    let backend = match args.backend {
        None => Backend::Auto,
        Some(BackendArg::Simplex) => Backend::Simplex,
        Some(BackendArg::Clarabel) => Backend::Clarabel,
    };
    let mut solver = direction_solver(&spec.problem, backend)
        .with_context(|| format!("{}: cannot use this back end", args.file.display()))?;
    let quality = evaluate_quality(solver.as_mut(), &spec.task)
        .with_context(|| format!("{}", args.file.display()))?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&quality_json(&quality))?);
    } else {
        print!(
            "{}: {}\n\n{}",
            args.file.display(),
            describe(&spec.problem),
            table(&quality)
        );
    }
    Ok(())
}

/// One line on the problem: contacts, joints and actuators, friction model.
pub fn describe(problem: &Problem) -> String {
    let model = match problem.friction_model() {
        FrictionModel::Pyramid { sides } => format!("{sides}-sided friction pyramid"),
        FrictionModel::Cone => "exact friction cone".to_string(),
    };
    let hand = if problem.transmission().is_some() {
        format!(
            "{} joints, {} actuators",
            problem.dof(),
            problem.actuator_count()
        )
    } else {
        "abstract contact model".to_string()
    };
    format!("{} contacts, {hand}, {model}", problem.contacts().len())
}

pub fn wrench(t: &nalgebra::Vector6<f64>) -> String {
    let f: Vec<String> = t.iter().map(|v| format!("{v:.4}")).collect();
    format!("[{}]", f.join(", "))
}

fn number(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".to_string(), |x| format!("{x:.digits$}"))
}

/// The readable result table: each task wrench's α and ratio, then Q.
pub fn table(q: &Quality) -> String {
    let mut out = String::new();
    let rows: Vec<[String; 5]> = q
        .directions
        .iter()
        .enumerate()
        .map(|(i, d)| {
            [
                i.to_string(),
                wrench(&d.task),
                number(d.solution.alpha, 4),
                number(d.ratio, 4),
                format!("{:?}", d.solution.status).to_lowercase(),
            ]
        })
        .collect();
    let header = [
        "#",
        "task wrench [fx, fy, fz, tx, ty, tz]",
        "alpha",
        "ratio",
        "status",
    ];
    let width: Vec<usize> = (0..5)
        .map(|c| {
            rows.iter()
                .map(|r| r[c].len())
                .chain([header[c].len()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |cells: [&str; 5]| {
        format!(
            "{:>w0$}  {:<w1$}  {:>w2$}  {:>w3$}  {}\n",
            cells[0],
            cells[1],
            cells[2],
            cells[3],
            cells[4],
            w0 = width[0],
            w1 = width[1],
            w2 = width[2],
            w3 = width[3]
        )
    };
    out += &line(header);
    for r in &rows {
        out += &line([&r[0], &r[1], &r[2], &r[3], &r[4]]);
    }
    for (i, d) in q.directions.iter().enumerate() {
        if let Some(m) = &d.solution.message {
            out += &format!("  task {i}: {m}\n");
        }
    }
    out += "\n";
    match (q.quality, q.limiting_task) {
        (Some(v), Some(i)) => {
            let verdict = if v >= 1.0 {
                "the hand can do the task"
            } else {
                "the hand cannot do the whole task"
            };
            out += &format!(
                "Q = {v:.4} ({verdict}); limiting task wrench {i}: {}\n",
                wrench(&q.directions[i].task)
            );
        }
        _ => {
            out +=
                "Q = undefined: no direction is optimal, or a direction is infeasible or failed\n"
        }
    }
    out
}
