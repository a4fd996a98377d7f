//! Configuration-space operations: the neutral configuration, integration of a velocity, and the
//! difference of two configurations. One implementation for the IK, the simulator and the tests.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::error::StateError;
use crate::kinematics::Kinematics;
use crate::BaseKind;

/// Largest accepted deviation of the base quaternion's norm from 1; within it the quaternion is
/// normalised before use, beyond it the configuration is refused ([`StateError::QuaternionNorm`]).
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

/// Writes the neutral configuration into `q`: base at the world origin with identity orientation
/// (quaternion (0, 0, 0, 1)), every joint at 0.
///
/// # Panics
/// If `q.len() != model.nq()`.
///
/// # Allocation
/// None.
pub fn neutral_configuration<K: Kinematics + ?Sized>(model: &K, q: &mut [f64]) {
    assert_eq!(q.len(), model.nq(), "q has the wrong length");
    q.fill(0.0);
    if model.base() == BaseKind::Floating {
        q[6] = 1.0;
    }
}

/// Integrates the generalised velocity `v` over `dt` from `q` into `out`:
///
/// $$ p^+ = p + \dot p\, dt, \qquad R^+ = \exp([\omega\, dt]_\times)\, R, \qquad q_j^+ = q_j + \dot q_j\, dt $$
///
/// with the base linear velocity $\dot p$ and angular velocity $\omega$ both in the world frame (so
/// the rotation is left-multiplied), and every joint (continuous ones included) advanced by its rate.
/// The output quaternion is normalised. `out` may not alias `q`; to integrate in place, copy first.
///
/// # Errors
/// [`StateError`] if `q` or `v` holds NaN/inf, the quaternion is not unit, or `dt` is negative or
/// not finite; `out` is not modified then.
///
/// # Panics
/// If `q.len() != nq`, `v.len() != nv` or `out.len() != nq`.
///
/// # Allocation
/// None.
pub fn integrate<K: Kinematics + ?Sized>(
    model: &K,
    q: &[f64],
    v: &[f64],
    dt: f64,
    out: &mut [f64],
) -> Result<(), StateError> {
    let (nq, nv) = (model.nq(), model.nv());
    assert_eq!(q.len(), nq, "q has the wrong length");
    assert_eq!(v.len(), nv, "v has the wrong length");
    assert_eq!(out.len(), nq, "out has the wrong length");
    if !dt.is_finite() || dt < 0.0 {
        return Err(StateError::TimeStep { dt });
    }
    check_finite(q)?;
    check_finite(v)?;
    match model.base() {
        BaseKind::Floating => {
            let quat = base_quaternion(q)?;
            let omega = Vector3::new(v[3], v[4], v[5]) * dt;
            let new = exp_quaternion(&omega) * quat;
            for i in 0..3 {
                out[i] = q[i] + v[i] * dt;
            }
            let c = new.as_ref().coords; // (x, y, z, w)
            out[3..7].copy_from_slice(c.as_slice());
            for (o, (qi, vi)) in out[7..].iter_mut().zip(q[7..].iter().zip(&v[6..])) {
                *o = qi + vi * dt;
            }
        }
        BaseKind::Fixed => {
            for (o, (qi, vi)) in out.iter_mut().zip(q.iter().zip(v)) {
                *o = qi + vi * dt;
            }
        }
    }
    Ok(())
}

/// The generalised velocity that takes `q0` to `q1` in unit time, written into `v`: the inverse of
/// [`integrate`] with `dt = 1`,
///
/// $$ \dot p = p_1 - p_0, \qquad \omega = \log(R_1 R_0^\top), \qquad \dot q_j = q_{1,j} - q_{0,j} $$
///
/// ($\omega$ in the world frame, the rotation vector of angle at most π). Joint angles are not
/// wrapped, continuous ones included (a wheel's angle accumulates), so that
/// `integrate(q0, difference(q0, q1), 1) == q1`.
///
/// # Errors
/// [`StateError`] if a coordinate is NaN/inf or a quaternion is not unit; `v` is not modified then.
///
/// # Panics
/// If `q0.len() != nq`, `q1.len() != nq` or `v.len() != nv`.
///
/// # Allocation
/// None.
pub fn difference<K: Kinematics + ?Sized>(
    model: &K,
    q0: &[f64],
    q1: &[f64],
    v: &mut [f64],
) -> Result<(), StateError> {
    let (nq, nv) = (model.nq(), model.nv());
    assert_eq!(q0.len(), nq, "q0 has the wrong length");
    assert_eq!(q1.len(), nq, "q1 has the wrong length");
    assert_eq!(v.len(), nv, "v has the wrong length");
    check_finite(q0)?;
    check_finite(q1)?;
    match model.base() {
        BaseKind::Floating => {
            let r0 = base_quaternion(q0)?;
            let r1 = base_quaternion(q1)?;
            let omega = log_quaternion(&(r1 * r0.inverse()));
            for i in 0..3 {
                v[i] = q1[i] - q0[i];
            }
            v[3..6].copy_from_slice(omega.as_slice());
            for (vi, (a, b)) in v[6..].iter_mut().zip(q0[7..].iter().zip(&q1[7..])) {
                *vi = b - a;
            }
        }
        BaseKind::Fixed => {
            for (vi, (a, b)) in v.iter_mut().zip(q0.iter().zip(q1)) {
                *vi = b - a;
            }
        }
    }
    Ok(())
}

/// Checks every coordinate for NaN/inf.
pub(crate) fn check_finite(x: &[f64]) -> Result<(), StateError> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(StateError::NonFinite { index }),
        None => Ok(()),
    }
}

/// The base orientation stored in `q[3..7]` as (x, y, z, w), normalised.
pub(crate) fn base_quaternion(q: &[f64]) -> Result<UnitQuaternion<f64>, StateError> {
    let raw = Quaternion::new(q[6], q[3], q[4], q[5]);
    let norm = raw.norm();
    if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
        return Err(StateError::QuaternionNorm { norm });
    }
    Ok(UnitQuaternion::new_unchecked(raw / norm))
}

/// exp of a rotation vector θ as a unit quaternion: (sin(|θ|/2) θ/|θ|, cos(|θ|/2)), with its Taylor
/// expansion near 0.
pub(crate) fn exp_quaternion(theta: &Vector3<f64>) -> UnitQuaternion<f64> {
    let angle2 = theta.norm_squared();
    let angle = angle2.sqrt();
    let (scale, w) = if angle < 1e-6 {
        // sin(a/2)/a = 1/2 − a²/48 + …, cos(a/2) = 1 − a²/8 + …
        (0.5 - angle2 / 48.0, 1.0 - angle2 / 8.0)
    } else {
        ((0.5 * angle).sin() / angle, (0.5 * angle).cos())
    };
    let quat = Quaternion::new(w, theta.x * scale, theta.y * scale, theta.z * scale);
    UnitQuaternion::new_normalize(quat)
}

/// log of a unit quaternion as the rotation vector of angle in [0, π]; accurate near the identity
/// (atan2, not acos).
pub(crate) fn log_quaternion(quat: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (mut w, mut xyz) = (quat.w, quat.imag());
    if w < 0.0 {
        // q and −q are the same rotation; take the short way.
        w = -w;
        xyz = -xyz;
    }
    let s = xyz.norm();
    if s < 1e-12 {
        return xyz * (2.0 / w);
    }
    let angle = 2.0 * s.atan2(w);
    xyz * (angle / s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn exp_log_round_trip() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for scale in [1e-12, 1e-7, 1e-3, 0.5, 3.0] {
            for _ in 0..200 {
                let mut theta = Vector3::new(
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                );
                theta *= scale;
                if theta.norm() > 3.1 {
                    continue;
                }
                let back = log_quaternion(&exp_quaternion(&theta));
                assert!(
                    (back - theta).norm() <= 1e-13 * (1.0 + theta.norm()),
                    "{theta} -> {back}"
                );
                let reference = UnitQuaternion::from_scaled_axis(theta);
                assert!(exp_quaternion(&theta).angle_to(&reference) < 1e-12);
            }
        }
    }

    #[test]
    fn log_handles_the_double_cover() {
        let theta = Vector3::new(0.3, -0.2, 0.1);
        let q = exp_quaternion(&theta);
        let neg = UnitQuaternion::new_unchecked(-q.into_inner());
        assert!((log_quaternion(&neg) - theta).norm() < 1e-14);
    }
}
