//! Grasp synthesis: a parallel, deterministic stochastic search for the grasps of a hand on an
//! object with the highest tendon-aware quality Q for a task.
//!
//! The grasp types come from the hand ([`grasp_types`]); a sampler turns a type and a surface
//! point into contact targets and a start ([`sampler`]); each candidate is fitted, checked and
//! scored ([`crate::grasp::Workspace::evaluate`]); chains of simulated annealing move over the
//! candidates ([`chain`]); the best grasps, no two alike, are ranked ([`ranking`]).
//!
//! **Determinism.** The budget is split over a fixed number of chains (16 by default, whatever
//! the thread count); chain `i` draws from ChaCha8 seeded with the search's seed on stream `i`,
//! and the chains' grasps are merged by (Q, candidate id), so the same seed gives the same
//! grasps for any number of threads. A time limit stops chains at whatever step they reach, so
//! a search that hits it is not reproducible.

pub mod chain;
pub mod grasp_types;
pub mod ranking;
pub mod sampler;

pub use chain::{Counts, FoundGrasp, Progress, Silent};
pub use grasp_types::{grasp_types, GraspType, Layout};
pub use ranking::Diversity;

use crate::grasp::{EvaluationSettings, World};
use crate::object::SurfaceSampler;
use crate::task::Task;
use chain::{run_chain, ChainContext};
use rayon::prelude::*;
use std::sync::Arc;
use std::time::{Duration, Instant};
use thiserror::Error;

/// How a search runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchSettings {
    /// Candidates to evaluate, over all chains.
    pub budget: u64,
    /// Independent chains (the unit of parallel work; fixed for reproducibility).
    pub chains: usize,
    /// Grasps to return.
    pub top: usize,
    /// The seed.
    pub seed: u64,
    /// Grasp types to search, by name or family (`pinch`, `pinch-index`, `tripod`, ...); all
    /// of the hand's when `None`.
    pub grasp_types: Option<Vec<String>>,
    /// How candidates are evaluated.
    pub evaluation: EvaluationSettings,
    /// Grasps closer than this count once.
    pub diversity: Diversity,
    /// Stop after this long, if given.
    pub time_limit: Option<Duration>,
}

/// Why a search could not run.
#[derive(Debug, Error)]
pub enum SearchError {
    /// The hand offers no grasp type (fewer than two digits with pads).
    #[error(
        "the hand has no grasp types: it needs a thumb and a finger with pads (see `hand info`)"
    )]
    NoGraspTypes,
    /// A requested grasp type the hand does not have.
    #[error("--grasp-types: `{wanted}` is not a grasp type of this hand (it has: {available})")]
    UnknownGraspType {
        /// The name asked for.
        wanted: String,
        /// The hand's types.
        available: String,
    },
    /// The object has no surface to sample.
    #[error("the object has no surface area to sample contacts on")]
    EmptyObject,
    /// The settings are out of range.
    #[error("{0}")]
    Settings(String),
}

/// A search's result.
#[derive(Debug, Clone)]
pub struct SearchResult {
    /// The grasp types searched.
    pub types: Vec<GraspType>,
    /// The best grasps, ranked, no two alike.
    pub grasps: Vec<FoundGrasp>,
    /// What the chains did.
    pub counts: Counts,
    /// Wall time.
    pub wall: Duration,
    /// Whether the time limit stopped it.
    pub timed_out: bool,
}

/// The types of `types` that `wanted` selects (each a name or a family), in the hand's order.
pub fn select_types(
    types: Vec<GraspType>,
    wanted: Option<&[String]>,
) -> Result<Vec<GraspType>, SearchError> {
    if types.is_empty() {
        return Err(SearchError::NoGraspTypes);
    }
    let Some(wanted) = wanted else {
        return Ok(types);
    };
    for w in wanted {
        if !types.iter().any(|t| &t.name == w || t.family() == w) {
            return Err(SearchError::UnknownGraspType {
                wanted: w.clone(),
                available: types
                    .iter()
                    .map(|t| t.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
    }
    Ok(types
        .into_iter()
        .filter(|t| wanted.iter().any(|w| &t.name == w || t.family() == w))
        .collect())
}

/// Searches for the best grasps of `world`'s hand on its object for `task` (see the module's
/// documentation). Runs on the current rayon pool.
pub fn search(
    world: Arc<World>,
    task: &Task,
    settings: &SearchSettings,
    progress: &dyn Progress,
) -> Result<SearchResult, SearchError> {
    if settings.budget == 0 || settings.top == 0 || settings.chains == 0 {
        return Err(SearchError::Settings(
            "the budget, the number of grasps and of chains must be at least 1".into(),
        ));
    }
    let types = select_types(grasp_types(&world.hand), settings.grasp_types.as_deref())?;
    let sampler = SurfaceSampler::new(world.object.mesh());
    if world.object.mesh().surface_area() <= 0.0 {
        return Err(SearchError::EmptyObject);
    }
    let spacing: Vec<f64> = types
        .iter()
        .map(|t| sampler::fingertip_spacing(&world.hand, &t.pads[1..]))
        .collect();
    let start = Instant::now();
    let deadline = settings.time_limit.map(|d| start + d);
    let context = ChainContext {
        world: Arc::clone(&world),
        task,
        types: &types,
        spacing: &spacing,
        sampler: &sampler,
        evaluation: &settings.evaluation,
        diversity: settings.diversity,
        capacity: (4 * settings.top).max(32),
        seed: settings.seed,
        deadline,
    };
    let chains = settings.chains.min(settings.budget as usize);
    let outcomes: Vec<_> = (0..chains)
        .into_par_iter()
        .map(|i| {
            let steps = settings.budget / chains as u64
                + u64::from((i as u64) < settings.budget % chains as u64);
            run_chain(&context, i, steps, progress)
        })
        .collect();
    let mut counts = Counts::default();
    let mut grasps = Vec::new();
    for o in outcomes {
        counts.add(&o.counts);
        grasps.extend(o.grasps);
    }
    let grasps = ranking::select(grasps, settings.top, &settings.diversity);
    Ok(SearchResult {
        types,
        grasps,
        counts,
        wall: start.elapsed(),
        timed_out: deadline.is_some_and(|d| Instant::now() >= d),
    })
}
