//! Jacobian of the centre of mass.

use nalgebra::DMatrixViewMut;

use super::kinematics::KinematicsWorkspace;
use crate::{BaseKind, JointKind, RobotModel};

/// Writes into `out` (3×nv) the CoM Jacobian
/// $J_c = \frac{1}{M} \sum_b m_b J_{c_b}$, column by column: floating base $[I,\ -[c - p]_\times]$;
/// revolute joint $j$ moving the subtree $S_j$ of mass $m_{S_j}$ and first moment
/// $h_{S_j} = \sum_{b \in S_j} m_b c_b$: $a_j \times (h_{S_j} - m_{S_j} o_j) / M$; prismatic:
/// $a_j\, m_{S_j} / M$.
pub(crate) fn com_jacobian(
    model: &RobotModel,
    ws: &KinematicsWorkspace,
    mut out: DMatrixViewMut<'_, f64>,
) {
    assert_eq!(
        out.shape(),
        (3, model.nv()),
        "the CoM Jacobian must be 3 x nv"
    );
    out.fill(0.0);
    let mass = model.total_mass();
    if model.base() == BaseKind::Floating {
        let r = ws.com - ws.world_from_body[0].translation.vector;
        for i in 0..3 {
            out[(i, i)] = 1.0;
        }
        out[(0, 4)] = r.z;
        out[(0, 5)] = -r.y;
        out[(1, 3)] = -r.z;
        out[(1, 5)] = r.x;
        out[(2, 3)] = r.y;
        out[(2, 4)] = -r.x;
    }
    if mass <= 0.0 {
        return;
    }
    for joint in model.joints() {
        let body = model.body(joint.body);
        let a = ws.axis[joint.idx_v - model.base().nv()];
        let col = match joint.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let o = ws.world_from_body[joint.body.0].translation.vector;
                a.cross(&(ws.subtree_mc[joint.body.0] - o * body.subtree_mass)) / mass
            }
            JointKind::Prismatic => a.into_inner() * (body.subtree_mass / mass),
        };
        for i in 0..3 {
            out[(i, joint.idx_v)] = col[i];
        }
    }
}
