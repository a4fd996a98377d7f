//! Pholus as the project ships it: the runtime model of `robot/urdf/pholus.urdf`, the description
//! `robot/urdf/pholus.toml`, resolved against it, and the planner model the controller builds from
//! them ([`hylo_locomotion::controller::planner_model`] at the default controller settings). Every
//! figure comes from those two files.
//!
//! Fixtures: a file that does not load is a broken checkout, and the functions panic with the
//! file's name and the error.

use hylo_locomotion::controller::{planner_model as controller_planner_model, ControllerSettings};
use hylo_locomotion::description::{ResolvedDescription, RobotDescription};
use hylo_locomotion::footstep::PlannerModel;
use hylo_robot::RobotModel;

/// Path of Pholus's URDF.
pub fn urdf_path() -> String {
    format!("{}/../robot/urdf/pholus.urdf", env!("CARGO_MANIFEST_DIR"))
}

/// Path of Pholus's description file.
pub fn description_path() -> String {
    format!("{}/../robot/urdf/pholus.toml", env!("CARGO_MANIFEST_DIR"))
}

/// The runtime model of Pholus's URDF.
pub fn robot_model() -> RobotModel {
    let path = urdf_path();
    RobotModel::from_urdf_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Pholus's description file, parsed (not yet checked against the URDF).
pub fn description() -> RobotDescription {
    let path = description_path();
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    toml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The runtime model and the description resolved against it.
pub fn resolved() -> (RobotModel, ResolvedDescription) {
    let model = robot_model();
    let resolved = description()
        .resolve(&model)
        .unwrap_or_else(|e| panic!("{}: {e}", description_path()));
    (model, resolved)
}

/// The planner model the controller builds for Pholus at the default controller settings.
pub fn planner_model() -> PlannerModel {
    let (_, resolved) = resolved();
    controller_planner_model(&resolved, &ControllerSettings::default())
        .unwrap_or_else(|e| panic!("{}: {e}", description_path()))
}
