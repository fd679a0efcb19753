//! tendongrasp: the tendon-aware grasp quality metric of Fu & Pollard (IROS 2006) and the
//! machinery around it (objects, hands, grasps, synthesis).
//!
//! The quality of the paper's abstract two-contact bottle grasp for its task (a), supporting
//! 10 N along +y against 1 N disturbances, is `2 μ N / 10 N`:
//!
//! ```
//! use nalgebra::{Vector3, Vector6};
//! use tendongrasp::metric::{direction_solver, evaluate_quality, Backend, Contact, FrictionModel, Problem};
//!
//! let (mu, n) = (0.8, 13.94);
//! let contacts = vec![
//!     Contact::point(Vector3::new(0.0325, 0.0, 0.0), -Vector3::x(), mu).with_max_normal_force(n),
//!     Contact::point(Vector3::new(-0.0325, 0.0, 0.0), Vector3::x(), mu).with_max_normal_force(n),
//! ];
//! let problem = Problem::new(contacts, Vector3::zeros(), FrictionModel::default(), None).unwrap();
//! let force = |x, y, z| Vector6::new(x, y, z, 0.0, 0.0, 0.0);
//! let task = [force(0.0, 10.0, 0.0), force(1.0, 0.0, 0.0), force(-1.0, 0.0, 0.0),
//!             force(0.0, -1.0, 0.0), force(0.0, 0.0, 1.0), force(0.0, 0.0, -1.0)];
//! let mut solver = direction_solver(&problem, Backend::Auto).unwrap();
//! let q = evaluate_quality(solver.as_mut(), &task).unwrap();
//! assert!((q.quality.unwrap() - 2.0 * mu * n / 10.0).abs() < 1e-9);
//! assert_eq!(q.limiting_task, Some(0));
//! ```

pub mod dataset;
pub mod export;
pub mod format;
pub mod grasp;
pub mod hand;
pub mod ik;
pub mod metric;
pub mod numbers;
pub mod object;
pub mod paper;
pub mod rank;
pub mod report;
pub mod search;
pub mod task;
