//! Jacobian of the centre of mass.

use nalgebra::DMatrixViewMut;

use super::workspace::KinematicsWorkspace;
use crate::{JointKind, RobotModel};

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
    let mass = model.total_mass();
    let nb = model.base().nv();
    if nb > 0 {
        let r = ws.com - ws.world_from_body[0].translation.vector;
        let base = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, -r.z, r.y],
            [r.z, 0.0, -r.x],
            [-r.y, r.x, 0.0],
        ];
        for (c, value) in base.iter().enumerate() {
            out.column_mut(c).as_mut_slice().copy_from_slice(value);
        }
    }
    for joint in model.joints() {
        let body = model.body(joint.body);
        let a = ws.axis[joint.idx_v - nb];
        let col = if mass <= 0.0 {
            nalgebra::Vector3::zeros()
        } else {
            match joint.kind {
                JointKind::Revolute | JointKind::Continuous => {
                    let o = ws.world_from_body[joint.body.0].translation.vector;
                    a.cross(&(ws.subtree_mc[joint.body.0] - o * body.subtree_mass)) / mass
                }
                JointKind::Prismatic => a.into_inner() * (body.subtree_mass / mass),
            }
        };
        out.column_mut(joint.idx_v)
            .as_mut_slice()
            .copy_from_slice(col.as_slice());
    }
}
