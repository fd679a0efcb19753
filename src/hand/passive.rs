//! Passive constraints: mechanics beyond a hand file's actuators, each declared and named.
//!
//! A hand is what its file declares: its actuators (joint motors, fixed and spatial tendons,
//! muscles) within their force ranges, as MuJoCo simulates them. Nothing else is inferred from
//! the file's structure. Passive constraints add reactions to the joint equilibrium
//! `Jᵀ f = M a + Σ_c r_c e_c` of the metric, one column `e_c` and one reaction `r_c` per
//! constraint that acts at the pose:
//!
//! - **rigid** joint `j` (locked: it carries any torque, as the paper's Shadow model treats the
//!   distal joint J1): `e_c = e_j`, `r_c` free;
//! - **inequality** `q_a ≤ q_b` (a mechanical stop, such as the Shadow hand's J1 ≤ J2): acts
//!   only when the pose is on it, `q_b − q_a ≤ ` [`PASSIVE_TOLERANCE`]; the stop pushes `q_a`
//!   down and `q_b` up, `e_c = e_b − e_a`, `r_c ≥ 0` (the reaction `−r ∇(q_a − q_b)` of the
//!   constraint). A pose with `q_a − q_b > ` [`PASSIVE_TOLERANCE`] violates it: an error;
//! - **joint limits**: a hinge or slide within [`PASSIVE_TOLERANCE`] of the lower end of its
//!   range gets `e_c = e_j`, `r_c ≥ 0` (the limit pushes it up), of the upper end
//!   `e_c = −e_j`, `r_c ≥ 0`, as MuJoCo's limit constraint does.
//!
//! They are declared by the hand file (a `<custom><text name="joint_inequalities"
//! data="A &lt;= B; C &lt;= D"/>` note, for stops MJCF cannot state), by a sidecar
//! `NAME.passive.json` next to a hand file `NAME.xml` or `NAME.urdf` (the same fields as a
//! grasp file's `metric.passive`: `{"rigid": [...], "inequalities": ["A <= B"], "joint_limits":
//! true}`, for a third-party file), by the grasp file's `metric.passive` and by the commands'
//! `--rigid`, `--inequality` and `--joint-limits` flags; the declarations add up.

use super::model::{HandModel, JointKind};
use serde::{Deserialize, Serialize};

/// How close (rad or m) a pose must be to a stop or a range limit for it to act, and how far
/// past a declared inequality it may be before it is an error.
pub const PASSIVE_TOLERANCE: f64 = 1e-4;

/// The name of the hand-file note that declares joint inequalities.
pub const INEQUALITY_NOTE: &str = "joint_inequalities";

/// Passive constraints as written: joint names and `"A <= B"` inequalities (a grasp file's
/// `metric.passive`, a hand's sidecar, the command-line flags).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PassiveSpec {
    /// Joints treated as locked: they carry any torque.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rigid: Vec<String>,
    /// Stops `"A <= B"`, acting only where the pose is on them.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inequalities: Vec<String>,
    /// Joints on a limit of their range get a one-sided reaction.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub joint_limits: bool,
}

/// A passive constraint that cannot be used, with the field it came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PassiveError {
    /// The field: `rigid[0]`, `inequalities[1]`.
    pub field: String,
    /// What is wrong and what to do.
    pub reason: String,
}

/// A stop `q_lesser ≤ q_greater` between two joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Inequality {
    /// The joint that stays below.
    pub lesser: usize,
    /// The joint that stays above.
    pub greater: usize,
}

/// Passive constraints resolved against a model: joint indices.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct PassiveConstraints {
    /// Locked joints.
    pub rigid: Vec<usize>,
    /// Stops.
    pub inequalities: Vec<Inequality>,
    /// Whether joints on their range limits react.
    pub joint_limits: bool,
}

/// One passive constraint acting at a pose: a reaction column of the joint equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reaction {
    /// A locked joint's torque (free).
    Rigid {
        /// The joint.
        joint: usize,
    },
    /// A stop the pose is on (its reaction ≥ 0).
    Stop(Inequality),
    /// A range limit the joint is on (its reaction ≥ 0, pushing back into the range).
    Limit {
        /// The joint.
        joint: usize,
        /// At the upper end of the range (else the lower).
        upper: bool,
    },
}

/// A pose past a declared inequality.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// The stop.
    pub inequality: Inequality,
    /// `q_lesser`.
    pub lesser_value: f64,
    /// `q_greater`.
    pub greater_value: f64,
}

fn joint_name(model: &HandModel, j: usize) -> String {
    model.joints[j]
        .name
        .clone()
        .unwrap_or_else(|| format!("joint{j}"))
}

impl Inequality {
    /// `"A <= B"`.
    pub fn describe(&self, model: &HandModel) -> String {
        format!(
            "{} <= {}",
            joint_name(model, self.lesser),
            joint_name(model, self.greater)
        )
    }
}

impl Violation {
    /// What is wrong, with the joints' values.
    pub fn describe(&self, model: &HandModel) -> String {
        format!(
            "{} = {} > {} = {} violates the declared inequality {} (a pose past a stop cannot be held): set {} ≤ {}",
            joint_name(model, self.inequality.lesser),
            self.lesser_value,
            joint_name(model, self.inequality.greater),
            self.greater_value,
            self.inequality.describe(model),
            joint_name(model, self.inequality.lesser),
            joint_name(model, self.inequality.greater),
        )
    }
}

/// Parses `"A <= B"` into the stop of joints `A` and `B` of `model`.
pub fn parse_inequality(model: &HandModel, text: &str) -> Result<Inequality, String> {
    let (a, b) = text
        .split_once("<=")
        .ok_or_else(|| format!("`{text}`: write an inequality as `JOINT_A <= JOINT_B`"))?;
    let joint = |name: &str| {
        let name = name.trim();
        let j = model
            .joint(name)
            .ok_or_else(|| format!("`{text}`: the hand has no joint `{name}`"))?;
        if !matches!(model.joints[j].kind, JointKind::Hinge | JointKind::Slide) {
            return Err(format!(
                "`{text}`: `{name}` is a ball or free joint; inequalities join hinges and slides"
            ));
        }
        Ok(j)
    };
    let (lesser, greater) = (joint(a)?, joint(b)?);
    if lesser == greater {
        return Err(format!("`{text}`: a joint cannot be bounded by itself"));
    }
    Ok(Inequality { lesser, greater })
}

/// Parses the hand-file note's text, `A <= B` items separated by `;`.
pub fn parse_inequality_note(model: &HandModel, text: &str) -> Result<Vec<Inequality>, String> {
    text.split(';')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|item| parse_inequality(model, item))
        .collect()
}

impl PassiveSpec {
    /// Whether nothing is declared.
    pub fn is_empty(&self) -> bool {
        self.rigid.is_empty() && self.inequalities.is_empty() && !self.joint_limits
    }

    /// Adds `other`'s declarations (each once).
    pub fn extend(&mut self, other: &PassiveSpec) {
        for r in &other.rigid {
            if !self.rigid.contains(r) {
                self.rigid.push(r.clone());
            }
        }
        for i in &other.inequalities {
            if !self.inequalities.contains(i) {
                self.inequalities.push(i.clone());
            }
        }
        self.joint_limits |= other.joint_limits;
    }

    /// The constraints with joints looked up in `model`; an error names the field
    /// (`rigid[k]`, `inequalities[k]`).
    pub fn resolve(&self, model: &HandModel) -> Result<PassiveConstraints, PassiveError> {
        let mut out = PassiveConstraints {
            joint_limits: self.joint_limits,
            ..Default::default()
        };
        for (k, name) in self.rigid.iter().enumerate() {
            let error = |reason: String| PassiveError {
                field: format!("rigid[{k}]"),
                reason,
            };
            let j = model
                .joint(name)
                .ok_or_else(|| error(format!("the hand has no joint `{name}`")))?;
            if !matches!(model.joints[j].kind, JointKind::Hinge | JointKind::Slide) {
                return Err(error(format!(
                    "`{name}` is a ball or free joint: only hinges and slides can be rigid"
                )));
            }
            if !out.rigid.contains(&j) {
                out.rigid.push(j);
            }
        }
        for (k, text) in self.inequalities.iter().enumerate() {
            let inequality = parse_inequality(model, text).map_err(|reason| PassiveError {
                field: format!("inequalities[{k}]"),
                reason,
            })?;
            if !out.inequalities.contains(&inequality) {
                out.inequalities.push(inequality);
            }
        }
        Ok(out)
    }
}

impl PassiveConstraints {
    /// Whether nothing is declared.
    pub fn is_empty(&self) -> bool {
        self.rigid.is_empty() && self.inequalities.is_empty() && !self.joint_limits
    }

    /// Both sets of declarations (each once).
    pub fn union(&self, other: &PassiveConstraints) -> PassiveConstraints {
        let mut out = self.clone();
        for &j in &other.rigid {
            if !out.rigid.contains(&j) {
                out.rigid.push(j);
            }
        }
        for &i in &other.inequalities {
            if !out.inequalities.contains(&i) {
                out.inequalities.push(i);
            }
        }
        out.joint_limits |= other.joint_limits;
        out
    }

    /// The declarations as written (joint names).
    pub fn spec(&self, model: &HandModel) -> PassiveSpec {
        PassiveSpec {
            rigid: self.rigid.iter().map(|&j| joint_name(model, j)).collect(),
            inequalities: self
                .inequalities
                .iter()
                .map(|i| i.describe(model))
                .collect(),
            joint_limits: self.joint_limits,
        }
    }

    /// The first declared inequality the pose violates (`q_a − q_b > ` [`PASSIVE_TOLERANCE`]).
    pub fn violation(&self, model: &HandModel, qpos: &[f64]) -> Option<Violation> {
        let q = |j: usize| qpos[model.joints[j].qpos_address];
        self.inequalities
            .iter()
            .find(|i| q(i.lesser) - q(i.greater) > PASSIVE_TOLERANCE)
            .map(|&inequality| Violation {
                inequality,
                lesser_value: q(inequality.lesser),
                greater_value: q(inequality.greater),
            })
    }

    /// The constraints acting at `qpos` (see the module's documentation): rigid joints, the
    /// stops the pose is on, and with `joint_limits` the range limits it is on (a rigid joint's
    /// limits add nothing). A violated inequality is an error.
    pub fn reactions(&self, model: &HandModel, qpos: &[f64]) -> Result<Vec<Reaction>, Violation> {
        if let Some(v) = self.violation(model, qpos) {
            return Err(v);
        }
        let q = |j: usize| qpos[model.joints[j].qpos_address];
        let mut out: Vec<Reaction> = self
            .rigid
            .iter()
            .map(|&joint| Reaction::Rigid { joint })
            .collect();
        out.extend(
            self.inequalities
                .iter()
                .filter(|i| q(i.greater) - q(i.lesser) <= PASSIVE_TOLERANCE)
                .map(|&i| Reaction::Stop(i)),
        );
        if self.joint_limits {
            for (j, joint) in model.joints.iter().enumerate() {
                let Some([lo, hi]) = joint.range else {
                    continue;
                };
                if self.rigid.contains(&j)
                    || !matches!(joint.kind, JointKind::Hinge | JointKind::Slide)
                {
                    continue;
                }
                if q(j) - lo <= PASSIVE_TOLERANCE {
                    out.push(Reaction::Limit {
                        joint: j,
                        upper: false,
                    });
                }
                if hi - q(j) <= PASSIVE_TOLERANCE && hi > lo {
                    out.push(Reaction::Limit {
                        joint: j,
                        upper: true,
                    });
                }
            }
        }
        Ok(out)
    }
}

impl Reaction {
    /// The constraint's name in results: `rigid rh_FFJ1`, `rh_FFJ1 <= rh_FFJ2`,
    /// `rh_FFJ3 lower limit`.
    pub fn describe(&self, model: &HandModel) -> String {
        match self {
            Reaction::Rigid { joint } => format!("rigid {}", joint_name(model, *joint)),
            Reaction::Stop(i) => i.describe(model),
            Reaction::Limit { joint, upper } => format!(
                "{} {} limit",
                joint_name(model, *joint),
                if *upper { "upper" } else { "lower" }
            ),
        }
    }

    /// The reaction's column of the joint equilibrium, as `(dof, coefficient)` pairs.
    pub fn column(&self, model: &HandModel) -> Vec<(usize, f64)> {
        let dof = |j: usize| model.joints[j].dof_address;
        match *self {
            Reaction::Rigid { joint } => vec![(dof(joint), 1.0)],
            Reaction::Stop(i) => vec![(dof(i.greater), 1.0), (dof(i.lesser), -1.0)],
            Reaction::Limit { joint, upper } => {
                vec![(dof(joint), if upper { -1.0 } else { 1.0 })]
            }
        }
    }

    /// The reaction's bounds: free for a rigid joint, `[0, ∞)` for a stop or a limit.
    pub fn bounds(&self) -> (f64, f64) {
        match self {
            Reaction::Rigid { .. } => (f64::NEG_INFINITY, f64::INFINITY),
            _ => (0.0, f64::INFINITY),
        }
    }
}
