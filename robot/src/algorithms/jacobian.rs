//! World-aligned Jacobian of a point fixed to a body.

use nalgebra::{DMatrixViewMut, Vector3};

use super::workspace::KinematicsWorkspace;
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
    // Columns are contiguous in a column-major view: write each as a slice.
    for mut column in out.column_iter_mut() {
        column.as_mut_slice().fill(0.0);
    }
    if model.base() == BaseKind::Floating {
        // v = ṗ + ω × (x − p)  ⇒  columns [I, −[r]×] with r = x − p.
        let r = point - ws.world_from_body[0].translation.vector;
        let base = [
            [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            [0.0, -r.z, r.y, 1.0, 0.0, 0.0],
            [r.z, 0.0, -r.x, 0.0, 1.0, 0.0],
            [-r.y, r.x, 0.0, 0.0, 0.0, 1.0],
        ];
        for (c, value) in base.iter().enumerate() {
            out.column_mut(c).as_mut_slice().copy_from_slice(value);
        }
    }
    for j in model.support(body) {
        let joint = model.joint(j);
        let a = ws.axis[j.index()];
        let value = match joint.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let o = ws.world_from_body[joint.body.0].translation.vector;
                let lin = a.cross(&(point - o));
                [lin.x, lin.y, lin.z, a.x, a.y, a.z]
            }
            JointKind::Prismatic => [a.x, a.y, a.z, 0.0, 0.0, 0.0],
        };
        out.column_mut(joint.idx_v)
            .as_mut_slice()
            .copy_from_slice(&value);
    }
}
