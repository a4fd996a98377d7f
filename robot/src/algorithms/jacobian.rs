//! World-aligned Jacobian of a point fixed to a body.

use nalgebra::{DMatrixViewMut, Vector3};

use super::kinematics::KinematicsWorkspace;
use crate::{BaseKind, BodyId, JointKind, RobotModel};

/// Writes into `out` (6×nv) the Jacobian of the point `point` (world frame) fixed to `body`, with
/// the body's angular velocity in rows 3..6. Column by column:
/// floating base: $[I;\,0]$ for $\dot p$ and $[-[x - p]_\times;\, I]$ for $\omega$; revolute joint $j$
/// (world axis $a_j$ through $o_j$) supporting the body: $[a_j \times (x - o_j);\, a_j]$; prismatic:
/// $[a_j;\, 0]$; every other column 0.
pub(crate) fn point_jacobian(
    model: &RobotModel,
    ws: &KinematicsWorkspace,
    body: BodyId,
    point: &Vector3<f64>,
    mut out: DMatrixViewMut<'_, f64>,
) {
    assert_eq!(
        out.shape(),
        (6, model.nv()),
        "the frame Jacobian must be 6 x nv"
    );
    out.fill(0.0);
    if model.base() == BaseKind::Floating {
        // v = ṗ + ω × (x − p)  ⇒  columns [I, −[r]×] with r = x − p.
        let r = point - ws.world_from_body[0].translation.vector;
        for i in 0..3 {
            out[(i, i)] = 1.0;
            out[(3 + i, 3 + i)] = 1.0;
        }
        out[(0, 4)] = r.z;
        out[(0, 5)] = -r.y;
        out[(1, 3)] = -r.z;
        out[(1, 5)] = r.x;
        out[(2, 3)] = r.y;
        out[(2, 4)] = -r.x;
    }
    for j in model.support(body) {
        let joint = model.joint(j);
        let a = ws.axis[j.index()];
        let col = joint.idx_v;
        match joint.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let o = ws.world_from_body[joint.body.0].translation.vector;
                let lin = a.cross(&(point - o));
                for i in 0..3 {
                    out[(i, col)] = lin[i];
                    out[(3 + i, col)] = a[i];
                }
            }
            JointKind::Prismatic => {
                for i in 0..3 {
                    out[(i, col)] = a[i];
                }
            }
        }
    }
}
