//! Every frame Jacobian and the CoM Jacobian of the runtime kinematics agree with central finite
//! differences (through the crate's own integration rule) to 1e-6, on Pholus (floating and fixed
//! base) and on the real robots of `../shared/robots`.

use crate::common;

use hylo_robot::{BaseKind, LoadSettings, RobotModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const TOL: f64 = 1e-6;

#[test]
fn runtime_pholus_floating_base() {
    let model = common::pholus();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut worst: f64 = 0.0;
    for _ in 0..25 {
        let q = common::random_configuration(&model, &mut rng);
        worst = worst.max(common::check_jacobians_fd(&model, &q, TOL));
    }
    println!("largest |J - J_fd| {worst:e}");
}

#[test]
fn runtime_pholus_fixed_base() {
    let settings = LoadSettings {
        base: BaseKind::Fixed,
        ..Default::default()
    };
    let model = RobotModel::from_urdf_file_with(common::pholus_urdf(), &settings).unwrap();
    assert_eq!((model.nq(), model.nv()), (41, 41));
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for _ in 0..10 {
        let q = common::random_configuration(&model, &mut rng);
        common::check_jacobians_fd(&model, &q, TOL);
    }
}

#[test]
fn runtime_shared_robots() {
    let Some(dir) = common::shared_robots() else {
        println!(
            "skipped: {} not found",
            common::workspace_root().join("../shared/robots").display()
        );
        return;
    };
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    for path in files {
        let model = RobotModel::from_urdf_file(&path).unwrap();
        for _ in 0..5 {
            let q = common::random_configuration(&model, &mut rng);
            common::check_jacobians_fd(&model, &q, TOL);
        }
        println!("{}: Jacobians match finite differences", path.display());
    }
}

#[test]
fn prismatic_joints_and_arbitrary_axes() {
    // A small tree with a prismatic joint, skewed axes and rotated origins.
    let urdf = r#"<robot name="test">
      <link name="base"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
        <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <link name="slider"><inertial><origin xyz="0 0.05 0.02" rpy="0.3 0.2 0.1"/><mass value="1"/>
        <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.025"/></inertial></link>
      <link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="0.5"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
      <link name="tool"/>
      <joint name="slide" type="prismatic"><parent link="base"/><child link="slider"/>
        <origin xyz="0.1 0.2 0.3" rpy="0.1 -0.4 0.7"/><axis xyz="1 1 0"/>
        <limit lower="-0.5" upper="0.5" effort="100" velocity="1"/></joint>
      <joint name="turn" type="revolute"><parent link="slider"/><child link="arm"/>
        <origin xyz="0 0.1 0" rpy="1.0 0.2 -0.3"/><axis xyz="0.3 -0.5 0.8"/>
        <limit lower="-2" upper="2" effort="10" velocity="3"/></joint>
      <joint name="tool_fixed" type="fixed"><parent link="arm"/><child link="tool"/>
        <origin xyz="0.3 0.1 -0.05" rpy="0.5 0.5 0.5"/></joint>
    </robot>"#;
    let model = RobotModel::from_urdf_str(urdf).unwrap();
    assert_eq!(model.dof(), 2);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for _ in 0..20 {
        let q = common::random_configuration(&model, &mut rng);
        common::check_jacobians_fd(&model, &q, TOL);
    }
}
