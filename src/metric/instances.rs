//! Seeded random but realistic metric problems, for property tests, cross-checks and benchmarks.
//!
//! A hand is a set of fingers, each a chain of hinge joints behind its contacts: joint `i` at
//! `p_i` with axis `u_i` gives the contact-point velocity column `u_i × (p − p_i)` for every
//! contact on a link after joint `i`. Each tendon of a finger crosses a run of its joints ending
//! at the last one (extrinsic flexors and extensors cross them all, intrinsic muscles only the
//! proximal ones) with a moment arm of 4–15 mm of random sign and a maximum force of 20–150 N, so
//! `M[i, t] = r_it F_t`. Contacts lie on a sphere of radius 25–45 mm about the origin, with normals
//! tilted up to about 10° from the centre direction.

use super::contact::Contact;
use super::friction::FrictionModel;
use super::problem::{Actuation, Problem, Transmission};
use nalgebra::{DMatrix, Vector3, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The shape of a random instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InstanceSize {
    /// Number of contacts.
    pub contacts: usize,
    /// Number of joints.
    pub joints: usize,
    /// Number of tendons.
    pub tendons: usize,
}

impl InstanceSize {
    /// The paper's thumb and index finger: 2 contacts, 9 joints, 15 tendons.
    pub const THUMB_AND_FINGER: InstanceSize = InstanceSize {
        contacts: 2,
        joints: 9,
        tendons: 15,
    };
    /// Four contacts, 16 joints, 30 tendons.
    pub const FOUR_FINGERS: InstanceSize = InstanceSize {
        contacts: 4,
        joints: 16,
        tendons: 30,
    };
    /// A whole hand: 8 contacts, 22 joints, 44 tendons.
    pub const WHOLE_HAND: InstanceSize = InstanceSize {
        contacts: 8,
        joints: 22,
        tendons: 44,
    };
    /// The three benchmark sizes.
    pub const BENCHMARKS: [InstanceSize; 3] =
        [Self::THUMB_AND_FINGER, Self::FOUR_FINGERS, Self::WHOLE_HAND];
}

fn unit(rng: &mut ChaCha8Rng) -> Vector3<f64> {
    loop {
        let v = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let n = v.norm();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

/// Splits `total` into `parts` near-equal counts, the larger ones first.
fn split(total: usize, parts: usize) -> Vec<usize> {
    (0..parts)
        .map(|i| total / parts + usize::from(i < total % parts))
        .collect()
}

/// Random contacts on a sphere about the origin, with friction `mu`.
fn random_contacts(rng: &mut ChaCha8Rng, count: usize, mu: f64) -> Vec<Contact> {
    let radius = rng.random_range(0.025..0.045);
    (0..count)
        .map(|_| {
            let u = unit(rng);
            let normal = (-u + unit(rng) * 0.18).normalize();
            Contact::point(u * radius, normal, mu)
        })
        .collect()
}

/// A random tendon-driven hand problem of the given size (point contacts, μ in [0.4, 1]).
pub fn random_hand_problem(size: InstanceSize, model: FrictionModel, seed: u64) -> Problem {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mu = rng.random_range(0.4..1.0);
    let contacts = random_contacts(&mut rng, size.contacts, mu);
    let fingers = size.contacts.clamp(1, 5);
    let joints_per_finger = split(size.joints, fingers);
    let tendons_per_finger = split(size.tendons, fingers);
    let mut jacobian = DMatrix::zeros(3 * size.contacts, size.joints);
    let mut moments = DMatrix::zeros(size.joints, size.tendons);
    let (mut first_joint, mut first_tendon) = (0, 0);
    for finger in 0..fingers {
        let q = joints_per_finger[finger];
        let base = contacts[finger].position;
        let outward = -contacts[finger].normal;
        // Joints step back from the fingertip, 2–4 cm apart.
        let mut at = base;
        let mut joints = Vec::with_capacity(q);
        for _ in 0..q {
            at += (outward * 0.6 + unit(&mut rng)).normalize() * rng.random_range(0.02..0.04);
            joints.push((at, unit(&mut rng)));
        }
        joints.reverse(); // proximal first
                          // This finger's contacts: the first on the distal link, later ones one link closer.
        for (rank, c) in (finger..size.contacts).step_by(fingers).enumerate() {
            let beyond = q.saturating_sub(rank).max(1);
            for (i, (pos, axis)) in joints.iter().take(beyond).enumerate() {
                let col = axis.cross(&(contacts[c].position - pos));
                jacobian
                    .view_mut((3 * c, first_joint + i), (3, 1))
                    .copy_from(&col);
            }
        }
        for t in 0..tendons_per_finger[finger] {
            let force = rng.random_range(20.0..150.0);
            let start = if t < 4 { 0 } else { rng.random_range(0..q) };
            for i in start..q {
                let arm = rng.random_range(0.004..0.015);
                let sign = if rng.random_range(0.0..1.0) < 0.5 {
                    -1.0
                } else {
                    1.0
                };
                moments[(first_joint + i, first_tendon + t)] = sign * arm * force;
            }
        }
        first_joint += q;
        first_tendon += tendons_per_finger[finger];
    }
    let transmission = Transmission {
        jacobian,
        actuation: Actuation::pulling(moments),
    };
    Problem::new(contacts, Vector3::zeros(), model, Some(transmission))
        .expect("generated instances are valid")
}

/// A random abstract-contact problem: `count` contacts with normal-force caps of 5–20 N.
pub fn random_abstract_problem(count: usize, model: FrictionModel, seed: u64) -> Problem {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mu = rng.random_range(0.2..1.0);
    let contacts = random_contacts(&mut rng, count, mu)
        .into_iter()
        .map(|c| {
            let cap = rng.random_range(5.0..20.0);
            c.with_max_normal_force(cap)
        })
        .collect();
    Problem::new(contacts, Vector3::zeros(), model, None).expect("generated instances are valid")
}

/// `count` random task wrenches: forces of 1–10 N and torques of 0.01–0.3 N·m in random
/// directions.
pub fn random_task(count: usize, seed: u64) -> Vec<Vector6<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let f = unit(&mut rng) * rng.random_range(1.0..10.0);
            let t = unit(&mut rng) * rng.random_range(0.01..0.3);
            Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z)
        })
        .collect()
}
