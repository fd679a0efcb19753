//! The paper's figures as SVG bar charts in its layout (bars grouped by force direction, one
//! series per pose or twist angle) and a README with every table, the paper's numbers beside
//! ours, the findings the paper explains checked on our models, and the differences.

use super::{axis_labels, AbstractModel, AxisForces, HandExperiments, PaperHand};
use crate::report::{bar_chart_svg, BarSeries, ChartTitles};

/// Table I of the paper: Q for (a) support and (b) push down, poses A–D then the abstract
/// contact model.
pub fn paper_table_one(hand: PaperHand) -> ([f64; 5], [f64; 5]) {
    match hand {
        PaperHand::Human => (
            [0.542, 0.544, 0.556, 0.012, 2.23],
            [1.618, 2.698, 3.257, 0.275, 2.23],
        ),
        PaperHand::Shadow => (
            [1.656, 1.656, 1.656, 2.387, 1.987],
            [1.656, 1.656, 1.656, 2.289, 1.987],
        ),
    }
}

/// The active tendons at the +x optimum the paper reports for the Shadow hand's thumb twist
/// (0°, 45°, 90°): "5 tendons activated at 45 degrees and 3 activated at 90 degrees and 2
/// activated at 0 degrees".
pub const PAPER_SHADOW_TWIST_TENDONS: [(f64, usize); 3] = [(0.0, 2), (45.0, 5), (90.0, 3)];

const POSE_COLOURS: [&str; 4] = ["#3b6ea8", "#d9893b", "#5a9e4b", "#b0413e"];
const ABSTRACT_COLOURS: [&str; 2] = ["#7f7f7f", "#c2c2c2"];
const TWIST_COLOURS: [&str; 7] = [
    "#08306b", "#2171b5", "#4292c6", "#6baed6", "#9ecae1", "#c6dbef", "#e3eef9",
];

fn figure_numbers(hand: PaperHand) -> (u32, u32) {
    match hand {
        PaperHand::Human => (3, 4),
        PaperHand::Shadow => (6, 7),
    }
}

/// The SVG file names of a hand's two figures.
pub fn figure_files(hand: PaperHand) -> (String, String) {
    let (f, t) = figure_numbers(hand);
    (format!("figure{f}.svg"), format!("figure{t}.svg"))
}

/// The extreme-force chart (Fig. 3 or 6): poses A–D and the abstract model with the paper's N
/// and with our fitted N.
pub fn forces_svg(e: &HandExperiments) -> String {
    let mut series: Vec<BarSeries> = e
        .poses
        .iter()
        .zip(POSE_COLOURS)
        .map(|(p, colour)| BarSeries {
            name: format!("pose {}", p.spec.key),
            colour: colour.into(),
            values: p
                .outcome
                .as_ref()
                .map(|f| f.forces.to_vec())
                .unwrap_or_else(|_| vec![None; 6]),
        })
        .collect();
    for (m, colour) in [Some(&e.abstract_paper), e.abstract_fitted.as_ref()]
        .into_iter()
        .flatten()
        .zip(ABSTRACT_COLOURS)
    {
        series.push(BarSeries {
            name: format!("abstract N = {:.2}", m.normal_force),
            colour: colour.into(),
            values: m.forces.to_vec(),
        });
    }
    series.retain(|s| s.values.iter().any(Option::is_some));
    let (f, _) = figure_numbers(e.hand);
    let title = format!(
        "Fig. {f}: extreme forces of the {} hand's fitted poses, μ = 0.8\nthe bottle's frame: y up along the bottle, z toward the hand, x away from the thumb",
        e.hand.name()
    );
    forces_chart(&title, &series)
}

/// The thumb-twist chart (Fig. 4 or 7): one series per twist angle.
pub fn twist_svg(e: &HandExperiments) -> String {
    let series: Vec<BarSeries> = e
        .twist
        .iter()
        .zip(TWIST_COLOURS)
        .map(|(s, colour)| BarSeries {
            name: format!("{}°", s.degrees),
            colour: colour.into(),
            values: s
                .outcome
                .as_ref()
                .map(|t| t.forces.to_vec())
                .unwrap_or_else(|_| vec![None; 6]),
        })
        .filter(|s| s.values.iter().any(Option::is_some))
        .collect();
    let (_, t) = figure_numbers(e.hand);
    let title = format!(
        "Fig. {t}: the {} hand's pose {}, thumb twisted 0-90°\nextreme forces in the bottle's frame, μ = 0.8",
        e.hand.name(),
        e.twist_pose
    );
    forces_chart(&title, &series)
}

/// A chart of extreme forces along the bottle's six axis directions.
fn forces_chart(title: &str, series: &[BarSeries]) -> String {
    bar_chart_svg(
        ChartTitles {
            title,
            x_axis: "direction of the force on the object",
            y_axis: "force (N)",
        },
        &axis_labels(),
        series,
    )
}

fn cell(v: Option<f64>) -> String {
    // An LP optimum of 0 can come out as −1e-15: printed as 0.
    v.map_or("–".into(), |x| {
        format!("{:.3}", if x.abs() < 5e-4 { 0.0 } else { x })
    })
}

fn forces_row(name: &str, f: &AxisForces) -> String {
    let cells: Vec<String> = f.iter().map(|v| cell(*v)).collect();
    format!("| {name} | {} |\n", cells.join(" | "))
}

/// A finding of the paper checked on our models.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// What the paper says.
    pub claim: &'static str,
    /// Whether it holds on our models (`None`: the poses it needs could not be fitted).
    pub holds: Option<bool>,
    /// The numbers it rests on.
    pub detail: String,
}

impl Finding {
    /// "holds", "contradicted" or "not computable".
    pub fn verdict(&self) -> &'static str {
        match self.holds {
            Some(true) => "holds",
            Some(false) => "contradicted",
            None => "not computable",
        }
    }
}

/// The forces of the fitted poses among `keys`, with their keys; `None` when none is fitted.
fn forces_of<'a>(
    e: &'a HandExperiments,
    keys: &[&str],
) -> Option<Vec<(&'static str, &'a AxisForces)>> {
    let fitted: Vec<_> = e
        .poses
        .iter()
        .filter(|p| keys.contains(&p.spec.key))
        .filter_map(|p| p.outcome.as_ref().ok().map(|f| (p.spec.key, &f.forces)))
        .collect();
    (!fitted.is_empty()).then_some(fitted)
}

/// "on A, B (C not fitted)": the poses a finding was checked on.
fn checked_on(e: &HandExperiments, keys: &[&str]) -> String {
    let (fitted, missing): (Vec<_>, Vec<_>) = e
        .poses
        .iter()
        .filter(|p| keys.contains(&p.spec.key))
        .partition(|p| p.outcome.is_ok());
    let names =
        |v: &[&super::PoseResult]| v.iter().map(|p| p.spec.key).collect::<Vec<_>>().join(", ");
    if missing.is_empty() {
        format!("on {}", names(&fitted))
    } else {
        format!("on {} ({} not fitted)", names(&fitted), names(&missing))
    }
}

fn support_of(e: &HandExperiments) -> Option<Vec<f64>> {
    e.poses
        .iter()
        .map(|p| p.outcome.as_ref().ok().map(|f| f.support.unwrap_or(0.0)))
        .collect()
}

fn value(f: &AxisForces, d: usize) -> f64 {
    f[d].unwrap_or(0.0)
}

/// Relative difference `|a − b| / max(a, b)` (0 when both are 0).
fn relative(a: f64, b: f64) -> f64 {
    let m = a.abs().max(b.abs());
    if m == 0.0 {
        0.0
    } else {
        (a - b).abs() / m
    }
}

/// The paper's findings on its poses, checked on ours (`human`, `shadow`): a pair ±y or ±z is
/// "nearly equal" within 10 %; poses are "close" when their Q for task (a) lies within 10 % and
/// each force within 25 % of the largest; a direction is "strongly" weaker below half of its
/// opposite.
pub fn findings(human: &HandExperiments, shadow: &HandExperiments) -> Vec<Finding> {
    let mut out = Vec::new();
    let abc = ["A", "B", "C"];
    out.push(match forces_of(shadow, &abc) {
        Some(f) => {
            let pairs: Vec<String> = f
                .iter()
                .map(|(k, p)| format!("{k}: ±y {:.0} %, ±z {:.0} %", 100.0 * relative(value(p, 2), value(p, 3)), 100.0 * relative(value(p, 4), value(p, 5))))
                .collect();
            let worst = f
                .iter()
                .flat_map(|(_, p)| [relative(value(p, 2), value(p, 3)), relative(value(p, 4), value(p, 5))])
                .fold(0.0, f64::max);
            Finding {
                claim: "Shadow hand, poses A–C: the ±y and the ±z extreme forces are nearly equal (equal antagonistic tendons)",
                holds: Some(worst <= 0.10),
                detail: format!("{}: relative differences {}", checked_on(shadow, &abc), pairs.join("; ")),
            }
        }
        None => Finding {
            claim: "Shadow hand, poses A–C: the ±y and the ±z extreme forces are nearly equal (equal antagonistic tendons)",
            holds: None,
            detail: "no pose of A–C could be fitted".into(),
        },
    });
    let shadow_q: Vec<f64> = shadow
        .poses
        .iter()
        .filter(|p| abc.contains(&p.spec.key))
        .filter_map(|p| p.outcome.as_ref().ok().map(|f| f.support.unwrap_or(0.0)))
        .collect();
    let spread = |v: &[f64]| {
        relative(
            v.iter().cloned().fold(f64::MIN, f64::max),
            v.iter().cloned().fold(f64::MAX, f64::min),
        )
    };
    out.push(match forces_of(shadow, &abc) {
        Some(f) if f.len() >= 2 => {
            let q_spread = spread(&shadow_q);
            let force_spread = (0..6)
                .map(|d| spread(&f.iter().map(|(_, p)| value(p, d)).collect::<Vec<_>>()))
                .fold(0.0, f64::max);
            Finding {
                claim: "Shadow hand: poses A–C are close to each other",
                holds: Some(q_spread <= 0.10 && force_spread <= 0.25),
                detail: format!(
                    "{}: Q (a) spread {:.1} %, largest force spread over a direction {:.1} %",
                    checked_on(shadow, &abc),
                    q_spread * 100.0,
                    force_spread * 100.0
                ),
            }
        }
        _ => Finding {
            claim: "Shadow hand: poses A–C are close to each other",
            holds: None,
            detail: "fewer than two of A–C could be fitted".into(),
        },
    });
    out.push(match forces_of(human, &abc) {
        Some(f) => {
            // F(+y)/F(−y) per pose; `None` when the pose has no force along either.
            let ratios: Vec<Option<f64>> = f
                .iter()
                .map(|(_, p)| (value(p, 3) > 0.0).then(|| value(p, 2) / value(p, 3)))
                .collect();
            Finding {
                claim:
                    "human hand, poses A–C: strongly asymmetric along ±y (+y much weaker than −y)",
                holds: Some(ratios.iter().all(|r| r.is_some_and(|r| r < 0.5))),
                detail: format!(
                    "{}: F(+y)/F(−y) {}",
                    checked_on(human, &abc),
                    ratios
                        .iter()
                        .map(|r| r.map_or("no force along −y".into(), |r| format!("{r:.2}")))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }
        }
        None => Finding {
            claim: "human hand, poses A–C: strongly asymmetric along ±y (+y much weaker than −y)",
            holds: None,
            detail: "no pose of A–C could be fitted".into(),
        },
    });
    let extreme = |e: &HandExperiments, worst: bool, claim: &'static str| match support_of(e) {
        Some(q) if q.len() == 4 => {
            let d = q[3];
            let others = &q[..3];
            let holds = if worst {
                others.iter().all(|x| d < *x)
            } else {
                others.iter().all(|x| d > *x)
            };
            Finding {
                claim,
                holds: Some(holds),
                detail: format!(
                    "Q (a) of A–D: {}",
                    q.iter()
                        .map(|x| format!("{x:.3}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }
        }
        _ => Finding {
            claim,
            holds: None,
            detail: "poses A–D could not all be fitted".into(),
        },
    };
    out.push(extreme(
        human,
        true,
        "human hand: pose D, limited by its ab/adductors, has the worst Q for task (a)",
    ));
    out.push(extreme(
        shadow,
        false,
        "Shadow hand: pose D has the best Q for task (a)",
    ));
    out
}

fn abstract_row(label: &str, m: &AbstractModel) -> String {
    forces_row(&format!("{label} (N = {:.2} N)", m.normal_force), &m.forces)
}

/// The README of the report.
pub fn readme(results: &[HandExperiments], figure9: &super::synthesis::SynthesisFigure) -> String {
    let mut md = String::from(
        "# Fu & Pollard (IROS 2006) regenerated\n\n\
         Written by `tendongrasp paper`; do not edit by hand (regenerate it). The paper's own numbers \
         are printed beside ours wherever the paper prints them (its Figures 3, 4, 6 and 7 are bar \
         charts without printed values).\n\n\
         **Setting.** The bundled bottle (`objects/bottle.obj`, 65 mm across) in the paper's frame: \
         y up along the bottle, z toward the hand, x away from the thumb. Contact **a** (the thumb; \
         the index finger in pose D) at (−32.5 mm, y_c, 0) pushing along +x, contact **b** at \
         (+32.5 mm, y_c, 0) pushing along −x, y_c = 98.3 mm the height of the centre of mass: two \
         point contacts across the diameter. μ = 0.8, an 8-sided friction pyramid, torques about \
         the centre of mass. The human hand is `hands/human_hand.xml`; the Shadow hand is \
         `hands/shadow_hand.xml` with the paper's model of it: each finger's distal joint J1 rigid \
         (`metric.passive.rigid`), held at a small angle by the fit. Every pose is fitted by the \
         library's inverse kinematics from its pad assignment and written here as a grasp file \
         (`*_pose_*.json`; `tendongrasp score --grasp FILE` re-scores it). The contacts are placed \
         exactly on the targets, on the pads' bodies, as the paper aligned its captured poses to the \
         axes.\n\n\
         Tasks: (a) support 10 N along +y, (b) push 10 N along −y, each with 1 N disturbances along \
         the other axis directions (`tasks/support.toml`, `tasks/push_down.toml`).\n\n",
    );
    for e in results {
        let (forces_file, twist_file) = figure_files(e.hand);
        let (f, t) = figure_numbers(e.hand);
        md += &format!("## The {} hand\n\n### Poses\n\n", e.hand.name());
        md += "| pose | contacts (b, a) | pad error (mm) | normal error (°) | other bodies within 1 mm of the bottle | grasp file |\n|---|---|---|---|---|---|\n";
        for p in &e.poses {
            match &p.outcome {
                Ok(forces) => {
                    let fit = forces.fit;
                    md += &format!(
                        "| {} | {} ({}, {}) | {:.3} | {:.1} | {} | [{}]({}) |\n",
                        p.spec.key,
                        p.spec.description,
                        p.spec.pads[0],
                        p.spec.pads[1],
                        fit.0 * 1e3,
                        fit.1.to_degrees(),
                        if forces.touching.is_empty() {
                            "none".to_string()
                        } else {
                            forces.touching.join(", ")
                        },
                        super::poses::grasp_name(e.hand, p.spec.key).display(),
                        super::poses::grasp_name(e.hand, p.spec.key).display(),
                    )
                }
                Err(reason) => {
                    md += &format!(
                        "| {} | {} ({}, {}) | – | – | – | not fitted: {} |\n",
                        p.spec.key, p.spec.description, p.spec.pads[0], p.spec.pads[1], reason
                    )
                }
            }
        }
        md += &format!(
            "\n### Figure {f}: extreme forces (N)\n\n![Figure {f}]({forces_file})\n\nPoses that could not be fitted are left out of the chart.\n\n| | +x | −x | +y | −y | +z | −z |\n|---|---|---|---|---|---|---|\n"
        );
        for p in &e.poses {
            let forces = p.outcome.as_ref().map(|f| f.forces).unwrap_or([None; 6]);
            md += &forces_row(&format!("pose {}", p.spec.key), &forces);
        }
        md += &abstract_row("abstract, the paper's N", &e.abstract_paper);
        match &e.abstract_fitted {
            Some(m) => md += &abstract_row("abstract, N fitted to our poses", m),
            None => md +=
                "| abstract, N fitted to our poses | no pose with six bounded forces | | | | | |\n",
        }
        md += &format!(
            "\nThe abstract model's forces are N, N, 2μN, 2μN, 2μN, 2μN. The paper fitted N = {:.2} N to its \
             poses by least squares; the same fit to ours gives {}.\n",
            e.hand.paper_normal_force(),
            e.abstract_fitted
                .as_ref()
                .map_or("nothing (no pose fitted)".into(), |m| format!("N = {:.2} N", m.normal_force))
        );
        md += &format!(
            "\n### Figure {t}: pose {} with the thumb twisted\n\n![Figure {t}]({twist_file})\n\n\
             The thumb's contact turns about its distal phalanx's long axis from the pad (0°) to its side (90°), so \
             that at 90° the pad faces −y; each step is fitted from the previous one. Active tendons are \
             the hand's actuators with activation above 1e-6 at the optimum, in brackets the thumb's.\n\n\
             | twist | +x | −x | +y | −y | +z | −z | active tendons at +x, −x, +y, −y, +z, −z |\n|---|---|---|---|---|---|---|---|\n",
            e.twist_pose
        );
        for s in &e.twist {
            match &s.outcome {
                Ok(t) => {
                    let cells: Vec<String> = t.forces.iter().map(|v| cell(*v)).collect();
                    let counts: Vec<String> = t
                        .active
                        .iter()
                        .zip(&t.thumb_active)
                        .map(|(a, th)| format!("{a} ({th})"))
                        .collect();
                    md += &format!(
                        "| {}° | {} | {} |\n",
                        s.degrees,
                        cells.join(" | "),
                        counts.join(", ")
                    );
                }
                Err(reason) => {
                    md += &format!("| {}° | not fitted: {reason} | | | | | | |\n", s.degrees)
                }
            }
        }
        if e.hand == PaperHand::Shadow {
            md += "\nThe paper's active tendons at the +x optimum: ";
            md += &PAPER_SHADOW_TWIST_TENDONS
                .iter()
                .map(|(d, n)| format!("{n} at {d}°"))
                .collect::<Vec<_>>()
                .join(", ");
            md += ".\n";
        }
        md += "\n";
    }
    md += "## Table I: Q for tasks (a) and (b)\n\n| | pose A | pose B | pose C | pose D | abstract |\n|---|---|---|---|---|---|\n";
    for e in results {
        let (paper_a, paper_b) = paper_table_one(e.hand);
        for (task, paper, pick, abs) in [
            ("a", paper_a, 0usize, e.abstract_paper.support),
            ("b", paper_b, 1usize, e.abstract_paper.push_down),
        ] {
            let ours: Vec<String> = e
                .poses
                .iter()
                .map(|p| match &p.outcome {
                    Ok(f) => cell(if pick == 0 { f.support } else { f.push_down }),
                    Err(_) => "not fitted".into(),
                })
                .chain(std::iter::once(cell(abs)))
                .collect();
            md += &format!(
                "| {} ({task}), ours | {} |\n",
                e.hand.name(),
                ours.join(" | ")
            );
            let limits: Vec<String> = e
                .poses
                .iter()
                .map(|p| match &p.outcome {
                    Ok(f) => cell(f.with_joint_limits[pick]),
                    Err(_) => "not fitted".into(),
                })
                .collect();
            md += &format!(
                "| {} ({task}), ours with joint-limit reactions | {} | |\n",
                e.hand.name(),
                limits.join(" | ")
            );
            let theirs: Vec<String> = paper.iter().map(|x| x.to_string()).collect();
            md += &format!(
                "| {} ({task}), paper | {} |\n",
                e.hand.name(),
                theirs.join(" | ")
            );
        }
    }
    if let [human, shadow] = results {
        md += "\n## The paper's findings on our models\n\n| finding | on our models | numbers |\n|---|---|---|\n";
        for f in findings(human, shadow) {
            md += &format!("| {} | {} | {} |\n", f.claim, f.verdict(), f.detail);
        }
    }
    md += &format!(
        "\n## Figure 9: multi-contact grasps of the spray bottle\n\n\
         The Shadow hand on `objects/spray_bottle.obj`, found by the synthesis library (`synth`'s search) \
         for task (a) with {} candidates per search and seed {}, keeping its 100 best: the best \
         `power` grasp (the palm on the bottle, the fingers closed on it) whose thumb phalanges \
         touch nothing, and the best `thumb+4` grasps with the palm facing up (+y) and down. The \
         paper's three grasps had Q = 1.55 (no thumb), 24.3 (palm up) and 13.2 (palm down). The \
         thumb's base (`rh_thbase`, a 26 mm sphere about the THJ5 axis standing 10.6 mm out of \
         the palm's face) lies beside the palm where the bottle rests and touches it in every \
         power grasp found; it counts as palm (the thenar eminence): a normal force on the sphere \
         passes through the THJ5 axis and loads no thumb joint.\n\n\
         | grasp | type | Q (a) | palm normal (bottle frame) | pads in contact | grasp file |\n|---|---|---|---|---|---|\n",
        super::synthesis::SYNTHESIS_BUDGET,
        super::synthesis::SYNTHESIS_SEED
    );
    let labels = ["without the thumb", "thumb, palm up", "thumb, palm down"];
    for ((g, file), label) in figure9
        .grasps
        .iter()
        .zip(super::synthesis::SYNTHESIS_FILES)
        .zip(labels)
    {
        match g {
            Ok(g) => {
                md += &format!(
                    "| {} | {} | {:.3} | [{:.2}, {:.2}, {:.2}] | {} | [{file}]({file}) |\n",
                    g.label,
                    g.grasp_type,
                    g.quality,
                    g.palm_normal.x,
                    g.palm_normal.y,
                    g.palm_normal.z,
                    g.pads.join(", ")
                )
            }
            Err(reason) => md += &format!("| {label} | – | – | – | – | not found: {reason} |\n"),
        }
    }
    md += "\n| finding | on our models | numbers |\n|---|---|---|\n";
    for f in figure9.findings() {
        md += &format!("| {} | {} | {} |\n", f.claim, f.verdict(), f.detail);
    }
    md += DISCUSSION;
    md
}

const DISCUSSION: &str = "
## Where and why ours differ

- **The abstract column** is a closed form (2μN/10 N for both tasks, limited by the ±y wrench) and \
  agrees with the paper to its printed digits: 2.23 for N = 13.94 N, 1.987 for N = 12.42 N.
- **The hands are not the paper's.** Its exact hand data and captured poses are not published. Our \
  human hand takes the thumb from Valero-Cuevas et al. (2003), the index finger from Valero-Cuevas et \
  al. (1998) and the middle finger from MyoHand-derived estimates, each extensor mechanism reduced to \
  effective moment arms; its palm layout is the Shadow hand's. Our Shadow hand is actuated at the URDF \
  effort limits (2 N·m on each finger joint, 5/3/2/2/1 N·m on the thumb), not the paper's torque table, \
  so its forces are about three times the paper's (its fitted N is 35 N against 12.42 N). The poses \
  are fitted by our inverse kinematics, not captured: the finger postures differ, and so do all the \
  moment arms from contact to joint.
- **The human thumb cannot press its pad along its normal** with the tabulated key-pinch moment arms \
  of Valero-Cuevas et al. (2003) in their orthogonal, intersecting 5-axis description: a pad force \
  needs CMC, MP and IP flexion torques in the ratio of their distances to the contact (about \
  95 : 54 : 17 mm at the key posture) and none at the ab/adduction joints, and no combination of the \
  eight muscles gives it: every MP flexor but FPL flexes the CMC more than 1.75 times as much (FPB \
  2.5, ADD 6.5), FPL flexes the IP too much, and the muscles that would take the excess away (APL, \
  EPB, EPL) abduct the CMC or extend the MP. Relieving any one of the CMC flexion, CMC abduction, MP \
  flexion or IP equilibria lets the pad push 12–27 N (`tests/bundled_hands.rs`); the source itself \
  reports that this description under-predicts thumbtip forces about 4-fold. Orienting the thumb's \
  axes as MyoHand's (oblique, 30° between the CMC and MP flexion axes) or halving the extensor hood's \
  shares does not remove the block. So every human pose with the thumb on contact **a** has no force \
  along +x, none along ±y and ±z (both contacts must squeeze for friction), and Q = 0 for both tasks: \
  the human rows of Table I for poses A–C cannot reproduce the paper's 0.54–3.26.
- **Where the human thumb is held: its stops.** Fitted to the bottle, the thumb ends on the upper \
  limits of its CMC abduction, MP abduction and MP flexion in poses A–C: the fit turns the thumb's pad \
  towards the finger's as far as the ranges allow. With orthogonal axes the thumb has no conjunct \
  pronation, and in the opposition posture published by Valero-Cuevas et al. (2003) (CMC 24° flexion \
  and 19° abduction, MP 24° and 6°, IP 51°) its pad cannot face the index or middle finger's pads \
  across the bottle: fits from that posture, with the CMC locked or free, end at least 10 mm from \
  their targets. With the opt-in joint-limit reactions (`metric.passive.joint_limits`: a joint \
  resting on a limit of its range gets a one-sided reaction, as a ligament or bony stop would give), \
  poses A–C have Q > 0 for both tasks (the rows \"with joint-limit reactions\" of Table I): the stops \
  carry the thumb's ab/adduction torques that no muscle combination balances. The paper's model had \
  no such reactions, so those rows are not its numbers; they show where the block is.
- **Pose D** (the index finger's middle phalanx and the middle finger's distal phalanx facing each \
  other across the 65 mm bottle) needs a spread our hands do not have (±15° and ±20° of MCP \
  ab/adduction, knuckles 22 mm apart): the best fit ends millimetres and tens of degrees from its \
  targets, so neither hand has a pose D. **Shadow pose C** (thumb tip and the index's proximal pad) \
  ends 1.3 mm and 30° from its targets, pressing the bottle 0.13 mm, and is not kept either.
- **The Shadow hand's symmetry.** Equal antagonists make each joint's torque range symmetric, but a \
  force along ±z (or ±y) is tangential at both contacts and needs a squeeze for friction that is the \
  same for both signs: its joint torques add to those of the force one way and subtract the other, so \
  the extremes are equal only where the squeeze loads joints the tangential force does not. In our \
  fitted poses it does load them (±z differ by 36 % in pose A), so the paper's near-equality is \
  contradicted here; the thumb twist does reproduce its +x maximum at 45°.
";
