//! Writes the bundled objects to `objects/`: `NAME.obj` and `NAME.json` (mass, nominal pose,
//! size), from the generator in `tendongrasp::object::shapes`.
//!
//! `cargo run --release --example generate_objects` (a test checks the committed files match).

fn main() -> anyhow::Result<()> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("objects");
    for object in tendongrasp::object::shapes::bundled() {
        let (obj, json) = tendongrasp::object::shapes::files(&object)?;
        std::fs::write(dir.join(format!("{}.obj", object.name)), obj)?;
        std::fs::write(dir.join(format!("{}.json", object.name)), json)?;
        println!("{}", tendongrasp::object::shapes::readme_row(&object)?);
    }
    Ok(())
}
