//! URDF hands from ROS packages: `package://` mesh paths resolve through `--package NAME=DIR`
//! and `ROS_PACKAGE_PATH`; a visual mesh that cannot be loaded is skipped with a warning, a
//! collision mesh that cannot be loaded is an error.

mod common;

use common::{scratch_folder, write_file};
use std::path::{Path, PathBuf};
use std::process::Output;

/// A 2 cm cube (OBJ).
const CUBE: &str = "v -0.01 -0.01 -0.01\nv 0.01 -0.01 -0.01\nv 0.01 0.01 -0.01\nv -0.01 0.01 -0.01\n\
v -0.01 -0.01 0.01\nv 0.01 -0.01 0.01\nv 0.01 0.01 0.01\nv -0.01 0.01 0.01\n\
f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

/// A one-finger URDF whose collision mesh is `collision`, whose visual meshes are `visuals`.
fn urdf(collision: &str, visuals: &[&str]) -> String {
    let visuals: String = visuals
        .iter()
        .map(|v| format!("<visual><geometry><mesh filename=\"{v}\"/></geometry></visual>"))
        .collect();
    format!(
        r#"<robot name="ros_finger">
  <link name="base"/>
  <link name="finger">{visuals}<collision><origin xyz="0 0 0.02"/><geometry><mesh filename="{collision}" scale="1 1 2"/></geometry></collision></link>
  <joint name="knuckle" type="revolute"><parent link="base"/><child link="finger"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5" effort="1.0" velocity="1"/></joint>
</robot>"#
    )
}

/// A ROS workspace: `ROOT/src/finger_description` holds package `finger_description` with a
/// collision mesh, a COLLADA visual mesh and nothing at `meshes/missing.stl`.
fn workspace(dir: &Path) -> PathBuf {
    let package = dir.join("src/finger_description");
    std::fs::create_dir_all(package.join("meshes")).unwrap();
    write_file(
        &package,
        "package.xml",
        "<?xml version=\"1.0\"?><package format=\"3\"><name>finger_description</name><version>0.1.0</version></package>",
    );
    write_file(&package.join("meshes"), "finger.obj", CUBE);
    write_file(&package.join("meshes"), "finger.dae", "<COLLADA/>");
    package
}

fn run(args: &[&str], ros_package_path: Option<&Path>) -> Output {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_tendongrasp"));
    command.args(args).env_remove("ROS_PACKAGE_PATH");
    if let Some(p) = ros_package_path {
        command.env("ROS_PACKAGE_PATH", p);
    }
    command.output().expect("run tendongrasp")
}

const VISUALS: [&str; 2] = [
    "package://finger_description/meshes/finger.dae",
    "package://finger_description/meshes/missing.stl",
];

#[test]
fn package_paths_resolve_by_flag_and_by_ros_package_path() {
    let dir = scratch_folder("ros-resolve");
    let package = workspace(&dir);
    let hand = write_file(
        &dir,
        "finger.urdf",
        urdf("package://finger_description/meshes/finger.obj", &VISUALS),
    );
    let hand = hand.to_str().unwrap();
    let flag = format!("finger_description={}", package.display());
    for (args, env) in [
        (vec!["hand", "info", hand, "--package", &flag], None),
        // ROS_PACKAGE_PATH names the workspace: the package is found by its package.xml.
        (vec!["hand", "info", hand], Some(dir.as_path())),
    ] {
        let out = run(&args, env);
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{args:?}: {stderr}");
        // The collision mesh was loaded (the finger's only collision geom: a pad is derived
        // on it); each unusable visual mesh is named in a warning.
        assert!(stdout.contains("finger_pad"), "{stdout}");
        for visual in VISUALS {
            let warned = stdout.contains(&format!("visual mesh `{visual}` skipped"))
                || stderr.contains(&format!("visual mesh `{visual}` skipped"));
            assert!(warned, "{visual}: {stdout}\n{stderr}");
        }
    }
}

#[test]
fn unresolvable_collision_meshes_and_bad_flags_are_errors() {
    let dir = scratch_folder("ros-errors");
    let package = workspace(&dir);
    let fails = |args: &[&str], env: Option<&Path>, words: &[&str]| {
        let out = run(args, env);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        for w in words {
            assert!(stderr.contains(w), "{args:?}: {stderr}");
        }
        assert!(!stderr.contains("panicked"));
    };
    let unknown = write_file(
        &dir,
        "unknown.urdf",
        urdf("package://finger_description/meshes/finger.obj", &[]),
    );
    // Neither a flag nor ROS_PACKAGE_PATH names the package.
    fails(
        &["hand", "info", unknown.to_str().unwrap()],
        None,
        &[
            "collision mesh `package://finger_description/meshes/finger.obj`",
            "finger_description` not found",
            "--package finger_description=DIR",
        ],
    );
    // A collision mesh that the package does not hold, or in a format the loader cannot read.
    let flag = format!("finger_description={}", package.display());
    for mesh in ["missing.stl", "finger.dae"] {
        let hand = write_file(
            &dir,
            &format!("{mesh}.urdf"),
            urdf(&format!("package://finger_description/meshes/{mesh}"), &[]),
        );
        fails(
            &["hand", "info", hand.to_str().unwrap(), "--package", &flag],
            None,
            &[&format!(
                "collision mesh `package://finger_description/meshes/{mesh}`"
            )],
        );
    }
    let hand = unknown.to_str().unwrap();
    let missing = format!("finger_description={}", dir.join("nowhere").display());
    for bad in ["finger_description", "=dir", missing.as_str()] {
        fails(
            &["hand", "fk", hand, "--package", bad],
            None,
            &["--package"],
        );
    }
}
