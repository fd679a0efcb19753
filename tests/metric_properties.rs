//! Properties of the metric on seeded random instances, and an independent cross-check of the
//! pyramid in edge form against the facet form.

mod common;

use common::{close, solve};
use nalgebra::{DMatrix, Rotation3, Vector3, Vector6};
use proptest::prelude::*;
use tendongrasp::metric::instances::{
    random_abstract_problem, random_hand_problem, random_task, InstanceSize,
};
use tendongrasp::metric::{
    constraint_violation, direction_solver, Backend, Contact, DirectionStatus, FrictionModel,
    Problem, PyramidForm, Transmission,
};

fn size() -> impl Strategy<Value = InstanceSize> {
    prop_oneof![
        Just(InstanceSize::THUMB_AND_FINGER),
        Just(InstanceSize::FOUR_FINGERS),
        Just(InstanceSize::WHOLE_HAND),
    ]
}

/// α along `s` if optimal.
/// α along `s` from clarabel with the pyramid in `form`.
fn alpha_of(p: &Problem, s: &Vector6<f64>, form: PyramidForm) -> (DirectionStatus, Option<f64>) {
    let sol = solve(p, s, form);
    (sol.status, sol.alpha)
}

/// α along `s` from the default back end (the simplex for pyramids, clarabel for cones).
fn alpha(p: &Problem, s: &Vector6<f64>) -> (DirectionStatus, Option<f64>) {
    let mut solver = direction_solver(p, Backend::Auto).unwrap();
    let sol = solver.solve_direction(&s.normalize());
    (sol.status, sol.alpha)
}

/// The same problem with explicit tangents (so that a rotation carries the pyramids along).
fn with_explicit_tangents(p: &Problem) -> Problem {
    let contacts = p
        .contacts()
        .iter()
        .map(|c| Contact {
            tangent: Some(c.frame().t1),
            ..c.clone()
        })
        .collect();
    Problem::new(
        contacts,
        p.wrench_origin(),
        p.friction_model(),
        p.transmission().cloned(),
    )
    .unwrap()
}

fn rotated(p: &Problem, r: &Rotation3<f64>) -> Problem {
    let contacts = p
        .contacts()
        .iter()
        .map(|c| Contact {
            position: r * c.position,
            normal: r * c.normal,
            tangent: c.tangent.map(|t| r * t),
            ..c.clone()
        })
        .collect();
    let transmission = p.transmission().map(|t| {
        let mut j = t.jacobian.clone();
        for k in 0..p.contacts().len() {
            let block = r.matrix() * t.jacobian.rows(3 * k, 3);
            j.rows_mut(3 * k, 3).copy_from(&block);
        }
        Transmission {
            jacobian: j,
            actuation: t.actuation.clone(),
        }
    });
    Problem::new(
        contacts,
        r * p.wrench_origin(),
        p.friction_model(),
        transmission,
    )
    .unwrap()
}

fn rotate_wrench(r: &Rotation3<f64>, w: &Vector6<f64>) -> Vector6<f64> {
    let f = r * Vector3::new(w[0], w[1], w[2]);
    let t = r * Vector3::new(w[3], w[4], w[5]);
    Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z)
}

proptest! {
    #![proptest_config(common::proptest_config(64))]

    #[test]
    fn scaling_actuation_by_k_scales_every_alpha_by_k(
        size in size(), seed in any::<u64>(), k in 0.1f64..10.0
    ) {
        let p = random_hand_problem(size, FrictionModel::default(), seed);
        let scaled = p.with_actuation_scaled(k).unwrap();
        for s in random_task(3, seed ^ 1) {
            let (st, a) = alpha(&p, &s);
            let (st_k, a_k) = alpha(&scaled, &s);
            prop_assert_eq!(st, st_k);
            if let (Some(a), Some(a_k)) = (a, a_k) {
                prop_assert!(close(a_k, k * a, 1e-7), "{} vs {}", a_k, k * a);
            }
        }
    }

    #[test]
    fn rotating_the_whole_problem_leaves_every_alpha_unchanged(
        size in size(), seed in any::<u64>(), axis in prop::array::uniform3(-1.0f64..1.0), angle in -3.1f64..3.1
    ) {
        prop_assume!(Vector3::from(axis).norm() > 0.1);
        let r = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(Vector3::from(axis)), angle);
        for model in [FrictionModel::default(), FrictionModel::Cone] {
            let p = with_explicit_tangents(&random_hand_problem(size, model, seed));
            let q = rotated(&p, &r);
            for s in random_task(3, seed ^ 2) {
                let (st, a) = alpha(&p, &s);
                let (st_r, a_r) = alpha(&q, &rotate_wrench(&r, &s));
                prop_assert_eq!(st, st_r);
                if let (Some(a), Some(a_r)) = (a, a_r) {
                    prop_assert!(close(a, a_r, 1e-6), "{} vs {}", a, a_r);
                }
            }
        }
    }

    #[test]
    fn adding_a_contact_never_lowers_alpha(count in 1usize..6, seed in any::<u64>()) {
        // Abstract model: the larger problem's first contacts are the smaller one's.
        let big = random_abstract_problem(count + 1, FrictionModel::default(), seed);
        let small = Problem::new(
            big.contacts()[..count].to_vec(), big.wrench_origin(), big.friction_model(), None,
        ).unwrap();
        // Hand model: a new contact on the same joints (extra Jacobian rows).
        let hand = random_hand_problem(InstanceSize::FOUR_FINGERS, FrictionModel::default(), seed);
        let t = hand.transmission().unwrap();
        let extra = Contact::point(Vector3::new(0.0, 0.0, -0.03), Vector3::z(), 0.6);
        let mut j = DMatrix::zeros(t.jacobian.nrows() + 3, t.jacobian.ncols());
        j.rows_mut(0, t.jacobian.nrows()).copy_from(&t.jacobian);
        j[(t.jacobian.nrows() + 2, 0)] = 0.04;
        j[(t.jacobian.nrows(), 1)] = -0.03;
        let mut contacts = hand.contacts().to_vec();
        contacts.push(extra);
        let hand_plus = Problem::new(contacts, hand.wrench_origin(), hand.friction_model(),
            Some(Transmission { jacobian: j, actuation: t.actuation.clone() })).unwrap();
        for (less, more) in [(&small, &big), (&hand, &hand_plus)] {
            for s in random_task(3, seed ^ 3) {
                let (_, a) = alpha(less, &s);
                let (st_more, a_more) = alpha(more, &s);
                if let Some(a) = a {
                    match a_more {
                        Some(b) => prop_assert!(b >= a - 1e-7 * a.abs().max(1.0), "{} < {}", b, a),
                        None => prop_assert_eq!(st_more, DirectionStatus::Unbounded),
                    }
                }
            }
        }
    }

    /// The m-sided pyramid lies between the cones of friction μ cos(π/m) and μ, so
    /// α_cone(μ cos(π/m)) ≤ α_pyramid(μ) ≤ α_cone(μ); and the 4-, 8- and 64-sided pyramids are
    /// nested (each one's edges are among the next one's), so α approaches the cone's as m grows.
    #[test]
    fn inscribed_pyramid_is_sandwiched_between_cones(size in size(), seed in any::<u64>()) {
        let p = random_hand_problem(size, FrictionModel::Cone, seed);
        for s in random_task(2, seed ^ 4) {
            let Some(hi) = alpha(&p, &s).1 else { continue };
            let tol = 1e-7 * hi.abs().max(1.0);
            let mut previous = f64::NEG_INFINITY;
            for sides in [4usize, 8, 64] {
                let shrink = (std::f64::consts::PI / sides as f64).cos();
                let inner_contacts = p.contacts().iter()
                    .map(|c| Contact { friction: c.friction * shrink, ..c.clone() }).collect();
                let inner = Problem::new(inner_contacts, p.wrench_origin(), FrictionModel::Cone,
                    p.transmission().cloned()).unwrap();
                let pyramid = p.with_friction_model(FrictionModel::Pyramid { sides }).unwrap();
                let lo = alpha(&inner, &s).1.unwrap();
                let mid = alpha(&pyramid, &s).1.unwrap();
                prop_assert!(lo <= mid + tol && mid <= hi + tol, "m={}: {} {} {}", sides, lo, mid, hi);
                prop_assert!(mid >= previous - tol, "m={}: {} < {}", sides, mid, previous);
                previous = mid;
            }
        }
    }

    #[test]
    fn every_optimum_satisfies_all_constraints(size in size(), seed in any::<u64>(), soft in any::<bool>()) {
        for model in [FrictionModel::default(), FrictionModel::Cone] {
            let p = random_hand_problem(size, model, seed);
            let p = if soft {
                // Soft contacts need a torsion row per contact in J; the abstract model has none.
                let contacts = p.contacts().iter().map(|c| Contact {
                    torsional_friction: 0.005, max_normal_force: Some(15.0), ..c.clone() }).collect();
                Problem::new(contacts, p.wrench_origin(), model, None).unwrap()
            } else { p };
            for s in random_task(4, seed ^ 5) {
                let s = s.normalize();
                for form in [PyramidForm::Facets, PyramidForm::Edges] {
                    let sol = solve(&p, &s, form);
                    if sol.status == DirectionStatus::Optimal {
                        // Relative to the solution's own scale (forces of up to ~200 N here), as
                        // the solvers' tolerances are.
                        let scale = sol.contact_forces.iter().map(|f| f.amax())
                            .fold(sol.alpha.unwrap().abs().max(1.0), f64::max);
                        let v = constraint_violation(&p, &s, &sol);
                        prop_assert!(v <= 1e-8 * scale, "violation {} at scale {} ({:?}, {:?})", v, scale, model, form);
                    }
                }
            }
        }
    }

    #[test]
    fn pyramid_edge_form_agrees_with_facet_form(size in size(), seed in any::<u64>(), sides in 3usize..12) {
        let p = random_hand_problem(size, FrictionModel::Pyramid { sides }, seed);
        for s in random_task(4, seed ^ 6) {
            let (st_f, a_f) = alpha_of(&p, &s, PyramidForm::Facets);
            let (st_e, a_e) = alpha_of(&p, &s, PyramidForm::Edges);
            prop_assert_eq!(st_f, st_e);
            if let (Some(a), Some(b)) = (a_f, a_e) {
                prop_assert!(close(a, b, 1e-7), "facets {} vs edges {}", a, b);
            }
        }
    }
}
