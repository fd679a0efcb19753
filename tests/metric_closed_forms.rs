//! The metric against closed forms: the paper's abstract contact model and hand-derived cases.

mod common;

use common::{alpha_all as alpha, close, force, quality, solve, solve_all, support_task};
use nalgebra::{DMatrix, DVector, Vector3, Vector6};
use tendongrasp::metric::{
    Actuation, Contact, DirectionStatus, FrictionModel, Problem, PyramidForm, Transmission,
};

const MU: f64 = 0.8;
const RADIUS: f64 = 0.0325;

/// The paper's two contacts across the bottle's diameter on the x axis (Fig. 1d), normals ±x.
fn bottle_contacts(cap: f64) -> Vec<Contact> {
    vec![
        Contact::point(Vector3::new(RADIUS, 0.0, 0.0), -Vector3::x(), MU)
            .with_max_normal_force(cap),
        Contact::point(Vector3::new(-RADIUS, 0.0, 0.0), Vector3::x(), MU)
            .with_max_normal_force(cap),
    ]
}

fn bottle(cap: f64, model: FrictionModel) -> Problem {
    Problem::new(bottle_contacts(cap), Vector3::zeros(), model, None).unwrap()
}

#[test]
fn abstract_contact_extreme_forces_are_n_n_and_two_mu_n() {
    let n = 13.94;
    let expected = [n, n, 2.0 * MU * n, 2.0 * MU * n, 2.0 * MU * n, 2.0 * MU * n];
    let axes = [
        force(1.0, 0.0, 0.0),
        force(-1.0, 0.0, 0.0),
        force(0.0, 1.0, 0.0),
        force(0.0, -1.0, 0.0),
        force(0.0, 0.0, 1.0),
        force(0.0, 0.0, -1.0),
    ];
    for model in [
        FrictionModel::Pyramid { sides: 4 },
        FrictionModel::Pyramid { sides: 8 },
        FrictionModel::Cone,
    ] {
        let p = bottle(n, model);
        for (axis, want) in axes.iter().zip(expected) {
            let edges = solve(&p, axis, PyramidForm::Edges).alpha.unwrap();
            assert!(
                close(edges, want, 1e-6),
                "{model:?} edge form along {axis:?}: {edges}"
            );
            // Every back end (clarabel with facets, the simplex) agrees.
            let got = alpha(&p, axis);
            assert!(
                close(got, want, 1e-6),
                "{model:?} along {axis:?}: {got} != {want}"
            );
        }
    }
}

#[test]
fn abstract_contact_column_of_table_one() {
    // Q = 2μN / 10 N, limited by the 10 N support wrench.
    for (n, table) in [(13.94, 2.230), (12.42, 1.987)] {
        let q = quality(&bottle(n, FrictionModel::default()), &support_task());
        let value = q.quality.unwrap();
        assert!(close(value, 2.0 * MU * n / 10.0, 1e-6), "{value}");
        assert!(
            (value - table).abs() < 5e-4,
            "Table I gives {table}, got {value}"
        );
        assert_eq!(q.limiting_task, Some(0));
    }
}

/// A planar two-link finger (joints about z) pushing on a wall y = l2 at its tip:
/// link 1 from the origin along +x (length l1, q1 = 0), link 2 from (l1, 0) along +y (length l2,
/// q2 = 90°), tip p = (l1, l2, 0), wall normal n = +y (into the wall), wrench origin at p.
///
/// Joint velocities of the tip: joint 1 at the origin gives z × p = (−l2, l1, 0), joint 2 at
/// (l1, 0, 0) gives z × (0, l2, 0) = (−l2, 0, 0). So τ1 = −l2 fx + l1 fy and τ2 = −l2 fx.
/// Joint motors with |τ1| ≤ T1, |τ2| ≤ T2 (M = diag(T1, T2), −1 ≤ a ≤ 1).
///
/// Pushing along (sin φ, cos φ, 0) with tan φ ≤ μ needs f = α (sin φ, cos φ, 0), so
/// α = min(T1 / |l1 cos φ − l2 sin φ|, T2 / (l2 |sin φ|)). With tan φ > μ only α = 0 is possible.
#[test]
fn planar_two_link_finger_on_a_wall() {
    let (l1, l2, t1, t2, mu) = (0.05, 0.03, 1.0, 0.3, 0.5);
    let tip = Vector3::new(l1, l2, 0.0);
    let jacobian = DMatrix::from_row_slice(3, 2, &[-l2, -l2, l1, 0.0, 0.0, 0.0]);
    let actuation = Actuation {
        matrix: DMatrix::from_diagonal(&DVector::from_vec(vec![t1, t2])),
        lower: DVector::from_element(2, -1.0),
        upper: DVector::from_element(2, 1.0),
    };
    for model in [FrictionModel::Pyramid { sides: 4 }, FrictionModel::Cone] {
        let p = Problem::new(
            vec![Contact::point(tip, Vector3::y(), mu)],
            tip,
            model,
            Some(Transmission {
                jacobian: jacobian.clone(),
                actuation: actuation.clone(),
            }),
        )
        .unwrap();
        for phi_deg in [0.0f64, 10.0, 20.0, -15.0, 26.0] {
            let phi = phi_deg.to_radians();
            let want = (t1 / (l1 * phi.cos() - l2 * phi.sin()).abs())
                .min(t2 / (l2 * phi.sin().abs()).max(1e-300));
            let got = alpha(&p, &force(phi.sin(), phi.cos(), 0.0));
            assert!(
                close(got, want, 1e-7),
                "{model:?} φ = {phi_deg}°: {got} != {want}"
            );
        }
        // Straight on: the proximal joint alone limits, α = T1 / l1 = 20 N.
        assert!(close(alpha(&p, &force(0.0, 1.0, 0.0)), 20.0, 1e-7));
        // Beyond the friction cone (tan 40° > 0.5) the finger can only apply α = 0.
        let phi = 40f64.to_radians();
        let got = alpha(&p, &force(phi.sin(), phi.cos(), 0.0));
        assert!(got.abs() < 1e-7, "{got}");
    }
}

#[test]
fn soft_fingers_twist_about_their_normals_up_to_two_gamma_n() {
    // Twisting about the x axis (the contacts' common normal line): lever arms give no x torque,
    // so only the torsional moments act, each |τ| ≤ γ f_n ≤ γ N.
    let gamma = 0.01;
    let n = 10.0;
    let contacts: Vec<_> = bottle_contacts(n)
        .into_iter()
        .map(|c| Contact {
            torsional_friction: gamma,
            ..c
        })
        .collect();
    for model in [FrictionModel::default(), FrictionModel::Cone] {
        let p = Problem::new(contacts.clone(), Vector3::zeros(), model, None).unwrap();
        let twist = Vector6::new(0.0, 0.0, 0.0, 1.0, 0.0, 0.0);
        assert!(close(alpha(&p, &twist), 2.0 * gamma * n, 1e-7));
        assert!(close(alpha(&p, &(-twist)), 2.0 * gamma * n, 1e-7));
    }
}

#[test]
fn one_contact_redundant_tendons_and_ties_give_the_hand_derived_answer() {
    // The planar finger of `planar_two_link_finger_on_a_wall`, driven by four tendons instead of
    // motors: a flexor of joint 1 (T1), the same flexor duplicated, a half-strength copy of it
    // (parallel), a tendon with no moment arm (zero column), and antagonist pairs on joint 2.
    let (l1, l2, mu) = (0.05, 0.03, 0.5);
    let tip = Vector3::new(l1, l2, 0.0);
    let jacobian = DMatrix::from_row_slice(3, 2, &[-l2, -l2, l1, 0.0, 0.0, 0.0]);
    let m = DMatrix::from_row_slice(
        2,
        6,
        &[1.0, 1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3, -0.3],
    );
    let p = Problem::new(
        vec![Contact::point(tip, Vector3::y(), mu)],
        tip,
        FrictionModel::Pyramid { sides: 4 },
        Some(Transmission {
            jacobian,
            actuation: Actuation::pulling(m),
        }),
    )
    .unwrap();
    // Straight push: τ1 = l1 f ≤ 1 + 1 + 0.5, τ2 = 0: α = 2.5 / l1 = 50 N.
    assert!(close(alpha(&p, &force(0.0, 1.0, 0.0)), 50.0, 1e-7));
    // Pulling away is impossible (f_n ≥ 0): α = 0 with every tendon slack, a tie of many bases.
    assert!(alpha(&p, &force(0.0, -1.0, 0.0)).abs() < 1e-9);
}

#[test]
fn frictionless_contacts_push_along_their_normals_only() {
    let contacts: Vec<_> = bottle_contacts(5.0)
        .into_iter()
        .map(|c| Contact { friction: 0.0, ..c })
        .collect();
    let p = Problem::new(contacts, Vector3::zeros(), FrictionModel::default(), None).unwrap();
    assert!(close(alpha(&p, &force(1.0, 0.0, 0.0)), 5.0, 1e-7));
    assert!(alpha(&p, &force(0.0, 1.0, 0.0)).abs() < 1e-7);
}

#[test]
fn palm_contact_without_joints_is_unbounded_and_named() {
    // Contact 0 is on a finger whose one joint resists its normal force (τ = 0.05 f_n ≤ 1 N·m,
    // so f_n ≤ 20 N); contact 1 is on the palm (zero Jacobian rows): nothing resists it.
    let contacts = bottle_contacts(10.0)
        .into_iter()
        .map(|c| Contact {
            max_normal_force: None,
            ..c
        })
        .collect();
    let mut jacobian = DMatrix::zeros(6, 1);
    jacobian[(0, 0)] = -0.05;
    let p = Problem::new(
        contacts,
        Vector3::zeros(),
        FrictionModel::default(),
        Some(Transmission {
            jacobian,
            actuation: Actuation::pulling(DMatrix::from_element(1, 1, 1.0)),
        }),
    )
    .unwrap();
    for (name, s) in solve_all(&p, &force(1.0, 0.0, 0.0)) {
        assert_eq!(s.status, DirectionStatus::Unbounded, "{name}");
        assert!(s.alpha.is_none());
        let message = s.message.unwrap();
        assert!(message.contains("contact 1"), "{name}: {message}");
    }
    // An unbounded direction never limits Q.
    let q = quality(&p, &[force(1.0, 0.0, 0.0), force(-1.0, 0.0, 0.0)]);
    assert_eq!(q.directions[0].solution.status, DirectionStatus::Unbounded);
    assert_eq!(q.directions[1].solution.status, DirectionStatus::Optimal);
    assert!(close(q.directions[1].solution.alpha.unwrap(), 20.0, 1e-7));
    assert_eq!(q.limiting_task, Some(1));
}

#[test]
fn forced_activation_on_an_unloaded_joint_is_infeasible() {
    // Joint 1 carries no contact force (zero Jacobian column) but its tendon must pull at ≥ 50 %.
    let c = Contact::point(Vector3::zeros(), Vector3::z(), 0.5);
    let mut jacobian = DMatrix::zeros(3, 2);
    jacobian[(2, 0)] = 0.04;
    let p = Problem::new(
        vec![c],
        Vector3::zeros(),
        FrictionModel::default(),
        Some(Transmission {
            jacobian,
            actuation: Actuation {
                matrix: DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]),
                lower: DVector::from_vec(vec![0.0, 0.5]),
                upper: DVector::from_vec(vec![1.0, 1.0]),
            },
        }),
    )
    .unwrap();
    let q = quality(&p, &[force(0.0, 0.0, 1.0)]);
    assert_eq!(q.directions[0].solution.status, DirectionStatus::Infeasible);
    assert_eq!(q.quality, None);
    for (name, s) in solve_all(&p, &force(0.0, 0.0, 1.0)) {
        assert_eq!(s.status, DirectionStatus::Infeasible, "{name}");
    }
}
