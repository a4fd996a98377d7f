//! Runtime forward kinematics over any [`RobotModel`]: one pass from the root to the leaves for the
//! body placements and joint axes, one pass back for the subtree centres of mass.

use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Unit};

use super::placements::RuntimePlacements;
use super::workspace::KinematicsWorkspace;
use crate::configuration::{base_quaternion, check_finite};
use crate::error::StateError;
use crate::{BaseKind, JointKind, RobotModel};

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
