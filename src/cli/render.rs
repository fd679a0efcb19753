//! `tendongrasp render --grasp G.json --out grasp.png [--view iso|front|side|top|all]
//! [--size 800x600] [--forces]`, and the pictures of `synth --render DIR`.

use super::score::{grasp_task, GraspInput, LoadedGrasp};
use anyhow::Context;
use clap::Args;
use std::path::{Path, PathBuf};
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::grasp::{score, MetricSettings, Scene, World};
use tendongrasp::report::{
    contact_sheet, grasp_picture, png_bytes, rasterise, svg_document, ContactForces, Picture,
    PosedGrasp, View,
};
use tendongrasp::search::SearchResult;

/// Smallest picture (pixels): room for a title, a view and its caption.
pub const MIN_SIZE: (u32, u32) = (200, 150);

/// Largest picture side (pixels).
pub const MAX_SIDE: u32 = 4096;

/// The size of a picture of one synthesised grasp (all four views), and of a contact sheet's
/// cell.
const SYNTH_PICTURE: (u32, u32) = (800, 600);
const SHEET_CELL: (u32, u32) = (320, 280);
const SHEET_COLUMNS: usize = 5;

/// The views of `--view`.
#[derive(Debug, Clone, PartialEq)]
struct Views(Vec<View>);

/// `--view`: one view or `all`.
fn views(text: &str) -> Result<Views, String> {
    if text == "all" {
        return Ok(Views(View::ALL.to_vec()));
    }
    View::named(text)
        .map(|v| Views(vec![v]))
        .ok_or_else(|| format!("`{text}` is not a view: use iso, front, side, top or all"))
}

/// `--size WIDTHxHEIGHT` in pixels, each within [`MIN_SIZE`]..=[`MAX_SIDE`].
fn size(text: &str) -> Result<(u32, u32), String> {
    let parsed = text
        .split_once(['x', 'X'])
        .and_then(|(w, h)| Some((w.trim().parse::<u32>().ok()?, h.trim().parse::<u32>().ok()?)));
    let Some((w, h)) = parsed else {
        return Err(format!(
            "`{text}` is not WIDTHxHEIGHT in pixels, such as 800x600"
        ));
    };
    for (name, value, min) in [("width", w, MIN_SIZE.0), ("height", h, MIN_SIZE.1)] {
        if !(min..=MAX_SIDE).contains(&value) {
            return Err(format!(
                "the {name} {value} must be between {min} and {MAX_SIDE} pixels"
            ));
        }
    }
    Ok((w, h))
}

/// The two picture formats, by the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Png,
    Svg,
}

fn format_of(flag: &str, path: &Path) -> anyhow::Result<Format> {
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match extension.as_deref() {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        _ => anyhow::bail!(
            "{flag}: {}: name the picture .png (a bitmap) or .svg (vector graphics)",
            path.display()
        ),
    }
}

/// The bytes of a picture in a format.
fn encode(picture: &Picture, format: Format) -> Vec<u8> {
    match format {
        Format::Png => png_bytes(&rasterise(picture)),
        Format::Svg => svg_document(picture).into_bytes(),
    }
}

/// A file's name without its folder and extension, for titles.
pub fn stem(path: &Path) -> String {
    path.file_stem().map_or_else(
        || path.display().to_string(),
        |s| s.to_string_lossy().to_string(),
    )
}

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("grasps").required(true).args(["grasp"])))]
pub struct RenderArgs {
    #[command(flatten)]
    input: GraspInput,
    /// The picture: PNG, or SVG when the name ends in .svg.
    #[arg(long)]
    out: PathBuf,
    /// The view: iso, front, side, top, or all (a 2×2 sheet of the four).
    #[arg(long, default_value = "iso", value_parser = views)]
    view: Views,
    /// The picture's size in pixels, WIDTHxHEIGHT.
    #[arg(long, default_value = "800x600", value_parser = size)]
    size: (u32, u32),
    /// Draw the contact forces at the task's limiting wrench as arrows, with the friction
    /// cones' outlines.
    #[arg(long)]
    forces: bool,
    /// The task for --forces: a TOML file or a preset (support, push_down, axes, sphere);
    /// default: the grasp file's `task`.
    #[arg(long, requires = "forces")]
    task: Option<String>,
    /// Overwrite --out if it exists.
    #[arg(long)]
    force: bool,
}

pub fn run(args: RenderArgs) -> anyhow::Result<()> {
    let format = format_of("--out", &args.out)?;
    let path = args.input.path()?;
    let mut inputs: Vec<(&str, &Path)> = vec![("--grasp", path)];
    if let Some(task) = args.task.as_deref().map(Path::new).filter(|t| t.is_file()) {
        inputs.push(("--task", task));
    }
    check_output(&args.out, &inputs, args.force)?;
    let LoadedGrasp {
        grasp,
        scene,
        contacts,
        settings,
    } = args.input.load()?;
    let mut title = format!(
        "{}: {} on {}",
        path.display(),
        stem(&scene.world.hand_path),
        stem(&scene.world.object_path)
    );
    let mut posed = PosedGrasp::new(&scene, &contacts);
    if args.forces {
        let task = grasp_task(args.task.as_deref(), &grasp, path)?;
        if contacts.is_empty() {
            eprintln!(
                "warning: {}: the hand does not touch the object (no contacts within --tolerance): no forces to draw",
                path.display()
            );
        } else {
            let scored = score(&scene, contacts, &settings, &task)
                .with_context(|| path.display().to_string())?;
            match scored.quality.quality {
                Some(q) => title += &format!(" · Q = {q:.4}"),
                None => title += " · Q undefined",
            }
            match ContactForces::limiting(&scored.quality, settings.friction) {
                Some(forces) => posed = posed.with_forces(forces),
                None => eprintln!(
                    "warning: {}: no task wrench limits Q (none has an optimum): no forces to draw",
                    path.display()
                ),
            }
        }
    }
    let picture = grasp_picture(
        &posed,
        &args.view.0,
        args.size.0,
        args.size.1,
        args.forces,
        &title,
    );
    write_atomic(&args.out, &encode(&picture, format))?;
    eprintln!("wrote {}", args.out.display());
    Ok(())
}

/// The files `synth --render DIR` writes for at most `top` grasps: `DIR/grasp-RR.png` for
/// ranks 1..=top (two digits or more) and the contact sheet `DIR/top.png`.
pub fn synthesis_picture_paths(dir: &Path, top: usize) -> Vec<PathBuf> {
    let digits = top.to_string().len().max(2);
    (1..=top)
        .map(|rank| dir.join(format!("grasp-{rank:0digits$}.png")))
        .chain([dir.join("top.png")])
        .collect()
}

/// Checks before a search that `synth --render DIR` may write its pictures: `DIR` is a folder
/// or can be made one, and none of its pictures is an input or (without `force`) exists.
pub fn check_synthesis_pictures(
    dir: &Path,
    top: usize,
    inputs: &[(&str, &Path)],
    force: bool,
) -> anyhow::Result<()> {
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!("--render: {} is not a folder", dir.display());
    }
    for path in synthesis_picture_paths(dir, top) {
        check_output(&path, inputs, force).context("--render")?;
    }
    Ok(())
}

/// Writes the pictures of a search's grasps into `dir` (made if missing): each grasp in its
/// four views with its contacts and the contact forces of its limiting task wrench
/// (`grasp-RR.png`), and a contact sheet of all of them from the `iso` view with each
/// one's rank, Q and type (`top.png`). Returns the files written.
pub fn write_synthesis_pictures(
    dir: &Path,
    result: &SearchResult,
    world: &std::sync::Arc<World>,
    metric: &MetricSettings,
    title: &str,
    top: usize,
) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("--render: cannot make the folder {}", dir.display()))?;
    let paths = synthesis_picture_paths(dir, top);
    let mut sheet = Vec::new();
    let mut written = Vec::new();
    for (k, found) in result.grasps.iter().enumerate() {
        let e = &found.evaluation;
        let mut scene = Scene::new(std::sync::Arc::clone(world));
        scene.set_pose(e.base_pose, &e.qpos);
        let mut posed = PosedGrasp::new(&scene, &e.contacts);
        let q = e.valid_quality().unwrap_or(0.0);
        if let Some(forces) = e
            .quality
            .as_ref()
            .and_then(|quality| ContactForces::limiting(quality, metric.friction))
        {
            posed = posed.with_forces(forces);
        }
        let kind = &result.types[found.grasp_type].name;
        let picture = grasp_picture(
            &posed,
            &View::ALL,
            SYNTH_PICTURE.0,
            SYNTH_PICTURE.1,
            true,
            &format!("#{} of {title} · {kind} · Q = {q:.4}", k + 1),
        );
        write_atomic(&paths[k], &encode(&picture, Format::Png))?;
        written.push(paths[k].clone());
        sheet.push((posed, format!("#{}  Q {q:.4}  {kind}", k + 1)));
    }
    let picture = contact_sheet(
        &sheet,
        View::Iso,
        SHEET_CELL,
        SHEET_COLUMNS,
        &format!("top {} of {title}", sheet.len()),
    );
    let top_path = &paths[paths.len() - 1];
    write_atomic(top_path, &encode(&picture, Format::Png))?;
    written.push(top_path.clone());
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_and_views_are_checked() {
        assert_eq!(size("800x600"), Ok((800, 600)));
        assert_eq!(size("1024X768"), Ok((1024, 768)));
        for bad in ["800", "800x", "x600", "-1x5", "800x600x2", "wide"] {
            let e = size(bad).unwrap_err();
            assert!(e.contains("WIDTHxHEIGHT"), "{bad}: {e}");
        }
        assert!(size("100x600").unwrap_err().contains("width 100"));
        assert!(size("800x99999").unwrap_err().contains("height 99999"));
        assert_eq!(views("all"), Ok(Views(View::ALL.to_vec())));
        assert_eq!(views("top"), Ok(Views(vec![View::Top])));
        assert!(views("back")
            .unwrap_err()
            .contains("iso, front, side, top or all"));
    }

    #[test]
    fn formats_follow_the_extension() {
        assert_eq!(format_of("--out", Path::new("a.PNG")).unwrap(), Format::Png);
        assert_eq!(
            format_of("--out", Path::new("a/b.svg")).unwrap(),
            Format::Svg
        );
        let e = format_of("--out", Path::new("a.jpg")).unwrap_err();
        assert!(e.to_string().contains(".png"), "{e}");
    }

    #[test]
    fn synthesis_pictures_are_numbered_by_rank() {
        let paths = synthesis_picture_paths(Path::new("d"), 3);
        let names: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        assert_eq!(
            names,
            [
                "d/grasp-01.png",
                "d/grasp-02.png",
                "d/grasp-03.png",
                "d/top.png"
            ]
        );
        assert_eq!(
            synthesis_picture_paths(Path::new("d"), 100)[0],
            Path::new("d/grasp-001.png")
        );
    }
}
