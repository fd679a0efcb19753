//! Fuzzing every loader and file format on the stable toolchain: a seeded, structure-aware
//! mutator over the project's valid files (see `formats.rs` for the seeds and what each input
//! goes through), checking that no input panics, runs past a second or needs more than 256 MB,
//! and that every error names its file.
//!
//! The normal test run fuzzes each format for a few seconds (`FUZZ_SHORT_SECONDS`, default 3)
//! from a fixed seed. The long runs are ignored tests:
//!
//! ```sh
//! FUZZ_SECONDS=1200 cargo test --release --test fuzz -- --ignored --test-threads 2
//! ```
//!
//! (`FUZZ_SEED` picks the seed, default the time). Failing inputs are kept under
//! `target/tmp/fuzz/findings`; the input running when the process dies (a stack overflow) is
//! left in the `current-FORMAT.EXT` file each run names on start (see `run.rs`).

mod alloc;
mod formats;
mod mutate;
mod run;

use formats::Format;
use std::time::Duration;

#[global_allocator]
static ALLOCATOR: alloc::Counting = alloc::Counting;

fn seconds(variable: &str, default: f64) -> Duration {
    let s = std::env::var(variable)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default);
    Duration::from_secs_f64(s)
}

fn short(format: Format) {
    let stats = run::fuzz(format, seconds("FUZZ_SHORT_SECONDS", 3.0), 1);
    assert!(stats.executions > 0);
    assert_eq!(stats.failures(), 0, "{}: {stats:?}", format.name());
}

fn long(format: Format) {
    let seed = std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(7, |d| d.as_secs())
        });
    let stats = run::fuzz(format, seconds("FUZZ_SECONDS", 1200.0), seed);
    assert_eq!(stats.failures(), 0, "{}: {stats:?}", format.name());
}

/// Runs the inputs named by `FUZZ_REPLAY` (kept findings, `FORMAT-…` by name) again and
/// prints how each ends and how long it takes.
#[test]
#[ignore = "replays kept inputs: FUZZ_REPLAY=target/tmp/fuzz/findings/mjcf-1-1.xml"]
fn replay() {
    let paths = std::env::var("FUZZ_REPLAY").unwrap_or_default();
    for path in paths.split_whitespace() {
        let name = std::path::Path::new(path)
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("");
        let format = Format::ALL
            .into_iter()
            .find(|f| name.starts_with(&format!("{}-", f.name())))
            .unwrap_or_else(|| panic!("{path}: name it FORMAT-…"));
        let input = std::fs::read(path).unwrap();
        let workspace = formats::Workspace::new(format, &run::root());
        let t = std::time::Instant::now();
        let outcome = format.run(&workspace, &input);
        println!("{path}: {outcome:?} in {:?}", t.elapsed());
    }
}

macro_rules! targets {
    ($($format:ident: $short:ident, $long:ident;)*) => {
        $(
            #[test]
            fn $short() {
                short(Format::$format);
            }

            #[test]
            #[ignore = "long fuzzing run: FUZZ_SECONDS=1200 cargo test --release --test fuzz -- --ignored"]
            fn $long() {
                long(Format::$format);
            }
        )*

        #[test]
        fn every_format_has_a_target() {
            let covered = [$(Format::$format),*];
            assert!(Format::ALL.iter().all(|f| covered.contains(f)));
        }
    };
}

targets! {
    Mjcf: fuzz_mjcf, fuzz_mjcf_long;
    Urdf: fuzz_urdf, fuzz_urdf_long;
    Obj: fuzz_obj, fuzz_obj_long;
    Stl: fuzz_stl, fuzz_stl_long;
    Ply: fuzz_ply, fuzz_ply_long;
    Msh: fuzz_msh, fuzz_msh_long;
    Grasp: fuzz_grasp, fuzz_grasp_long;
    Targets: fuzz_targets, fuzz_targets_long;
    Task: fuzz_task, fuzz_task_long;
    Problem: fuzz_problem, fuzz_problem_long;
}
