//! Joint inequalities `q_a ≤ q_b` that a hand keeps but MJCF cannot state, such as the Shadow
//! hand's J1 ≤ J2 (its distal joint never flexes further than the middle one).
//!
//! Read from a `<custom><text name="joint_inequalities" data="A <= B; C <= D"/>` note in the
//! file; without the note, every fixed tendon that couples exactly two joints named `…J1` and
//! `…J2` with the same prefix (the Shadow hand's J0 tendons, MuJoCo Menagerie included) gives
//! `…J1 ≤ …J2`.

use super::model::HandModel;

/// The note's name.
pub const NOTE: &str = "joint_inequalities";

/// Parses the note's text, `A <= B` pairs separated by `;`, into joint index pairs.
pub fn parse(model: &HandModel, text: &str) -> Result<Vec<(usize, usize)>, String> {
    let mut pairs = Vec::new();
    for item in text.split(';').map(str::trim).filter(|s| !s.is_empty()) {
        let (a, b) = item
            .split_once("<=")
            .ok_or_else(|| format!("`{item}`: write each inequality as `JOINT_A <= JOINT_B`"))?;
        let joint = |name: &str| {
            let name = name.trim();
            model
                .joint(name)
                .ok_or_else(|| format!("`{item}`: unknown joint `{name}`"))
        };
        pairs.push((joint(a)?, joint(b)?));
    }
    Ok(pairs)
}

/// The Shadow-hand rule: `…J1 ≤ …J2` for every fixed tendon coupling exactly those two joints.
pub fn from_couplings(model: &HandModel) -> Vec<(usize, usize)> {
    model
        .tendons
        .iter()
        .filter_map(|t| {
            let [(a, _), (b, _)] = t.coefficients.as_slice() else {
                return None;
            };
            let name = |j: usize| model.joints[j].name.as_deref().unwrap_or("");
            let (na, nb) = (name(*a), name(*b));
            let pair = |j1: &str, j2: &str| {
                let p1 = j1.strip_suffix("J1")?;
                (j2.strip_suffix("J2")? == p1).then_some(())
            };
            if pair(na, nb).is_some() {
                Some((*a, *b))
            } else if pair(nb, na).is_some() {
                Some((*b, *a))
            } else {
                None
            }
        })
        .collect()
}
