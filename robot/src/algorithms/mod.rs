//! Runtime kinematics over any [`RobotModel`](crate::RobotModel): forward kinematics, frame
//! Jacobians and the centre of mass.

mod com;
mod jacobian;
mod kinematics;
mod placements;

pub use kinematics::KinematicsWorkspace;
pub use placements::RuntimePlacements;
