//! Task presets: support the weight, push, all axes, and evenly spread directions.

use super::{Frame, Task, TaskError};
use crate::metric::default_tangent;
use crate::numbers::{self, Quantity};
use nalgebra::{Vector3, Vector6};
use serde::Deserialize;

/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.81;

/// Largest `count` of a sphere preset: a task's most wrenches.
const MAX_SPHERE_DIRECTIONS: usize = crate::metric::MAX_TASK_WRENCHES;

/// A preset task, as written in a TOML file (`preset = "support"` and its parameters; read as
/// the preset's name holding its parameters, `{ support = { mass = 1 } }`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Preset {
    /// Hold the object against gravity: a force `m g` (or `force`) against `gravity`, with
    /// disturbances of `disturbance` N along the five other signed directions of a frame
    /// `(up, t1, t2)` (`t1` by the contact-frame tangent rule: for up = +y these are ±x, ±z
    /// and −y, the paper's task (a)).
    Support {
        /// Object mass (kg); the supported force is `mass · 9.81` N.
        #[serde(default)]
        mass: Option<f64>,
        /// Or the supported force directly (N).
        #[serde(default)]
        force: Option<f64>,
        /// Gravity's direction in the task frame (default −y).
        #[serde(default = "down")]
        gravity: [f64; 3],
        /// Disturbance magnitude (N, default 1).
        #[serde(default = "one")]
        disturbance: f64,
    },
    /// Push with `force` N along `direction`, with disturbances along the other five signed
    /// directions (the paper's task (b) pushes 10 N along −y).
    Push {
        /// Push magnitude (N).
        force: f64,
        /// Push direction in the task frame.
        direction: [f64; 3],
        /// Disturbance magnitude (N, default 1).
        #[serde(default = "one")]
        disturbance: f64,
    },
    /// ±`force` along every force axis and, with `torque`, ±`torque` about every torque axis.
    Axes {
        /// Force magnitude (N).
        force: f64,
        /// Torque magnitude (N·m); none by default.
        #[serde(default)]
        torque: Option<f64>,
    },
    /// `count` directions spread evenly over the 3-D force sphere (`dimension = 3`) or the 6-D
    /// wrench sphere (`dimension = 6`, torque components scaled by `length` m), magnitude
    /// `magnitude`: a task-independent measure.
    Sphere {
        /// Number of directions.
        count: usize,
        /// Wrench magnitude (N).
        magnitude: f64,
        /// 3 (forces) or 6 (wrenches).
        #[serde(default = "three")]
        dimension: usize,
        /// For 6-D: the lever arm turning a unit of force direction into torque (m, default
        /// 0.05).
        #[serde(default = "lever")]
        length: f64,
    },
}

fn down() -> [f64; 3] {
    [0.0, -1.0, 0.0]
}
fn one() -> f64 {
    1.0
}
fn three() -> usize {
    3
}
fn lever() -> f64 {
    0.05
}

fn force(v: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(v.x, v.y, v.z, 0.0, 0.0, 0.0)
}

/// A main force of `magnitude` along the unit `main` and `disturbance` along the other five
/// signed directions of the frame `(main, t1, t2)`.
fn main_with_disturbances(
    main: Vector3<f64>,
    magnitude: f64,
    disturbance: f64,
) -> Vec<Vector6<f64>> {
    let t1 = default_tangent(&main);
    let t2 = main.cross(&t1);
    let mut w = vec![force(main * magnitude)];
    for d in [t1, -t1, t2, -t2, -main] {
        w.push(force(d * disturbance));
    }
    w
}

impl Preset {
    /// The preset a bare name stands for, with default parameters: `support` (10 N against
    /// −y with 1 N disturbances, the paper's task (a)), `push_down` (10 N along −y, task (b)),
    /// `axes` (±1 N along x, y, z), `sphere` (64 force directions of 1 N).
    pub fn named(name: &str) -> Option<Preset> {
        Some(match name {
            "support" => Preset::Support {
                mass: None,
                force: Some(10.0),
                gravity: down(),
                disturbance: 1.0,
            },
            "push_down" => Preset::Push {
                force: 10.0,
                direction: down(),
                disturbance: 1.0,
            },
            "axes" => Preset::Axes {
                force: 1.0,
                torque: None,
            },
            "sphere" => Preset::Sphere {
                count: 64,
                magnitude: 1.0,
                dimension: 3,
                length: lever(),
            },
            _ => return None,
        })
    }

    /// The preset's wrenches (object frame); `source` names it in errors.
    pub fn task(&self, source: &str) -> Result<Task, TaskError> {
        let invalid = |field: &str, reason: &str| TaskError::Invalid {
            path: source.to_string(),
            at: String::new(),
            field: field.to_string(),
            reason: reason.to_string(),
        };
        // Forces, torques and masses within the force bound, so that `m g` and the wrenches
        // stay numbers.
        let positive = |field: &str, v: f64| match numbers::check(v, Quantity::Force) {
            Ok(v) if v > 0.0 => Ok(v),
            Ok(_) => Err(invalid(field, "must be a number > 0")),
            Err(reason) => Err(invalid(field, &reason)),
        };
        // Directions are scaled by their largest entry first: the norm of [1e308, 1e308, 0]
        // overflows.
        let direction = |field: &str, v: [f64; 3]| {
            let v = Vector3::from(v);
            let largest = v.amax();
            if v.iter().all(|x| x.is_finite()) && largest > 0.0 {
                Ok((v / largest).normalize())
            } else {
                Err(invalid(field, "must be a finite, non-zero 3-vector"))
            }
        };
        let wrenches = match *self {
            Preset::Support {
                mass,
                force,
                gravity,
                disturbance,
            } => {
                let magnitude = match (mass, force) {
                    (Some(m), None) => positive("mass", m)? * GRAVITY,
                    (None, Some(f)) => positive("force", f)?,
                    _ => return Err(invalid("mass", "give either `mass` (kg) or `force` (N)")),
                };
                main_with_disturbances(
                    -direction("gravity", gravity)?,
                    magnitude,
                    positive("disturbance", disturbance)?,
                )
            }
            Preset::Push {
                force,
                direction: d,
                disturbance,
            } => main_with_disturbances(
                direction("direction", d)?,
                positive("force", force)?,
                positive("disturbance", disturbance)?,
            ),
            Preset::Axes { force, torque } => {
                let f = positive("force", force)?;
                let mut w = Vec::new();
                for k in 0..3 {
                    for sign in [1.0, -1.0] {
                        w.push(force_axis(k, sign * f));
                    }
                }
                if let Some(t) = torque {
                    let t = positive("torque", t)?;
                    for k in 3..6 {
                        for sign in [1.0, -1.0] {
                            w.push(force_axis(k, sign * t));
                        }
                    }
                }
                w
            }
            Preset::Sphere {
                count,
                magnitude,
                dimension,
                length,
            } => {
                if !(1..=MAX_SPHERE_DIRECTIONS).contains(&count) {
                    return Err(invalid(
                        "count",
                        &format!("must be between 1 and {MAX_SPHERE_DIRECTIONS}"),
                    ));
                }
                let m = positive("magnitude", magnitude)?;
                match dimension {
                    3 => fibonacci_sphere(count)
                        .into_iter()
                        .map(|d| force(d * m))
                        .collect(),
                    6 => {
                        let l = positive("length", length)?;
                        spread_6d(count)
                            .into_iter()
                            .map(|d| {
                                let mut w = d * m;
                                w.fixed_rows_mut::<3>(3).scale_mut(l);
                                w
                            })
                            .collect()
                    }
                    _ => return Err(invalid("dimension", "must be 3 (forces) or 6 (wrenches)")),
                }
            }
        };
        Ok(Task {
            wrenches,
            frame: Frame::Object,
        })
    }
}

/// The unit wrench component `k` scaled by `v`.
fn force_axis(k: usize, v: f64) -> Vector6<f64> {
    let mut w = Vector6::zeros();
    w[k] = v;
    w
}

/// `n` nearly evenly spread unit vectors (the Fibonacci lattice: heights uniform in [−1, 1],
/// azimuths stepped by the golden angle).
fn fibonacci_sphere(n: usize) -> Vec<Vector3<f64>> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let y = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - y * y).sqrt();
            let a = golden * i as f64;
            Vector3::new(r * a.cos(), y, r * a.sin())
        })
        .collect()
}

/// Most points of a 6-D sphere preset moved apart by repulsion: its 50 rounds compare every pair,
/// `50 n²` pair updates (a quarter of a second at 1000 points); more points keep their start.
const MAX_REPELLED: usize = 1000;

/// `n` unit 6-vectors spread over S⁵: a deterministic start (the Halton sequence mapped to
/// Gaussians, normalised), then, for at most [`MAX_REPELLED`] points, 50 rounds of mutual
/// repulsion (each point moves away from the others with weights 1/d⁶ and is renormalised).
fn spread_6d(n: usize) -> Vec<Vector6<f64>> {
    const PRIMES: [u32; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    let halton = |mut i: u64, base: u32| {
        let (mut f, mut r) = (1.0, 0.0);
        while i > 0 {
            f /= base as f64;
            r += f * (i % base as u64) as f64;
            i /= base as u64;
        }
        r
    };
    let mut points: Vec<Vector6<f64>> = (1..=n as u64)
        .map(|i| {
            // Box–Muller on pairs of Halton coordinates.
            let mut g = Vector6::zeros();
            for k in 0..3 {
                let u1 = halton(i, PRIMES[2 * k]).max(1e-12);
                let u2 = halton(i, PRIMES[2 * k + 1]);
                let r = (-2.0 * u1.ln()).sqrt();
                g[2 * k] = r * (std::f64::consts::TAU * u2).cos();
                g[2 * k + 1] = r * (std::f64::consts::TAU * u2).sin();
            }
            g.normalize()
        })
        .collect();
    if n <= MAX_REPELLED {
        for _ in 0..50 {
            let moved: Vec<Vector6<f64>> = points
                .iter()
                .map(|p| {
                    let push = points.iter().fold(Vector6::zeros(), |acc, q| {
                        let d = p - q;
                        let d2 = d.norm_squared();
                        if d2 > 0.0 {
                            acc + d / (d2 * d2 * d2)
                        } else {
                            acc
                        }
                    });
                    let step = 0.01 / (1.0 + push.norm());
                    (p + push * step).normalize()
                })
                .collect();
            points = moved;
        }
    }
    points
}
