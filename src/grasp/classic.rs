//! A scored grasp under the classic metrics beside the tendon-aware Q.
//!
//! [`MetricName`] names each metric as the command line does: `tendon` (Q of the hand over the
//! task), `abstract` (Q over the task of identical, independent contacts with normal force at
//! most `N`, the paper's abstract model), `epsilon-l1` and `epsilon-linf` (Ferrari–Canny ε,
//! [`crate::metric::classic::epsilon`]), `volume` (the L1 grasp wrench space's volume) and
//! `ellipsoid` (the smallest semi-axis of the hand's force manipulability ellipsoid). The
//! classic ones take torques as [`TorqueScaling`] says; [`ObjectRadii`] holds the object's
//! lengths GraspIt! and Dex-Net divide torques by, computed once per world.

use super::assemble::{abstract_problem, Score};
use super::file::MetricSettings;
use super::scene::Scene;
use super::world::World;
use super::GraspError;
use crate::metric::classic::{
    epsilon, force_ellipsoid, Epsilon, TorqueReference, TorqueScaling, WrenchNorm,
};
use crate::metric::{direction_solver, evaluate_quality, Backend};
use serde_json::{json, Value};

/// A metric of [`metric_values`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MetricName {
    /// The tendon-aware Q.
    Tendon,
    /// Q of the abstract contact model.
    Abstract,
    /// Ferrari–Canny ε of the L1 grasp wrench space.
    EpsilonL1,
    /// Ferrari–Canny ε of the L∞ grasp wrench space.
    EpsilonLinf,
    /// The L1 grasp wrench space's volume.
    Volume,
    /// The force manipulability ellipsoid's smallest semi-axis.
    Ellipsoid,
}

impl MetricName {
    /// Every metric, in the documentation's order.
    pub const ALL: [MetricName; 6] = [
        MetricName::Tendon,
        MetricName::Abstract,
        MetricName::EpsilonL1,
        MetricName::EpsilonLinf,
        MetricName::Volume,
        MetricName::Ellipsoid,
    ];

    /// The metric's name (`tendon`, `abstract`, `epsilon-l1`, `epsilon-linf`, `volume`,
    /// `ellipsoid`).
    pub fn name(self) -> &'static str {
        match self {
            MetricName::Tendon => "tendon",
            MetricName::Abstract => "abstract",
            MetricName::EpsilonL1 => "epsilon-l1",
            MetricName::EpsilonLinf => "epsilon-linf",
            MetricName::Volume => "volume",
            MetricName::Ellipsoid => "ellipsoid",
        }
    }

    /// The metrics of a comma-separated list, each once, in the list's order; an error naming
    /// an unknown one and the known names.
    pub fn parse_list(list: &str) -> Result<Vec<MetricName>, String> {
        let mut out = Vec::new();
        for item in list.split(',').map(str::trim) {
            let m = MetricName::ALL
                .into_iter()
                .find(|m| m.name() == item)
                .ok_or_else(|| {
                    let known: Vec<&str> = MetricName::ALL.iter().map(|m| m.name()).collect();
                    format!(
                        "unknown metric `{item}`: the metrics are {}",
                        known.join(", ")
                    )
                })?;
            if !out.contains(&m) {
                out.push(m);
            }
        }
        Ok(out)
    }
}

/// The object's lengths that torques are divided by: its largest radius from the centre of
/// mass (GraspIt!) and the median of its mesh vertices' distances from it (Dex-Net).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectRadii {
    /// The largest distance of a mesh vertex from the centre of mass (m).
    pub largest: f64,
    /// The median distance of the mesh vertices from the centre of mass (m).
    pub median: f64,
}

impl ObjectRadii {
    /// The radii of `world`'s object.
    pub fn of(world: &World) -> ObjectRadii {
        let c = world.center_of_mass;
        let mut d: Vec<f64> = world
            .object
            .mesh()
            .vertices
            .iter()
            .map(|v| (v - c).norm())
            .collect();
        d.sort_by(f64::total_cmp);
        let n = d.len();
        let median = match n {
            0 => 0.0,
            _ if n % 2 == 1 => d[n / 2],
            _ => 0.5 * (d[n / 2 - 1] + d[n / 2]),
        };
        ObjectRadii {
            largest: d.last().copied().unwrap_or(0.0),
            median,
        }
    }

    /// The torque reference of `scaling` for a scored grasp (scene frame).
    pub fn reference(
        &self,
        scene: &Scene,
        score: &Score,
        scaling: TorqueScaling,
    ) -> Result<TorqueReference, GraspError> {
        let com = scene.center_of_mass_in_scene();
        let (origin, length) = match scaling {
            TorqueScaling::GraspIt => (com, self.largest),
            TorqueScaling::DexNet => (com, self.median),
            TorqueScaling::Q1 => {
                let points: Vec<_> = score.contacts.iter().map(|c| c.point).collect();
                let r = TorqueScaling::q1_reference(&points).ok_or_else(|| {
                    GraspError::invalid(
                        "contacts",
                        "the Q1 torque scaling needs contacts at two or more distinct points",
                    )
                })?;
                (r.origin, r.length)
            }
        };
        if length <= 0.0 {
            return Err(GraspError::invalid(
                "object",
                format!(
                    "{}: the mesh has no extent about its centre of mass, so torques cannot be scaled",
                    scene.world.object_path.display()
                ),
            ));
        }
        Ok(TorqueReference { origin, length })
    }
}

/// One metric's value for a grasp.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricValue {
    /// Which metric.
    pub name: MetricName,
    /// Its value (`None` when it could not be computed, with the reason).
    pub value: Option<f64>,
    /// Why the value is 0 or missing, when it is.
    pub reason: Option<String>,
    /// The metric's details as JSON (facets, semi-axes, ...).
    pub details: Value,
}

/// How [`metric_values`] computes the classic metrics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassicSettings {
    /// The torque scaling of ε, volume and ellipsoid.
    pub scaling: TorqueScaling,
    /// The abstract model's largest normal force per contact (N).
    pub normal_force: f64,
}

fn failed(name: MetricName, reason: String) -> MetricValue {
    MetricValue {
        name,
        value: None,
        reason: Some(reason),
        details: Value::Null,
    }
}

/// The values of `names` for a scored grasp (see the module's documentation). A metric that
/// cannot be computed (the L∞ space too large, say) has no value and says why; the others are
/// unaffected.
pub fn metric_values(
    scene: &Scene,
    score: &Score,
    settings: &MetricSettings,
    radii: &ObjectRadii,
    classic: &ClassicSettings,
    names: &[MetricName],
) -> Vec<MetricValue> {
    let reference = radii.reference(scene, score, classic.scaling);
    // ε under L1 and the volume share one hull.
    let mut l1: Option<Result<Epsilon, String>> = None;
    names
        .iter()
        .map(|&name| {
            let reference = match (&reference, name) {
                (_, MetricName::Tendon | MetricName::Abstract) => None,
                (Ok(r), _) => Some(*r),
                (Err(e), _) => return failed(name, e.to_string()),
            };
            if matches!(name, MetricName::EpsilonL1 | MetricName::Volume) {
                let e = l1.get_or_insert_with(|| {
                    let r = reference.expect("classic metrics have a reference");
                    epsilon(&score.problem, &r, WrenchNorm::L1).map_err(|e| e.to_string())
                });
                return match e {
                    Ok(e) => l1_value(name, e),
                    Err(e) => failed(name, e.clone()),
                };
            }
            match one_metric(scene, score, settings, classic, name, reference) {
                Ok(v) => v,
                Err(e) => failed(name, e.to_string()),
            }
        })
        .collect()
}

fn one_metric(
    scene: &Scene,
    score: &Score,
    settings: &MetricSettings,
    classic: &ClassicSettings,
    name: MetricName,
    reference: Option<TorqueReference>,
) -> Result<MetricValue, GraspError> {
    let quality_reason = |q: &crate::metric::Quality| match q.quality {
        Some(_) => None,
        None => Some("no task wrench is optimal, or one is infeasible or failed".to_string()),
    };
    // `metric_values` gives the classic metrics their reference.
    let scaled =
        || reference.ok_or_else(|| GraspError::invalid("torque_scaling", "no torque reference"));
    Ok(match name {
        MetricName::Tendon => MetricValue {
            name,
            value: score.quality.quality,
            reason: quality_reason(&score.quality),
            details: json!({ "limiting_task": score.quality.limiting_task }),
        },
        MetricName::Abstract => {
            let problem = abstract_problem(scene, &score.contacts, settings, classic.normal_force)?;
            let mut solver = direction_solver(&problem, Backend::Auto)?;
            let q = evaluate_quality(solver.as_mut(), &score.wrenches)?;
            MetricValue {
                name,
                value: q.quality,
                reason: quality_reason(&q),
                details: json!({ "limiting_task": q.limiting_task, "normal_force": classic.normal_force }),
            }
        }
        MetricName::EpsilonL1 | MetricName::Volume => unreachable!("shared with the L1 hull"),
        MetricName::EpsilonLinf => l1_value(
            name,
            &epsilon(&score.problem, &scaled()?, WrenchNorm::LInf)?,
        ),
        MetricName::Ellipsoid => {
            let e = force_ellipsoid(&score.problem, &scaled()?)?;
            MetricValue {
                name,
                value: Some(e.smallest()),
                reason: (e.smallest() == 0.0).then(|| {
                    "the actuators cannot apply some wrench through least-squares contact forces (the ellipsoid is flat)".to_string()
                }),
                details: json!({
                    "semi_axes": e.semi_axes,
                    "smallest_axis": e.axes[5].as_slice(),
                }),
            }
        }
    })
}

/// The value of ε (L1 or L∞) or of the volume from an [`Epsilon`].
fn l1_value(name: MetricName, e: &Epsilon) -> MetricValue {
    if name == MetricName::Volume {
        return MetricValue {
            name,
            value: Some(e.volume),
            reason: (e.rank < 6).then(|| {
                format!(
                    "the grasp wrench space spans {} of the 6 wrench dimensions",
                    e.rank
                )
            }),
            details: json!({ "rank": e.rank }),
        };
    }
    MetricValue {
        name,
        value: Some(e.value),
        reason: e.reason.clone(),
        details: json!({
            "rank": e.rank,
            "facets": e.facets,
            "vertices": e.vertices,
            "weakest_direction": e.weakest_direction.filter(|_| e.value > 0.0).map(|u| u.as_slice().to_vec()),
        }),
    }
}

/// The metrics as JSON: `{ "torque_scaling": { "name", "origin", "length" }, "normal_force",
/// "values": { NAME: { "value", "reason", ...details } } }`.
pub fn metrics_json(
    scene: &Scene,
    score: &Score,
    radii: &ObjectRadii,
    classic: &ClassicSettings,
    values: &[MetricValue],
) -> Value {
    let reference = radii.reference(scene, score, classic.scaling).ok();
    let mut map = serde_json::Map::new();
    for v in values {
        let mut entry = json!({ "value": v.value, "reason": v.reason });
        if let Value::Object(details) = &v.details {
            for (k, x) in details {
                entry[k] = x.clone();
            }
        }
        map.insert(v.name.name().to_string(), entry);
    }
    json!({
        "torque_scaling": {
            "name": classic.scaling.name(),
            "origin": reference.map(|r| r.origin.as_slice().to_vec()),
            "length": reference.map(|r| r.length),
        },
        "normal_force": classic.normal_force,
        "values": Value::Object(map),
    })
}
