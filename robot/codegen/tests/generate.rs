//! The generator handles arbitrary trees (the real robots of `../shared/robots`, prismatic joints,
//! a fixed base), refuses bad requests with typed errors, and writes a deterministic, headed file.

use hylo_robot_codegen::{generate, CodegenError, CodegenSpec};
use hylo_robot_model::{BaseKind, LoadSettings, RobotModel};

fn spec<'a>(frames: &'a [&'a str]) -> CodegenSpec<'a> {
    CodegenSpec {
        source: "test.urdf",
        source_sha256: "00",
        frames,
    }
}

const SMALL: &str = r#"<robot name="small">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="slider"><inertial><origin xyz="0 0.05 0"/><mass value="1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.02"/></inertial></link>
  <link name="tool"/>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="slider"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.1 -0.4 0.7"/><axis xyz="1 1 0"/><limit lower="-0.5" upper="0.5" effort="100" velocity="1"/></joint>
  <joint name="tool_fixed" type="fixed"><parent link="slider"/><child link="tool"/><origin xyz="0.3 0 0"/></joint>
</robot>"#;

#[test]
fn deterministic_output_with_header() {
    let model = RobotModel::from_urdf_str(SMALL).unwrap();
    let a = generate(&model, &spec(&["tool", "base"])).unwrap();
    let b = generate(&model, &spec(&["tool", "base"])).unwrap();
    assert_eq!(a, b);
    assert!(a.starts_with("// @generated from test.urdf (sha256 00). Do not edit.\n"));
    assert!(a.contains("pub fn frame_jacobian_tool("));
    assert!(a.contains("// slide: prismatic about"));
    assert!(!a.contains("__comment"));
    let fixed = RobotModel::from_urdf_str_with(
        SMALL,
        &LoadSettings {
            base: BaseKind::Fixed,
            ..Default::default()
        },
    )
    .unwrap();
    let f = generate(&fixed, &spec(&["tool"])).unwrap();
    assert!(f.contains("pub const NQ: usize = 1;"));
    assert!(!f.contains("floating base"));
}

#[test]
fn bad_requests() {
    let model = RobotModel::from_urdf_str(SMALL).unwrap();
    assert_eq!(
        generate(&model, &spec(&["nope"])).unwrap_err(),
        CodegenError::UnknownFrame("nope".into())
    );
    assert_eq!(
        generate(&model, &spec(&["tool", "tool"])).unwrap_err(),
        CodegenError::DuplicateFrame("tool".into())
    );
    assert_eq!(
        generate(&model, &spec(&[])).unwrap_err(),
        CodegenError::NoFrames
    );
}

#[test]
fn generates_for_every_shared_robot() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/robots");
    if !dir.is_dir() {
        println!("skipped: {} not found", dir.display());
        return;
    }
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "urdf") {
            continue;
        }
        let model = RobotModel::from_urdf_file(&path).unwrap();
        let frames: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
        let code =
            generate(&model, &spec(&frames)).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(code.contains("pub fn forward_kinematics"));
        n += 1;
    }
    assert!(n >= 6);
}
