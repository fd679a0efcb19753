//! URDF loading: the same arm as URDF and MJCF has the same kinematics; efforts become motors,
//! `mimic` a coupling; bad files are clear errors.

use nalgebra::Vector3;
use tendongrasp::hand::{load_hand, ActuatorTarget, GeomShape, HandState};

const ARM_URDF: &str = r#"<robot name="finger">
  <link name="base"/>
  <link name="proximal"><collision><origin xyz="0 0 0.02"/><geometry><cylinder radius="0.009" length="0.04"/></geometry></collision></link>
  <link name="middle"><collision><origin xyz="0 0 0.0125"/><geometry><capsule radius="0.008" length="0.025"/></geometry></collision></link>
  <link name="distal"><collision><origin xyz="0 0 0.01"/><geometry><box size="0.016 0.016 0.02"/></geometry></collision></link>
  <joint name="mcp" type="revolute"><parent link="base"/><child link="proximal"/>
    <origin xyz="0 0.01 0.05" rpy="0.1 -0.2 0.3"/><axis xyz="1 0 0"/><limit lower="-0.3" upper="1.6" effort="2.0" velocity="1"/></joint>
  <joint name="pip" type="revolute"><parent link="proximal"/><child link="middle"/>
    <origin xyz="0 0 0.04"/><axis xyz="1 0 0"/><limit lower="0" upper="1.6" effort="1.0" velocity="1"/></joint>
  <joint name="dip" type="revolute"><parent link="middle"/><child link="distal"/>
    <origin xyz="0 0 0.025"/><axis xyz="1 0 0"/><limit lower="0" upper="1.6" effort="1.0" velocity="1"/>
    <mimic joint="pip" multiplier="0.8"/></joint>
</robot>"#;

/// The same arm in MJCF (MuJoCo's `euler` with `eulerseq="XYZ"`: fixed axes, as URDF's rpy).
const ARM_MJCF: &str = r#"<mujoco><compiler angle="radian" eulerseq="XYZ"/><worldbody>
  <body name="base"><body name="proximal" pos="0 0.01 0.05" euler="0.1 -0.2 0.3">
    <joint name="mcp" axis="1 0 0"/>
    <body name="middle" pos="0 0 0.04"><joint name="pip" axis="1 0 0"/>
      <body name="distal" pos="0 0 0.025"><joint name="dip" axis="1 0 0"/></body>
    </body>
  </body></body></worldbody></mujoco>"#;

fn write(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-urdf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn urdf_and_mjcf_of_one_arm_have_the_same_kinematics() {
    let urdf = load_hand(&write("arm.urdf", ARM_URDF)).unwrap();
    let mjcf = load_hand(&write("arm.xml", ARM_MJCF)).unwrap();
    assert_eq!((urdf.nq, mjcf.nq), (3, 3));
    let (mut a, mut b) = (HandState::new(&urdf), HandState::new(&mjcf));
    for q in [[0.0, 0.0, 0.0], [0.4, 0.9, 0.72], [-0.3, 1.5, 1.2]] {
        for (k, name) in ["mcp", "pip", "dip"].iter().enumerate() {
            a.set_joint(&urdf, name, q[k]).unwrap();
            b.set_joint(&mjcf, name, q[k]).unwrap();
        }
        a.forward(&urdf);
        b.forward(&mjcf);
        for name in ["proximal", "middle", "distal"] {
            let (i, j) = (urdf.body(name).unwrap(), mjcf.body(name).unwrap());
            assert!((a.body_pos[i] - b.body_pos[j]).norm() < 1e-12, "{name}");
            assert!(a.body_quat[i].angle_to(&b.body_quat[j]) < 1e-12, "{name}");
        }
    }
    // Limits, collision geometry (URDF sizes are full lengths).
    assert_eq!(urdf.joints[0].range, Some([-0.3, 1.6]));
    assert!(urdf.geoms.iter().all(|g| g.collision));
    assert!(urdf.geoms.iter().any(|g| matches!(g.shape, GeomShape::Cylinder { radius, half_length } if radius == 0.009 && half_length == 0.02)));
    assert!(urdf.geoms.iter().any(|g| matches!(&g.shape, GeomShape::Box { half_extents } if (half_extents - Vector3::new(0.008, 0.008, 0.01)).norm() < 1e-15)));
}

#[test]
fn efforts_become_motors_and_mimic_a_coupling() {
    let model = load_hand(&write("arm2.urdf", ARM_URDF)).unwrap();
    // mcp: its own motor; pip drives pip and dip (0.8) through a coupling; dip has no motor.
    assert_eq!(model.actuators.len(), 2);
    assert_eq!(model.actuators[0].target, ActuatorTarget::Joint(0));
    assert_eq!(model.actuators[0].force_range, Some([-2.0, 2.0]));
    assert!(matches!(
        model.actuators[1].target,
        ActuatorTarget::FixedTendon(_)
    ));
    let mut moment = vec![0.0; model.nv];
    HandState::new(&model).actuator_moment(&model, 1, &mut moment);
    assert_eq!(moment, vec![0.0, 1.0, 0.8]);
    // Pads derived from the collision geometry, one per moving link.
    assert_eq!(model.pads.len(), 3);
}

#[test]
fn bad_urdf_is_a_clear_error() {
    let cases = [
        (
            "missing_parent.urdf",
            ARM_URDF.replace("<parent link=\"middle\"/>", "<parent link=\"midle\"/>"),
            "midle",
        ),
        (
            "cycle.urdf",
            ARM_URDF.replace("<parent link=\"base\"/>", "<parent link=\"distal\"/>"),
            "cycle",
        ),
        (
            "twice.urdf",
            ARM_URDF.replace("<child link=\"distal\"/>", "<child link=\"middle\"/>"),
            "child of two joints",
        ),
        (
            "planar.urdf",
            ARM_URDF.replace(
                "name=\"pip\" type=\"revolute\"",
                "name=\"pip\" type=\"planar\"",
            ),
            "Planar",
        ),
        ("syntax.urdf", ARM_URDF.replace("</robot>", ""), "syntax"),
        (
            "package.urdf",
            ARM_URDF.replace(
                "<box size=\"0.016 0.016 0.02\"/>",
                "<mesh filename=\"package://hand/tip.stl\"/>",
            ),
            "package://",
        ),
    ];
    for (name, text, expected) in cases {
        let e = load_hand(&write(name, &text)).unwrap_err().to_string();
        assert!(e.contains(name) && e.contains(expected), "{name}: {e}");
    }
}
