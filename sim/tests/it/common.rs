//! Fixtures shared by the simulator tests.
#![allow(dead_code)]

use hylo_robot::{Kinematics, RobotModel};
use hylo_sim::{Scene, Sim, SimSettings};
use std::path::PathBuf;

/// The project's Pholus URDF.
pub fn pholus_urdf() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.urdf")
}

/// hylo-robot's runtime model of Pholus (its joint order is the controller's).
pub fn pholus_model() -> RobotModel {
    RobotModel::from_urdf_file(pholus_urdf()).expect("Pholus URDF loads")
}

/// Pholus on `scene` with `settings`, in hylo-robot's joint order.
pub fn pholus(scene: &Scene, settings: &SimSettings) -> Sim {
    Sim::for_model(&pholus_urdf(), &pholus_model(), scene, settings)
        .expect("Pholus loads in MuJoCo")
}

/// Index of a joint by name.
pub fn joint(sim: &Sim, name: &str) -> usize {
    sim.joint_names()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no joint {name}"))
}

/// Joint names of a model.
pub fn names(model: &RobotModel) -> Vec<String> {
    model.joint_names().map(str::to_owned).collect()
}
