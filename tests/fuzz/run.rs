//! The fuzzing loop: mutate, run under `catch_unwind`, time and measure each input, keep what
//! fails. Each input is written to `current-FORMAT.EXT` (in `/dev/shm/tendongrasp-fuzz-PID`
//! where there is one) before it runs, so an abort (a stack overflow, the memory limit) leaves
//! it behind; each failure is kept in `target/tmp/fuzz/findings/`, the slowest input of each
//! format in `target/tmp/fuzz/slowest-FORMAT.EXT`.

use super::alloc;
use super::formats::{Format, Workspace};
use super::mutate::Mutator;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Longest one input may run (processor time of its thread where the system reports it, so
/// that other processes on the machine do not make an input look slow).
pub const TIME_LIMIT: Duration = Duration::from_secs(1);

/// Longest one input may take on the wall clock (an input that blocks, on a pipe say).
pub const WALL_LIMIT: Duration = Duration::from_secs(5);

/// This thread's processor time (Linux: `/proc/thread-self/stat`, 10 ms resolution), or `None`
/// where it is not known.
fn thread_time() -> Option<Duration> {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").ok()?;
    // The fields after the command name (which is in parentheses and may hold spaces).
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks: u64 = fields.get(11)?.parse::<u64>().ok()? + fields.get(12)?.parse::<u64>().ok()?;
    Some(Duration::from_millis(ticks * 10))
}

/// Most memory one input may need (above what the fuzzer holds).
pub const MEMORY_LIMIT: usize = 256 << 20;

/// What a fuzzing run did.
#[derive(Debug, Default)]
pub struct Stats {
    pub executions: u64,
    pub accepted: u64,
    pub rejected: u64,
    pub panics: u64,
    pub slow: u64,
    pub over_memory: u64,
    pub findings: u64,
    pub slowest: Duration,
    pub peak: usize,
}

impl Stats {
    /// Failures of any kind.
    pub fn failures(&self) -> u64 {
        self.panics + self.slow + self.over_memory + self.findings
    }
}

/// Where the fuzzer keeps what it finds.
pub fn root() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz");
    std::fs::create_dir_all(root.join("findings")).unwrap();
    root
}

/// Where it writes each input: memory-backed `/dev/shm` where there is one (two files are
/// written per input), else the same folder as [`root`].
fn scratch() -> PathBuf {
    let shm = std::path::Path::new("/dev/shm");
    let dir = if shm.is_dir() {
        shm.join(format!("tendongrasp-fuzz-{}", std::process::id()))
    } else {
        root().join("scratch")
    };
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Fuzzes `format` for `budget` from `seed`; prints and returns what it found.
pub fn fuzz(format: Format, budget: Duration, seed: u64) -> Stats {
    let root = root();
    let scratch = scratch();
    let workspace = Workspace::new(format, &scratch);
    let seeds = format.seeds();
    let mut corpus = seeds.clone();
    let mut mutator = Mutator::new(seed, format.dictionary(), format.binary());
    let current = scratch.join(format!("current-{}.{}", format.name(), format.extension()));
    eprintln!(
        "fuzz {}: each input is written to {} before it runs",
        format.name(),
        current.display()
    );
    let mut stats = Stats::default();
    let start = Instant::now();
    while start.elapsed() < budget {
        let base = corpus[mutator.below(corpus.len())].clone();
        let input = mutator.mutate(&base, &seeds);
        std::fs::write(&current, &input).unwrap();
        let held = alloc::held();
        alloc::reset_peak();
        let (t, cpu) = (Instant::now(), thread_time());
        let outcome = catch_unwind(AssertUnwindSafe(|| format.run(&workspace, &input)));
        let wall = t.elapsed();
        let elapsed = match (cpu, thread_time()) {
            (Some(a), Some(b)) => b.saturating_sub(a),
            _ => wall,
        };
        // An input that blocks uses no processor time: the wall clock catches it.
        let elapsed = if wall > WALL_LIMIT { wall } else { elapsed };
        let peak = alloc::peak_above(held);
        stats.executions += 1;
        if elapsed > stats.slowest {
            stats.slowest = elapsed;
            let slowest = root.join(format!("slowest-{}.{}", format.name(), format.extension()));
            std::fs::write(slowest, &input).unwrap();
        }
        stats.peak = stats.peak.max(peak);
        let failure = match &outcome {
            Err(_) => {
                stats.panics += 1;
                Some("panic".to_string())
            }
            Ok(Err(finding)) => {
                stats.findings += 1;
                Some(finding.clone())
            }
            Ok(Ok(accepted)) => {
                if *accepted {
                    stats.accepted += 1;
                    // Accepted inputs are new starting points (up to a bounded corpus).
                    if corpus.len() < 512 && mutator.below(8) == 0 {
                        corpus.push(input.clone());
                    }
                } else {
                    stats.rejected += 1;
                }
                None
            }
        };
        let failure = failure.or_else(|| {
            if elapsed > TIME_LIMIT {
                stats.slow += 1;
                Some(format!("took {elapsed:?}"))
            } else if peak > MEMORY_LIMIT {
                stats.over_memory += 1;
                Some(format!("needed {} MB", peak >> 20))
            } else {
                None
            }
        });
        if let Some(what) = failure {
            let n = stats.failures();
            let name = format!("{}-{seed}-{n}", format.name());
            let kept = root
                .join("findings")
                .join(format!("{name}.{}", format.extension()));
            std::fs::write(&kept, &input).unwrap();
            std::fs::write(root.join("findings").join(format!("{name}.txt")), &what).unwrap();
            eprintln!(
                "fuzz {}: {what}: input kept in {}",
                format.name(),
                kept.display()
            );
        }
    }
    println!(
        "fuzz {}: {} executions in {:.0} s (seed {seed}): {} accepted, {} rejected; {} panics, {} over {:?}, {} over {} MB, {} broken oracles; slowest {:.3} s, peak {} MB",
        format.name(),
        stats.executions,
        start.elapsed().as_secs_f64(),
        stats.accepted,
        stats.rejected,
        stats.panics,
        stats.slow,
        TIME_LIMIT,
        stats.over_memory,
        MEMORY_LIMIT >> 20,
        stats.findings,
        stats.slowest.as_secs_f64(),
        stats.peak >> 20,
    );
    stats
}
