//! [`RuntimePlacements`]: the result of the runtime forward kinematics.

use nalgebra::{DMatrixViewMut, IsometryMatrix3, Unit, Vector3};

use super::workspace::KinematicsWorkspace;
use super::{com, jacobian};
use crate::kinematics::Placements;
use crate::{FrameId, JointId, RobotModel};

/// Forward kinematics of a [`RobotModel`] at one configuration (returned by
/// [`Kinematics::forward_kinematics`](crate::Kinematics::forward_kinematics)). Every URDF link is a
/// frame. Besides the [`Placements`] methods it gives every body's placement.
#[derive(Copy, Clone, Debug)]
pub struct RuntimePlacements<'w> {
    pub(crate) model: &'w RobotModel,
    pub(crate) ws: &'w KinematicsWorkspace,
}

impl RuntimePlacements<'_> {
    /// `world_from_body` of a body (index into [`RobotModel::bodies`]).
    ///
    /// # Panics
    /// If `body` is out of range.
    pub fn body_pose(&self, body: crate::BodyId) -> IsometryMatrix3<f64> {
        self.ws.world_from_body[body.0]
    }
}

impl Placements for RuntimePlacements<'_> {
    fn q(&self) -> &[f64] {
        &self.ws.q
    }

    fn frame_pose(&self, frame: FrameId) -> IsometryMatrix3<f64> {
        let f = self.model.frame(frame);
        self.ws.world_from_body[f.body.0] * f.body_from_frame
    }

    fn frame_jacobian(&self, frame: FrameId, out: DMatrixViewMut<'_, f64>) {
        let f = self.model.frame(frame);
        let point = self.frame_pose(frame).translation.vector;
        jacobian::point_jacobian(self.model, self.ws, f.body, &point, out);
    }

    fn com(&self) -> Vector3<f64> {
        self.ws.com
    }

    fn com_jacobian(&self, out: DMatrixViewMut<'_, f64>) {
        com::com_jacobian(self.model, self.ws, out);
    }

    fn joint_axis(&self, joint: JointId) -> Unit<Vector3<f64>> {
        self.ws.axis[joint.index()]
    }

    fn joint_origin(&self, joint: JointId) -> Vector3<f64> {
        self.ws.world_from_body[self.model.joint(joint).body.0]
            .translation
            .vector
    }
}
