//! [`KinematicsWorkspace`]: the buffers of the runtime kinematics, allocated once per model.

use nalgebra::{IsometryMatrix3, Unit, Vector3};

use crate::RobotModel;

/// Buffers of the runtime kinematics, sized for one [`RobotModel`] by
/// [`Kinematics::new_workspace`](crate::Kinematics::new_workspace). Nothing in it is meaningful until forward kinematics has run, and
/// the types make sure nobody reads it before: its contents are only reachable through the
/// [`RuntimePlacements`](crate::RuntimePlacements) that forward kinematics returns.
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicsWorkspace {
    /// Configuration of the last forward kinematics (quaternion normalised).
    pub(crate) q: Vec<f64>,
    /// `world_from_body` of every body.
    pub(crate) world_from_body: Vec<IsometryMatrix3<f64>>,
    /// World-frame axis of every joint.
    pub(crate) axis: Vec<Unit<Vector3<f64>>>,
    /// Σ m c over the subtree of every body (world frame), kg m.
    pub(crate) subtree_mc: Vec<Vector3<f64>>,
    /// Centre of mass, world frame.
    pub(crate) com: Vector3<f64>,
}

impl KinematicsWorkspace {
    /// True if the workspace was made for a model of this shape.
    pub fn fits(&self, model: &RobotModel) -> bool {
        self.q.len() == model.nq()
            && self.world_from_body.len() == model.bodies().len()
            && self.axis.len() == model.dof()
    }
}

impl KinematicsWorkspace {
    /// Buffers sized for `model` (the only allocation of the runtime kinematics).
    pub(crate) fn new(model: &RobotModel) -> Self {
        let nb = model.bodies().len();
        Self {
            q: vec![0.0; model.nq()],
            world_from_body: vec![IsometryMatrix3::identity(); nb],
            axis: vec![Vector3::z_axis(); model.dof()],
            subtree_mc: vec![Vector3::zeros(); nb],
            com: Vector3::zeros(),
        }
    }
}
