//! Runtime kinematics over any [`RobotModel`]: forward kinematics, frame Jacobians and the centre
//! of mass, as free functions over the model and a workspace (Pinocchio's algorithms).
//!
//! One file per role, each importing only those before it:
//! `workspace` (the buffers) ← `jacobian`, `com` (read the buffers) ← `placements` (the result of
//! forward kinematics, through which the Jacobians and the CoM are reached) ←
//! `forward_kinematics` (fills the buffers, returns the placements) ← this module (the
//! [`Kinematics`] implementation of [`RobotModel`]).

mod com;
mod forward_kinematics;
mod jacobian;
mod placements;
mod workspace;

pub use placements::RuntimePlacements;
pub use workspace::KinematicsWorkspace;

use crate::error::StateError;
use crate::kinematics::Kinematics;
use crate::{BaseKind, FrameId, JointId, JointKind, JointLimits, RobotModel};

impl Kinematics for RobotModel {
    type Workspace = KinematicsWorkspace;
    type Placements<'w> = RuntimePlacements<'w>;

    fn new_workspace(&self) -> KinematicsWorkspace {
        KinematicsWorkspace::new(self)
    }

    fn forward_kinematics<'w>(
        &'w self,
        ws: &'w mut KinematicsWorkspace,
        q: &[f64],
    ) -> Result<RuntimePlacements<'w>, StateError> {
        forward_kinematics::forward_kinematics(self, ws, q)
    }

    fn name(&self) -> &str {
        RobotModel::name(self)
    }

    fn base(&self) -> BaseKind {
        RobotModel::base(self)
    }

    fn dof(&self) -> usize {
        RobotModel::dof(self)
    }

    fn total_mass(&self) -> f64 {
        RobotModel::total_mass(self)
    }

    fn frame_count(&self) -> usize {
        self.frames().len()
    }

    fn frame_name(&self, frame: FrameId) -> &str {
        &self.frame(frame).name
    }

    fn frame_id(&self, name: &str) -> Option<FrameId> {
        RobotModel::frame_id(self, name)
    }

    fn joint_name(&self, joint: JointId) -> &str {
        &self.joint(joint).name
    }

    fn joint_kind(&self, joint: JointId) -> JointKind {
        self.joint(joint).kind
    }

    fn joint_limits(&self, joint: JointId) -> JointLimits {
        self.joint(joint).limits
    }

    fn joint_id(&self, name: &str) -> Option<JointId> {
        RobotModel::joint_id(self, name)
    }
}
