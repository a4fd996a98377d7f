//! Fixtures shared by the robot crate's integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

use hylo_robot::{integrate, BaseKind, JointId, JointKind, Kinematics, RobotModel};
use nalgebra::{DVector, Matrix3, Vector3};
use rand::Rng;

/// The workspace root (the parent of `robot/`).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// `robot/urdf/pholus.urdf`.
pub fn pholus_urdf() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("urdf/pholus.urdf")
}

/// The runtime model of Pholus.
pub fn pholus() -> RobotModel {
    RobotModel::from_urdf_file(pholus_urdf()).expect("pholus.urdf loads")
}

/// `<workspace>/../shared/robots`, if present (CI clones the repository beside `shared/`).
pub fn shared_robots() -> Option<PathBuf> {
    let dir = workspace_root().join("../shared/robots");
    dir.is_dir().then_some(dir)
}

/// A random configuration: base within a 2 m box with a uniformly random orientation, revolute and
/// prismatic joints uniform within their limits (clamped to ±π / ±1 m when unlimited), continuous
/// joints uniform in [−π, π].
pub fn random_configuration<K: Kinematics + ?Sized>(model: &K, rng: &mut impl Rng) -> DVector<f64> {
    let mut q = DVector::zeros(model.nq());
    if model.base() == BaseKind::Floating {
        for i in 0..3 {
            q[i] = rng.gen_range(-1.0..1.0);
        }
        // Uniform random unit quaternion (Shoemake).
        let (u1, u2, u3): (f64, f64, f64) = (rng.gen(), rng.gen(), rng.gen());
        let tau = std::f64::consts::TAU;
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        q[3] = a * (tau * u2).sin();
        q[4] = a * (tau * u2).cos();
        q[5] = b * (tau * u3).sin();
        q[6] = b * (tau * u3).cos();
    }
    for j in 0..model.dof() {
        let id = JointId::new(j);
        let lim = model.joint_limits(id);
        let (lo, hi) = match model.joint_kind(id) {
            JointKind::Continuous => (-std::f64::consts::PI, std::f64::consts::PI),
            JointKind::Revolute => (
                lim.lower.max(-std::f64::consts::PI),
                lim.upper.min(std::f64::consts::PI),
            ),
            JointKind::Prismatic => (lim.lower.max(-1.0), lim.upper.min(1.0)),
        };
        q[model.joint_idx_q(id)] = if hi > lo { rng.gen_range(lo..hi) } else { lo };
    }
    q
}

/// `q ⊕ (s h e_k)` for a signed step (integrate with v = ±e_k over |h|).
pub fn step<K: Kinematics + ?Sized>(model: &K, q: &DVector<f64>, k: usize, h: f64) -> DVector<f64> {
    let mut v = DVector::zeros(model.nv());
    v[k] = h.signum();
    let mut out = DVector::zeros(model.nq());
    integrate(
        model,
        q.as_slice(),
        v.as_slice(),
        h.abs(),
        out.as_mut_slice(),
    )
    .unwrap();
    out
}

/// Rotation vector of `r` (log map), accurate for small angles.
pub fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    let q = nalgebra::UnitQuaternion::from_rotation_matrix(
        &nalgebra::Rotation3::from_matrix_unchecked(*r),
    );
    let (w, v) = if q.w < 0.0 {
        (-q.w, -q.imag())
    } else {
        (q.w, q.imag())
    };
    let s = v.norm();
    if s < 1e-300 {
        return Vector3::zeros();
    }
    v * (2.0 * s.atan2(w) / s)
}

/// Checks every frame Jacobian and the CoM Jacobian of `model` at `q` against central finite
/// differences along each velocity coordinate (q ⊕ ±h e_k, the crate's integration rule).
/// Returns the largest error seen.
pub fn check_jacobians_fd<K: Kinematics + ?Sized>(model: &K, q: &DVector<f64>, tol: f64) -> f64 {
    use hylo_robot::{FrameId, Placements};
    use nalgebra::DMatrix;
    let h = 1e-6;
    let (nv, nf) = (model.nv(), model.frame_count());
    let mut ws = model.new_workspace();
    let mut jac = vec![DMatrix::zeros(6, nv); nf];
    let mut jcom = DMatrix::zeros(3, nv);
    {
        let fk = model.forward_kinematics(&mut ws, q.as_slice()).unwrap();
        for (f, j) in jac.iter_mut().enumerate() {
            fk.frame_jacobian(FrameId::new(f), j.as_view_mut());
        }
        fk.com_jacobian(jcom.as_view_mut());
    }
    let mut worst: f64 = 0.0;
    let mut ws_plus = model.new_workspace();
    let mut ws_minus = model.new_workspace();
    for k in 0..nv {
        let qp = step(model, q, k, h);
        let qm = step(model, q, k, -h);
        let fp = model
            .forward_kinematics(&mut ws_plus, qp.as_slice())
            .unwrap();
        let fm = model
            .forward_kinematics(&mut ws_minus, qm.as_slice())
            .unwrap();
        for (f, j) in jac.iter().enumerate() {
            let (tp, tm) = (
                fp.frame_pose(FrameId::new(f)),
                fm.frame_pose(FrameId::new(f)),
            );
            let dp = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
            let rel = tp.rotation.matrix() * tm.rotation.matrix().transpose();
            let dw = rotation_log(&rel) / (2.0 * h);
            for i in 0..3 {
                let e_lin = (dp[i] - j[(i, k)]).abs();
                let e_ang = (dw[i] - j[(3 + i, k)]).abs();
                worst = worst.max(e_lin).max(e_ang);
                assert!(
                    e_lin <= tol && e_ang <= tol,
                    "frame {} column {k}: fd ({}, {}) vs J ({}, {})",
                    model.frame_name(FrameId::new(f)),
                    dp[i],
                    dw[i],
                    j[(i, k)],
                    j[(3 + i, k)]
                );
            }
        }
        let dc = (fp.com() - fm.com()) / (2.0 * h);
        for i in 0..3 {
            let e = (dc[i] - jcom[(i, k)]).abs();
            worst = worst.max(e);
            assert!(
                e <= tol,
                "CoM column {k}: fd {} vs J {}",
                dc[i],
                jcom[(i, k)]
            );
        }
    }
    worst
}
