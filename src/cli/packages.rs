//! `--package NAME=DIR`, shared by every command that loads a hand: the folder of a ROS
//! package for a URDF's `package://NAME/...` mesh paths.

use clap::Args;
use std::path::PathBuf;
use tendongrasp::hand::Packages;

/// ROS packages given on the command line, searched before `ROS_PACKAGE_PATH`.
#[derive(Debug, Args, Clone, Default)]
pub struct PackageArgs {
    /// The folder of ROS package NAME, for `package://NAME/...` mesh paths in a URDF hand
    /// (repeatable; searched before ROS_PACKAGE_PATH).
    #[arg(long = "package", value_name = "NAME=DIR")]
    pub packages: Vec<String>,
}

impl PackageArgs {
    /// The packages: `ROS_PACKAGE_PATH`'s, with the flags' before them (an error names the
    /// flag: no `=`, an empty name, a folder that does not exist).
    pub fn packages(&self) -> anyhow::Result<Packages> {
        let mut packages = Packages::from_env();
        for entry in &self.packages {
            let Some((name, dir)) = entry.split_once('=') else {
                anyhow::bail!(
                    "--package {entry}: must be NAME=DIR (the package's name, `=`, its folder)"
                );
            };
            if name.is_empty() || name.contains('/') {
                anyhow::bail!(
                    "--package {entry}: the package name must be non-empty and without `/`"
                );
            }
            let dir = PathBuf::from(dir);
            if !dir.is_dir() {
                anyhow::bail!("--package {entry}: {} is not a folder", dir.display());
            }
            packages.add(name, dir);
        }
        Ok(packages)
    }
}
