//! Seeded random but realistic metric problems, for property tests, cross-checks and benchmarks.
//!
//! Contacts lie on a sphere of radius 25–45 mm about the origin with normals into it, tilted by
//! up to about 10°. Each finger is a planar chain behind its first contact: its links (20–45 mm)
//! run away from the object in the plane of the pad normal `n` and a random direction `d ⊥ n`,
//! its flexion joints turn about `h = n × d` (flexing pushes the pad into the object) and its
//! proximal joints beyond three are ab/adduction joints about axes across the link. A joint at
//! `p_i` with unit axis `u_i` gives the contact-point velocity column `u_i × (p − p_i)` for every
//! contact on a later link (a finger's second contact sits one link closer to the palm).
//!
//! Tendons come in the anatomical kinds of the paper's hand model, cyclically per finger:
//! extrinsic flexors (moment arms +8 to +15 mm on every flexion joint they cross), extensors
//! (−4 to −10 mm) and intrinsic muscles (flex the proximal joint, extend the distal ones, and
//! ab/adduct with ±4 to ±10 mm); each has a maximum force of 20–150 N, and `M[i, t] = r_it F_t`.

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

/// A joint of a generated finger: position, unit axis, and whether it flexes.
struct Joint {
    position: Vector3<f64>,
    axis: Vector3<f64>,
    flexion: bool,
}

/// A planar finger chain of `q` joints behind the pad at `tip` pushing along `n`, proximal first.
fn random_finger(rng: &mut ChaCha8Rng, tip: Vector3<f64>, n: Vector3<f64>, q: usize) -> Vec<Joint> {
    let d = n.cross(&unit(rng)).normalize();
    let h = n.cross(&d);
    let flexion_joints = q.min(3);
    let mut at = tip;
    let mut joints = Vec::with_capacity(q);
    for k in 0..q {
        // Links leave the object at 20°–70° from the pad plane, distal first.
        let beta: f64 = rng.random_range(0.35..1.2);
        let link = (d * beta.cos() - n * beta.sin()) * rng.random_range(0.02..0.045);
        if k < flexion_joints || k == 0 {
            at += link;
            joints.push(Joint {
                position: at,
                axis: h,
                flexion: true,
            });
        } else {
            // Ab/adduction at the base, about an axis across the proximal link.
            joints.push(Joint {
                position: at,
                axis: link.normalize().cross(&h).normalize(),
                flexion: false,
            });
        }
    }
    joints.reverse();
    joints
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
        let c0 = &contacts[finger];
        let joints = random_finger(&mut rng, c0.position, c0.normal, q);
        // This finger's contacts: the first on the distal link, later ones one link closer.
        for (rank, c) in (finger..size.contacts).step_by(fingers).enumerate() {
            let beyond = q.saturating_sub(rank).max(1);
            for (i, joint) in joints.iter().take(beyond).enumerate() {
                let col = joint.axis.cross(&(contacts[c].position - joint.position));
                jacobian
                    .view_mut((3 * c, first_joint + i), (3, 1))
                    .copy_from(&col);
            }
        }
        for t in 0..tendons_per_finger[finger] {
            let force = rng.random_range(20.0..150.0);
            let kind = t % 3;
            // Extrinsic tendons cross every joint; intrinsic ones stop short of the tip.
            let reach = if kind == 2 {
                rng.random_range(1..=q)
            } else {
                q
            };
            let first_flexion = joints.iter().position(|j| j.flexion).unwrap_or(0);
            for (i, joint) in joints.iter().enumerate().take(reach) {
                let arm = match (kind, joint.flexion) {
                    (_, false) => rng.random_range(-0.010..0.010),
                    (0, _) => rng.random_range(0.008..0.015),
                    (1, _) => -rng.random_range(0.004..0.010),
                    _ if i == first_flexion => rng.random_range(0.004..0.010),
                    _ => -rng.random_range(0.002..0.006),
                };
                moments[(first_joint + i, first_tendon + t)] = arm * force;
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
