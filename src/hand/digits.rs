//! The hand's digits, read off its kinematic tree.
//!
//! A **branch** is a body with more than one child body (the Shadow hand's palm, MyoHand's
//! capitate). A **digit** is the serial chain of bodies from a leaf body up to, not including,
//! its nearest branching ancestor (or the root), provided that chain holds a hinge joint: a
//! finger or a thumb, its last body the **fingertip**. Leaves without a hinge of their chain
//! (MyoHand's carpal bones, a fixed sensor on the palm) are not digits. A digit's name is its first body's
//! (the child of the branch), so `hand info` and grasp synthesis speak of `rh_ffknuckle`,
//! `thumb_metacarpal`, `firstmc`.

use super::model::{HandModel, JointKind};

/// One digit: its bodies from the branch's child down to the fingertip.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Digit {
    /// Bodies, from the child of the branching ancestor to the fingertip.
    pub bodies: Vec<usize>,
}

impl Digit {
    /// The fingertip body.
    pub fn tip(&self) -> usize {
        *self.bodies.last().expect("a digit has bodies")
    }

    /// The digit's name: its first body's, or `body{index}` for an unnamed one.
    pub fn name(&self, model: &HandModel) -> String {
        body_name(model, self.bodies[0])
    }
}

fn body_name(model: &HandModel, b: usize) -> String {
    model.bodies[b]
        .name
        .clone()
        .unwrap_or_else(|| format!("body{b}"))
}

/// Number of child bodies of each body.
fn child_counts(model: &HandModel) -> Vec<usize> {
    let mut children = vec![0usize; model.bodies.len()];
    for body in &model.bodies {
        if let Some(p) = body.parent {
            children[p] += 1;
        }
    }
    children
}

/// The digits of a model (see the module's documentation), in the order of their fingertips.
pub fn digits(model: &HandModel) -> Vec<Digit> {
    let children = child_counts(model);
    let mut out = Vec::new();
    for leaf in (1..model.bodies.len()).filter(|&b| children[b] == 0) {
        let mut chain = vec![leaf];
        let mut b = leaf;
        while let Some(p) = model.bodies[b].parent {
            if p == 0 || children[p] > 1 {
                break;
            }
            chain.push(p);
            b = p;
        }
        let hinges = chain
            .iter()
            .flat_map(|&b| &model.bodies[b].joints)
            .filter(|&&j| model.joints[j].kind == JointKind::Hinge)
            .count();
        if hinges > 0 {
            chain.reverse();
            out.push(Digit { bodies: chain });
        }
    }
    out
}

/// For each body, the index of the digit it belongs to ([`digits`]), if any.
pub fn body_digits(model: &HandModel, digits: &[Digit]) -> Vec<Option<usize>> {
    let mut of = vec![None; model.bodies.len()];
    for (d, digit) in digits.iter().enumerate() {
        for &b in &digit.bodies {
            of[b] = Some(d);
        }
    }
    of
}

/// For each body, the name of the chain it hangs on: the child of its nearest branching
/// ancestor, or `None` above the first branch (the base chain: forearm, wrist, palm). For a
/// digit's body this is the digit's name.
pub fn branch_names(model: &HandModel) -> Vec<Option<String>> {
    let children = child_counts(model);
    let mut names: Vec<Option<String>> = vec![None; model.bodies.len()];
    // Bodies are in tree order: a parent's entry is known before its children's.
    for b in 1..model.bodies.len() {
        let Some(p) = model.bodies[b].parent else {
            continue;
        };
        names[b] = if children[p] > 1 {
            Some(body_name(model, b))
        } else {
            names[p].clone()
        };
    }
    names
}
