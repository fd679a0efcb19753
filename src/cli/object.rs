//! `tendongrasp object info|sample`.

use super::doing::doing;
use super::{flags, scale_warning, ScaleSetting};
use clap::{Args, Subcommand};
use serde_json::json;
use std::io::Write;
use std::path::{Path, PathBuf};
use tendongrasp::numbers::Quantity;
use tendongrasp::object::{
    load_mesh, repair, sample_even, sample_surface, MassProperties, RepairReport, TriangleMesh,
};

/// Largest accepted `--count` (the points are held in memory, 56 bytes each, and printed).
pub const MAX_SAMPLES: usize = 1_000_000;

/// Largest accepted `--count` with `--even`: farthest-point selection compares every chosen
/// point with a pool of 20 · count, `20 · count²` distances (5·10⁸ at the limit, about a second).
pub const MAX_EVEN_SAMPLES: usize = 5_000;

#[derive(Debug, Subcommand)]
pub enum ObjectCommand {
    /// Mesh statistics: size, watertightness, area, volume, centre of mass, repairs made.
    Info(InfoArgs),
    /// Points and normals sampled on the surface.
    Sample(SampleArgs),
}

#[derive(Debug, Args)]
pub struct InfoArgs {
    /// The mesh (.obj, .stl or .ply).
    file: PathBuf,
    /// Multiplies every coordinate (0.001 for a file in millimetres).
    #[arg(long, default_value_t = 1.0)]
    scale: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
pub struct SampleArgs {
    /// The mesh (.obj, .stl or .ply).
    file: PathBuf,
    /// Number of points.
    #[arg(long)]
    count: usize,
    /// Seed of the random draw (the same seed gives the same points).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Even coverage (farthest-point selection) instead of independent area-weighted points.
    #[arg(long)]
    even: bool,
    /// Multiplies every coordinate (0.001 for a file in millimetres).
    #[arg(long, default_value_t = 1.0)]
    scale: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

pub fn run(command: ObjectCommand) -> anyhow::Result<()> {
    match command {
        ObjectCommand::Info(args) => info(args),
        ObjectCommand::Sample(args) => sample(args),
    }
}

/// Loads and repairs, printing the loader's warnings on stderr.
fn load(path: &Path, scale: f64) -> anyhow::Result<(TriangleMesh, RepairReport)> {
    let scale = flags::positive("--scale", scale, Quantity::Factor)?;
    let _doing = doing(format!("loading the mesh {}", path.display()));
    let loaded = load_mesh(path, scale)?;
    for w in &loaded.warnings {
        eprintln!(
            "warning: {}",
            scale_warning(w, scale, ScaleSetting::Flag("--scale"))
        );
    }
    let (mesh, report) = repair(&loaded.mesh);
    if !report.watertight() {
        eprintln!(
            "warning: {}: the mesh is not watertight ({} open, {} non-manifold edges): closest points and sampling work, volume and inside tests do not",
            path.display(),
            report.open_edges,
            report.non_manifold_edges
        );
    }
    Ok((mesh, report))
}

fn info(args: InfoArgs) -> anyhow::Result<()> {
    let (mesh, report) = load(&args.file, args.scale)?;
    let _doing = doing(format!("measuring {}", args.file.display()));
    let mass = MassProperties::with_density(&mesh, &report, 1000.0).ok();
    let [lo, hi] = mesh.bounds();
    let value = json!({
        "vertices": mesh.vertices.len(),
        "triangles": mesh.triangles.len(),
        "watertight": report.watertight(),
        "surface_area": mesh.surface_area(),
        "volume": mass.map(|m| m.volume),
        "center_of_mass": mass.map(|m| [m.center_of_mass.x, m.center_of_mass.y, m.center_of_mass.z]),
        "bounds": [[lo.x, lo.y, lo.z], [hi.x, hi.y, hi.z]],
        "repairs": report,
    });
    if args.json {
        println!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
    println!("{}", args.file.display());
    println!("  vertices       {}", mesh.vertices.len());
    println!("  triangles      {}", mesh.triangles.len());
    println!(
        "  bounds (m)     [{:.4}, {:.4}, {:.4}] .. [{:.4}, {:.4}, {:.4}]",
        lo.x, lo.y, lo.z, hi.x, hi.y, hi.z
    );
    println!(
        "  size (mm)      {:.1} × {:.1} × {:.1}",
        1e3 * (hi.x - lo.x),
        1e3 * (hi.y - lo.y),
        1e3 * (hi.z - lo.z)
    );
    println!(
        "  watertight     {}",
        if report.watertight() { "yes" } else { "no" }
    );
    println!("  surface area   {:.6} m²", mesh.surface_area());
    match mass {
        Some(m) => {
            let c = m.center_of_mass;
            println!(
                "  volume         {:.6e} m³ ({:.1} cm³)",
                m.volume,
                m.volume * 1e6
            );
            println!("  centre of mass [{:.5}, {:.5}, {:.5}] m", c.x, c.y, c.z);
        }
        None if report.watertight() => {
            println!("  volume         undefined (the mesh encloses no volume)")
        }
        None => println!("  volume         undefined (open mesh)"),
    }
    println!(
        "  repairs        {} vertices merged, {} unused dropped, {} degenerate and {} duplicate triangles dropped, {} triangles flipped, {} components turned outward",
        report.merged_vertices, report.unused_vertices, report.degenerate_triangles, report.duplicate_triangles, report.flipped_triangles, report.inverted_components
    );
    println!(
        "  edges          {} open, {} non-manifold; {} components",
        report.open_edges, report.non_manifold_edges, report.components
    );
    Ok(())
}

fn sample(args: SampleArgs) -> anyhow::Result<()> {
    let limit = if args.even {
        MAX_EVEN_SAMPLES
    } else {
        MAX_SAMPLES
    };
    if args.count == 0 || args.count > limit {
        anyhow::bail!(
            "--count must be between 1 and {limit}{}, got {}",
            if args.even { " with --even" } else { "" },
            args.count
        );
    }
    let (mesh, _) = load(&args.file, args.scale)?;
    let _doing = doing(format!("sampling {}", args.file.display()));
    let samples = if args.even {
        sample_even(&mesh, args.count, args.seed)
    } else {
        sample_surface(&mesh, args.count, args.seed)
    };
    // Written as they come: the output is never held in memory twice.
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    if args.json {
        write!(out, "{{\"samples\":[")?;
        for (k, s) in samples.iter().enumerate() {
            let sample = json!({ "point": [s.point.x, s.point.y, s.point.z], "normal": [s.normal.x, s.normal.y, s.normal.z], "triangle": s.triangle });
            write!(out, "{}{sample}", if k > 0 { "," } else { "" })?;
        }
        writeln!(out, "]}}")?;
    } else {
        writeln!(out, "# x y z nx ny nz (m; outward unit normal)")?;
        for s in &samples {
            writeln!(
                out,
                "{:.6} {:.6} {:.6} {:.6} {:.6} {:.6}",
                s.point.x, s.point.y, s.point.z, s.normal.x, s.normal.y, s.normal.z
            )?;
        }
    }
    out.flush()?;
    Ok(())
}
