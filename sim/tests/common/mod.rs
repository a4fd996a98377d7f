//! Fixtures shared by the simulator tests.
#![allow(dead_code)]

use hylo_sim::{Scene, Sim, SimSettings};
use std::path::PathBuf;

/// The project's Pholus URDF.
pub fn pholus_urdf() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.urdf")
}

/// Movable joints of the URDF in document order.
pub fn joint_order() -> Vec<String> {
    let robot = urdf_rs::read_file(pholus_urdf()).expect("Pholus URDF parses");
    robot
        .joints
        .iter()
        .filter(|j| !matches!(j.joint_type, urdf_rs::JointType::Fixed))
        .map(|j| j.name.clone())
        .collect()
}

/// Pholus on `scene` with `settings`.
pub fn pholus(scene: &Scene, settings: &SimSettings) -> Sim {
    let order = joint_order();
    let names: Vec<&str> = order.iter().map(String::as_str).collect();
    Sim::new(&pholus_urdf(), &names, scene, settings).expect("Pholus loads")
}

/// Index of a joint by name.
pub fn joint(sim: &Sim, name: &str) -> usize {
    sim.joint_names()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no joint {name}"))
}
