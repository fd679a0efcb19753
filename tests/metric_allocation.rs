//! A search evaluates many candidates with one solver and one `Quality`: once the buffers have
//! grown, `evaluate_quality_into` allocates nothing per direction. Counted by a global
//! allocator, so this file holds this one test (tests of one binary share the allocator).

use nalgebra::Vector3;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use tendongrasp::metric::instances::{random_hand_problem, random_task, InstanceSize};
use tendongrasp::metric::{
    evaluate_quality, evaluate_quality_into, Contact, FrictionModel, Problem, Quality,
    SimplexSolver,
};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator, only counting.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// `base` with every contact moved by `d` along (1, −1, 1).
fn moved(base: &Problem, d: f64) -> Problem {
    let contacts = base
        .contacts()
        .iter()
        .map(|c| Contact {
            position: c.position + Vector3::new(d, -d, d),
            ..c.clone()
        })
        .collect();
    Problem::new(
        contacts,
        base.wrench_origin(),
        base.friction_model(),
        base.transmission().cloned(),
    )
    .unwrap()
}

#[test]
fn a_reused_solver_and_quality_allocate_nothing_per_direction() {
    let task = random_task(12, 3);
    for size in InstanceSize::BENCHMARKS {
        let base = random_hand_problem(size, FrictionModel::default(), 3);
        let candidates: Vec<Problem> = (0..4).map(|k| moved(&base, 1e-4 * k as f64)).collect();
        let mut solver = SimplexSolver::new(&base).unwrap();
        let mut quality = Quality::default();
        // Warm-up: every buffer grows to its size, every kept basis is filled once (the
        // counter sees those allocations).
        let start = ALLOCATIONS.load(Ordering::Relaxed);
        for candidate in candidates.iter().cycle().take(8) {
            solver.update_problem(candidate).unwrap();
            evaluate_quality_into(&mut solver, &task, &mut quality).unwrap();
        }
        assert!(ALLOCATIONS.load(Ordering::Relaxed) > start);
        let mut allocations = 0;
        for candidate in candidates.iter().cycle().take(12) {
            solver.update_problem(candidate).unwrap();
            let before = ALLOCATIONS.load(Ordering::Relaxed);
            evaluate_quality_into(&mut solver, &task, &mut quality).unwrap();
            allocations += ALLOCATIONS.load(Ordering::Relaxed) - before;
            // The same answers as a fresh solver's.
            let reference =
                evaluate_quality(&mut SimplexSolver::new(candidate).unwrap(), &task).unwrap();
            for (a, b) in quality.directions.iter().zip(&reference.directions) {
                assert_eq!(a.solution.status, b.solution.status);
                if let (Some(x), Some(y)) = (a.ratio, b.ratio) {
                    assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{x} vs {y}");
                }
            }
        }
        assert_eq!(
            allocations, 0,
            "{size:?}: {allocations} allocations in 12 candidates"
        );
        assert_eq!(solver.stats().fallbacks, 0);
    }
}
