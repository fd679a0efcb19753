//! The classic metrics (Ferrari–Canny ε, GWS volume, force ellipsoid) against closed forms, a
//! brute-force facet enumeration and the support function.

use nalgebra::{DMatrix, Rotation3, Unit, Vector3, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tendongrasp::metric::classic::hull::convex_hull;
use tendongrasp::metric::classic::{
    contact_wrenches, epsilon, force_ellipsoid, gws_volume, support_function, TorqueReference,
    WrenchNorm,
};
use tendongrasp::metric::instances::{random_abstract_problem, random_hand_problem, InstanceSize};
use tendongrasp::metric::{Contact, FrictionModel, Problem};

fn unit_reference() -> TorqueReference {
    TorqueReference {
        origin: Vector3::zeros(),
        length: 1.0,
    }
}

fn problem(contacts: Vec<Contact>, sides: usize) -> Problem {
    Problem::new(
        contacts,
        Vector3::zeros(),
        FrictionModel::Pyramid { sides },
        None,
    )
    .unwrap()
}

/// The vertices of a regular tetrahedron on the unit sphere.
fn tetrahedron() -> Vec<Vector3<f64>> {
    [
        [1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
    ]
    .iter()
    .map(|v| Vector3::from(*v) / 3f64.sqrt())
    .collect()
}

/// Contacts at `points` with normals to the origin, friction μ.
fn inward(points: &[Vector3<f64>], mu: f64) -> Vec<Contact> {
    points
        .iter()
        .map(|p| Contact::point(*p, -p.normalize(), mu))
        .collect()
}

/// ε by brute force: every 6 of the points that span a hyperplane with all the points on one
/// side of it is a facet; ε is the least distance of such a hyperplane from the origin (0 if
/// the origin is on the wrong side of any).
fn brute_force_epsilon(points: &[Vector6<f64>]) -> f64 {
    let n = points.len();
    let mut best = f64::INFINITY;
    let mut idx = [0usize, 1, 2, 3, 4, 5];
    loop {
        // The hyperplane's normal: the null vector of the five edges (a zero sixth row).
        let mut a = DMatrix::zeros(6, 6);
        for r in 0..5 {
            a.set_row(r, &(points[idx[r + 1]] - points[idx[0]]).transpose());
        }
        let svd = a.svd(false, true);
        let vt = svd.v_t.unwrap();
        let mut sigma: Vec<(f64, usize)> = svd
            .singular_values
            .iter()
            .enumerate()
            .map(|(i, &s)| (s, i))
            .collect();
        sigma.sort_by(|x, y| x.0.total_cmp(&y.0));
        if sigma[1].0 > 1e-9 {
            let normal = Vector6::from_iterator(vt.row(sigma[0].1).iter().copied());
            let b = normal.dot(&points[idx[0]]);
            let side: Vec<f64> = points.iter().map(|p| normal.dot(p) - b).collect();
            let (lo, hi) = side
                .iter()
                .fold((0.0f64, 0.0f64), |(lo, hi), &s| (lo.min(s), hi.max(s)));
            if hi <= 1e-9 || lo >= -1e-9 {
                // A supporting hyperplane: the origin's signed distance on the points' side.
                let inside = if hi <= 1e-9 { b } else { -b };
                best = best.min(inside.max(0.0));
            }
        }
        // The next 6-subset in lexicographic order.
        let mut k = 5;
        loop {
            if idx[k] < n - 6 + k {
                idx[k] += 1;
                for m in k + 1..6 {
                    idx[m] = idx[m - 1] + 1;
                }
                break;
            }
            if k == 0 {
                return best;
            }
            k -= 1;
        }
    }
}

#[test]
fn two_antipodal_frictionless_contacts_give_zero_with_a_reason() {
    let p = Vector3::new(0.03, 0.0, 0.0);
    let e = epsilon(
        &problem(inward(&[p, -p], 0.0), 8),
        &unit_reference(),
        WrenchNorm::L1,
    )
    .unwrap();
    assert_eq!(e.value, 0.0);
    assert_eq!(e.rank, 1);
    assert!(e.reason.unwrap().contains("spans 1 of the 6"));
    // With friction two contacts still cannot resist torque about the line through them.
    let e = epsilon(
        &problem(inward(&[p, -p], 0.8), 8),
        &unit_reference(),
        WrenchNorm::LInf,
    )
    .unwrap();
    assert_eq!((e.value, e.rank), (0.0, 5));
}

#[test]
fn frictionless_tetrahedron_contacts_span_forces_only_with_inradius_one_third() {
    // Normals through the centre apply no torque, so the space is 3-D: the forces −v_j, a
    // regular tetrahedron of circumradius 1 whose inradius is 1/3 (the facet opposite −v_j
    // is at distance v_j·(−(−v_j))/3: the mean of the other three vertices is v_j/3).
    let contacts = inward(&tetrahedron(), 0.0);
    let e = epsilon(
        &problem(contacts.clone(), 8),
        &unit_reference(),
        WrenchNorm::L1,
    )
    .unwrap();
    assert_eq!((e.value, e.rank), (0.0, 3));
    let wrenches: Vec<Vector6<f64>> = contact_wrenches(&problem(contacts, 8), &unit_reference())
        .into_iter()
        .flatten()
        .collect();
    let hull = convex_hull(&wrenches).unwrap();
    assert_eq!(hull.rank, 3);
    assert_eq!(hull.facets.len(), 4);
    for f in &hull.facets {
        assert!((f.offset - 1.0 / 3.0).abs() < 1e-12, "{}", f.offset);
    }
    // Its volume: 8√3/27 for the regular tetrahedron of circumradius 1.
    assert!((hull.volume() - 8.0 * 3f64.sqrt() / 27.0).abs() < 1e-12);
}

#[test]
fn tetrahedron_contacts_with_friction_match_a_brute_force_facet_enumeration() {
    // Four contacts at the tetrahedron's vertices, μ = 0.5, three-sided pyramids: 12 points,
    // every one of the 924 six-subsets tried as a facet.
    for mu in [0.3, 0.5, 1.0] {
        let p = problem(inward(&tetrahedron(), mu), 3);
        let wrenches: Vec<Vector6<f64>> = contact_wrenches(&p, &unit_reference())
            .into_iter()
            .flatten()
            .collect();
        let expected = brute_force_epsilon(&wrenches);
        let e = epsilon(&p, &unit_reference(), WrenchNorm::L1).unwrap();
        assert_eq!(e.rank, 6);
        assert!(expected > 0.0);
        assert!(
            (e.value - expected).abs() < 1e-9,
            "μ = {mu}: {} vs {expected}",
            e.value
        );
    }
}

#[test]
fn the_l_infinity_space_matches_the_minkowski_sum_of_every_combination() {
    // Built contact by contact with pruning, against the hull of all (m + 1)^n sums.
    let p = problem(inward(&tetrahedron()[..3], 0.6), 4);
    let per_contact = contact_wrenches(&p, &unit_reference());
    let mut sums = vec![Vector6::zeros()];
    for w in &per_contact {
        let mut next = Vec::new();
        for s in &sums {
            next.push(*s);
            next.extend(w.iter().map(|x| s + x));
        }
        sums = next;
    }
    assert_eq!(sums.len(), 125);
    let direct = convex_hull(&sums).unwrap();
    let e = epsilon(&p, &unit_reference(), WrenchNorm::LInf).unwrap();
    let four = problem(inward(&tetrahedron(), 0.6), 4);
    let e4 = epsilon(&four, &unit_reference(), WrenchNorm::LInf).unwrap();
    assert_eq!(e.rank, direct.rank);
    assert!(e4.value > 0.0);
    let v = gws_volume(&four, &unit_reference(), WrenchNorm::LInf).unwrap();
    let mut all = vec![Vector6::zeros()];
    for w in &contact_wrenches(&four, &unit_reference()) {
        let mut next = Vec::new();
        for s in &all {
            next.push(*s);
            next.extend(w.iter().map(|x| s + x));
        }
        all = next;
    }
    let brute = convex_hull(&all).unwrap();
    assert!((v.value - brute.volume()).abs() < 1e-9 * brute.volume());
    let origin = brute.local(&Vector6::zeros());
    let direct_eps = brute
        .facets
        .iter()
        .map(|f| f.offset - f.normal.dot(&origin))
        .fold(f64::INFINITY, f64::min);
    assert!(
        (e4.value - direct_eps).abs() < 1e-9,
        "{} vs {direct_eps}",
        e4.value
    );
}

fn random_rotation(rng: &mut ChaCha8Rng) -> Rotation3<f64> {
    let axis = Vector3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    );
    Rotation3::from_axis_angle(&Unit::new_normalize(axis), rng.random_range(0.0..6.0))
}

/// The same contacts with their pyramids' tangents fixed (the default tangent rule is not
/// rotation-equivariant), rotated by `r`.
fn rotated(p: &Problem, r: &Rotation3<f64>) -> Problem {
    let contacts = p
        .contacts()
        .iter()
        .map(|c| Contact {
            position: r * c.position,
            normal: r * c.normal,
            tangent: Some(r * c.frame().t1),
            ..c.clone()
        })
        .collect();
    Problem::new(contacts, r * p.wrench_origin(), p.friction_model(), None).unwrap()
}

#[test]
fn epsilon_and_volume_are_invariant_under_rotation_and_l1_nests_in_l_infinity() {
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    let reference = TorqueReference {
        origin: Vector3::zeros(),
        length: 0.04,
    };
    let mut closures = 0;
    for seed in 0..8 {
        let count = 3 + seed as usize % 2;
        let p = random_abstract_problem(count, FrictionModel::Pyramid { sides: 4 }, seed);
        let r = random_rotation(&mut rng);
        let q = rotated(&p, &r);
        for norm in [WrenchNorm::L1, WrenchNorm::LInf] {
            let (a, b) = (
                epsilon(&p, &reference, norm).unwrap(),
                epsilon(&q, &reference, norm).unwrap(),
            );
            assert!((a.value - b.value).abs() < 1e-9, "{norm:?}: {a:?} vs {b:?}");
            assert!((a.volume - b.volume).abs() < 1e-9 * a.volume.max(1.0));
        }
        let l1 = epsilon(&p, &reference, WrenchNorm::L1).unwrap();
        let linf = epsilon(&p, &reference, WrenchNorm::LInf).unwrap();
        assert!(l1.value <= linf.value + 1e-12, "{l1:?} > {linf:?}");
        assert_eq!(
            l1.value > 0.0,
            linf.value > 0.0,
            "the spaces are cones' sections alike"
        );
        if linf.value > 0.0 {
            closures += 1;
            continue;
        }
        // No force closure: along the nearest facet's normal (torques unscaled back) the
        // abstract LP of the same contacts gives α = 0.
        let u = linf.weakest_direction.expect("rank 6");
        let s = Vector6::new(u[0], u[1], u[2], u[3] / 0.04, u[4] / 0.04, u[5] / 0.04).normalize();
        let mut solver =
            tendongrasp::metric::direction_solver(&p, tendongrasp::metric::Backend::Clarabel)
                .unwrap();
        let alpha = solver.solve_direction(&s).alpha.unwrap();
        assert!(alpha.abs() < 1e-6, "seed {seed}: α = {alpha}");
    }
    assert!(closures >= 3, "{closures} force closures in 8");
}

/// The smallest support value over `samples` random unit directions, each refined by a
/// shrinking random local search.
fn support_minimum(
    wrenches: &[Vec<Vector6<f64>>],
    norm: WrenchNorm,
    samples: usize,
    rng: &mut ChaCha8Rng,
) -> f64 {
    let random_unit =
        |rng: &mut ChaCha8Rng| Vector6::from_fn(|_, _| rng.random_range(-1.0f64..1.0)).normalize();
    let mut best = f64::INFINITY;
    for _ in 0..samples {
        let mut u = random_unit(rng);
        let mut h = support_function(wrenches, norm, &u);
        let mut step = 0.3;
        while step > 1e-7 {
            let mut improved = false;
            for _ in 0..12 {
                let v = (u + random_unit(rng) * step).normalize();
                let hv = support_function(wrenches, norm, &v);
                if hv < h {
                    (u, h, improved) = (v, hv, true);
                }
            }
            if !improved {
                step *= 0.5;
            }
        }
        best = best.min(h);
    }
    best
}

#[test]
fn the_support_function_minimum_converges_to_epsilon_from_above() {
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let reference = TorqueReference {
        origin: Vector3::zeros(),
        length: 0.04,
    };
    for seed in [3, 8] {
        let p = random_abstract_problem(4, FrictionModel::Pyramid { sides: 4 }, seed);
        let wrenches = contact_wrenches(&p, &reference);
        for norm in [WrenchNorm::L1, WrenchNorm::LInf] {
            let e = epsilon(&p, &reference, norm).unwrap().value;
            assert!(e > 0.0);
            // Every direction's support value bounds ε from above.
            for _ in 0..2000 {
                let u = Vector6::from_fn(|_, _| rng.random_range(-1.0f64..1.0)).normalize();
                assert!(support_function(&wrenches, norm, &u) >= e - 1e-12);
            }
            // The nearest facet's normal attains it exactly.
            let u = epsilon(&p, &reference, norm)
                .unwrap()
                .weakest_direction
                .unwrap();
            assert!((support_function(&wrenches, norm, &u) - e).abs() < 1e-12);
            // More directions come closer, from above.
            let first = support_minimum(&wrenches, norm, 1, &mut rng);
            let mut previous = first;
            for samples in [10, 60] {
                let m = support_minimum(&wrenches, norm, samples, &mut rng).min(previous);
                assert!(m >= e - 1e-12 && m <= previous);
                previous = m;
            }
            assert!(previous - e <= first - e, "{norm:?}: {previous} vs ε {e}");
            assert!((previous - e) / e < 0.1, "{norm:?}: {previous} vs ε {e}");
        }
    }
}

#[test]
fn the_force_ellipsoid_of_a_square_jacobian_is_the_grasp_maps_singular_values() {
    // One contact, three joints whose Jacobian is the identity, actuators the identity with
    // reach 1: A = G, whose force rows are I and whose torque rows are [p]×/L.
    let contacts = vec![Contact::point(
        Vector3::new(0.0, 0.0, 0.02),
        -Vector3::z(),
        0.5,
    )];
    let transmission = tendongrasp::metric::Transmission {
        jacobian: DMatrix::identity(3, 3),
        actuation: tendongrasp::metric::Actuation {
            matrix: DMatrix::identity(3, 3) * 2.0,
            lower: nalgebra::DVector::from_element(3, -1.0),
            upper: nalgebra::DVector::from_element(3, 1.0),
        },
    };
    let p = Problem::new(
        contacts,
        Vector3::zeros(),
        FrictionModel::default(),
        Some(transmission),
    )
    .unwrap();
    let e = force_ellipsoid(
        &p,
        &TorqueReference {
            origin: Vector3::zeros(),
            length: 0.02,
        },
    )
    .unwrap();
    // A = 2 [I; [z]×]: singular values 2√2 (x, y: a force and its torque) twice, 2 (z), then 0.
    let expected = [2.0 * 2f64.sqrt(), 2.0 * 2f64.sqrt(), 2.0, 0.0, 0.0, 0.0];
    for (a, b) in e.semi_axes.iter().zip(expected) {
        assert!((a - b).abs() < 1e-12, "{:?}", e.semi_axes);
    }
    assert_eq!(e.smallest(), 0.0);
    // A whole random hand has six non-zero semi-axes.
    let hand = random_hand_problem(InstanceSize::WHOLE_HAND, FrictionModel::default(), 3);
    let e = force_ellipsoid(
        &hand,
        &TorqueReference {
            origin: Vector3::zeros(),
            length: 0.04,
        },
    )
    .unwrap();
    assert!(e.smallest() > 0.0 && e.semi_axes[0] >= e.semi_axes[5]);
}
