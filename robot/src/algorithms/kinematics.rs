//! Runtime forward kinematics over any [`RobotModel`]: one pass from the root to the leaves for the
//! body placements and joint axes, one pass back for the subtree centres of mass.

use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Unit, Vector3};

use crate::configuration::{base_quaternion, check_finite};
use crate::error::StateError;
use crate::kinematics::Kinematics;
use crate::{BaseKind, FrameId, JointId, JointKind, JointLimits, RobotModel};

use super::placements::RuntimePlacements;

/// Buffers of the runtime kinematics, sized for one [`RobotModel`] by
/// [`Kinematics::new_workspace`]. Nothing in it is meaningful until forward kinematics has run, and
/// the types make sure nobody reads it before: its contents are only reachable through the
/// [`RuntimePlacements`] that forward kinematics returns.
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

/// Forward kinematics: for each body $b$ with parent $p$ and joint $j$,
/// $$ {}^{w}T_b = {}^{w}T_p \; {}^{p}T_j \; M_j(q_j), \qquad M_j = \mathrm{Rot}(a_j, q_j)
///    \text{ or } \mathrm{Trans}(a_j q_j), $$
/// then the world-frame subtree sums $\sum m_i c_i$ from the leaves up.
pub(crate) fn forward_kinematics<'w>(
    model: &'w RobotModel,
    ws: &'w mut KinematicsWorkspace,
    q: &[f64],
) -> Result<RuntimePlacements<'w>, StateError> {
    assert_eq!(q.len(), model.nq(), "q has the wrong length");
    assert!(ws.fits(model), "workspace made for another model");
    check_finite(q)?;
    let (root, quat) = match model.base() {
        BaseKind::Floating => {
            let quat = base_quaternion(q)?;
            let root = IsometryMatrix3::from_parts(
                Translation3::new(q[0], q[1], q[2]),
                quat.to_rotation_matrix(),
            );
            (root, Some(quat))
        }
        BaseKind::Fixed => (IsometryMatrix3::identity(), None),
    };
    // Nothing is written before this point, so a refused q leaves the workspace as it was.
    ws.q.copy_from_slice(q);
    if let Some(quat) = quat {
        ws.q[3..7].copy_from_slice(quat.as_ref().coords.as_slice());
    }
    ws.world_from_body[0] = root;
    for joint in model.joints() {
        let qj = q[joint.idx_q];
        let motion = match joint.kind {
            JointKind::Revolute | JointKind::Continuous => IsometryMatrix3::from_parts(
                Translation3::identity(),
                Rotation3::from_axis_angle(&joint.axis, qj),
            ),
            JointKind::Prismatic => IsometryMatrix3::from_parts(
                Translation3::from(joint.axis.into_inner() * qj),
                Rotation3::identity(),
            ),
        };
        let world_from_parent = ws.world_from_body[joint.parent.0];
        let world_from_body = world_from_parent * joint.parent_from_joint * motion;
        ws.axis[joint.idx_v - model.base().nv()] =
            Unit::new_unchecked(world_from_body.rotation * joint.axis.into_inner());
        ws.world_from_body[joint.body.0] = world_from_body;
    }
    // Backward pass: Σ m c over each subtree.
    for (i, body) in model.bodies().iter().enumerate() {
        let c = ws.world_from_body[i]
            .transform_point(&body.inertia.com.into())
            .coords;
        ws.subtree_mc[i] = c * body.inertia.mass;
    }
    for (i, body) in model.bodies().iter().enumerate().rev() {
        if let Some(p) = body.parent {
            let mc = ws.subtree_mc[i];
            ws.subtree_mc[p.0] += mc;
        }
    }
    let mass = model.total_mass();
    ws.com = if mass > 0.0 {
        ws.subtree_mc[0] / mass
    } else {
        ws.world_from_body[0].translation.vector
    };
    Ok(RuntimePlacements { model, ws })
}

impl Kinematics for RobotModel {
    type Workspace = KinematicsWorkspace;
    type Placements<'w> = RuntimePlacements<'w>;

    fn new_workspace(&self) -> KinematicsWorkspace {
        let nb = self.bodies().len();
        KinematicsWorkspace {
            q: vec![0.0; self.nq()],
            world_from_body: vec![IsometryMatrix3::identity(); nb],
            axis: vec![Vector3::z_axis(); self.dof()],
            subtree_mc: vec![Vector3::zeros(); nb],
            com: Vector3::zeros(),
        }
    }

    fn forward_kinematics<'w>(
        &'w self,
        ws: &'w mut KinematicsWorkspace,
        q: &[f64],
    ) -> Result<RuntimePlacements<'w>, StateError> {
        forward_kinematics(self, ws, q)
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
