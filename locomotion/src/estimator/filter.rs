//! The linear Kalman filter on the base position and velocity, driven by the IMU's acceleration.
//!
//! State $x = (p, v) \in \mathbb{R}^6$ (world frame), input the base acceleration $a$:
//! $$ p^+ = p + v\,dt + \tfrac12 a\,dt^2, \qquad v^+ = v + a\,dt, $$
//! with white acceleration noise of standard deviation $\sigma_a$:
//! $Q = \sigma_a^2 G G^T$, $G = [\tfrac12 dt^2 I;\ dt\,I]$.
//! Measurements are the base velocity ($H = [0\ I]$) and the base height ($H = e_3^T$), each gated
//! by its Mahalanobis distance and applied in Joseph form. Fixed-size matrices: no allocation.
#![allow(non_snake_case)]

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3, Vector6};

/// Mean and covariance of the base position and velocity.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BaseFilter {
    /// (p, v), world frame.
    pub x: Vector6<f64>,
    /// Covariance of x.
    pub P: Matrix6<f64>,
}

impl BaseFilter {
    /// A filter at `p`, `v` with diagonal covariance.
    pub fn new(p: Vector3<f64>, v: Vector3<f64>, p_std: Vector3<f64>, v_std: Vector3<f64>) -> Self {
        let mut x = Vector6::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&p);
        x.fixed_rows_mut::<3>(3).copy_from(&v);
        let mut P = Matrix6::zeros();
        for i in 0..3 {
            P[(i, i)] = p_std[i] * p_std[i];
            P[(3 + i, 3 + i)] = v_std[i] * v_std[i];
        }
        Self { x, P }
    }

    /// Position estimate.
    pub fn position(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(0).into_owned()
    }

    /// Velocity estimate.
    pub fn velocity(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(3).into_owned()
    }

    /// Propagates over `dt` with acceleration `a` and acceleration noise `sigma_a`.
    pub fn predict(&mut self, a: &Vector3<f64>, dt: f64, sigma_a: f64) {
        let v = self.velocity();
        // p += v dt + a dt^2 / 2;  v += a dt
        let dp = v * dt + a * (0.5 * dt * dt);
        for i in 0..3 {
            self.x[i] += dp[i];
            self.x[3 + i] += a[i] * dt;
        }
        // P = F P F^T + Q, F = [I, dt I; 0, I]
        let mut F = Matrix6::identity();
        for i in 0..3 {
            F[(i, 3 + i)] = dt;
        }
        let mut G = SMatrix::<f64, 6, 3>::zeros();
        for i in 0..3 {
            G[(i, i)] = 0.5 * dt * dt;
            G[(3 + i, i)] = dt;
        }
        let Q = G * G.transpose() * (sigma_a * sigma_a);
        self.P = F * self.P * F.transpose() + Q;
        self.symmetrise();
    }

    /// Fuses a measurement `z` of the velocity with isotropic noise variance `r`, unless its squared
    /// Mahalanobis distance exceeds `gate`. Returns whether it was used.
    pub fn update_velocity(&mut self, z: &Vector3<f64>, r: f64, gate: f64) -> bool {
        // y = z - H x,  S = H P H^T + R = P_vv + r I
        let y = z - self.velocity();
        let S = self.P.fixed_view::<3, 3>(3, 3).into_owned() + Matrix3::identity() * r;
        let Some(S_inv) = S.try_inverse() else {
            return false;
        };
        if (y.transpose() * S_inv * y)[0] > gate {
            return false;
        }
        // K = P H^T S^-1 (6x3): the velocity columns of P.
        let PHt: SMatrix<f64, 6, 3> = self.P.fixed_view::<6, 3>(0, 3).into_owned();
        let K = PHt * S_inv;
        self.x += K * y;
        // Joseph form: P = (I - K H) P (I - K H)^T + K R K^T
        let mut IKH = Matrix6::<f64>::identity();
        for i in 0..6 {
            for j in 0..3 {
                IKH[(i, 3 + j)] -= K[(i, j)];
            }
        }
        self.P = IKH * self.P * IKH.transpose() + K * K.transpose() * r;
        self.symmetrise();
        true
    }

    /// Fuses a measurement `z` of the height (position z) with noise variance `r`, unless its
    /// squared Mahalanobis distance exceeds `gate`. Returns whether it was used.
    pub fn update_height(&mut self, z: f64, r: f64, gate: f64) -> bool {
        // y = z - p_z,  S = P_zz + r
        let y = z - self.x[2];
        let S = self.P[(2, 2)] + r;
        if S.is_nan() || S <= 0.0 || y * y / S > gate {
            return false;
        }
        // K = P e3 / S
        let K: Vector6<f64> = self.P.column(2) / S;
        self.x += K * y;
        // Joseph form with H = e3^T.
        let mut IKH = Matrix6::<f64>::identity();
        for i in 0..6 {
            IKH[(i, 2)] -= K[i];
        }
        self.P = IKH * self.P * IKH.transpose() + K * K.transpose() * r;
        self.symmetrise();
        true
    }

    /// Whether every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.x.iter().chain(self.P.iter()).all(|v| v.is_finite())
    }

    fn symmetrise(&mut self) {
        // P = (P + P^T) / 2
        for i in 0..6 {
            for j in 0..i {
                let m = 0.5 * (self.P[(i, j)] + self.P[(j, i)]);
                self.P[(i, j)] = m;
                self.P[(j, i)] = m;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn gauss(rng: &mut ChaCha8Rng) -> f64 {
        let u1: f64 = 1.0 - rng.gen::<f64>();
        let u2: f64 = rng.gen();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    #[test]
    fn prediction_integrates_constant_acceleration_exactly() {
        let mut f = BaseFilter::new(
            Vector3::zeros(),
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::repeat(0.1),
            Vector3::repeat(0.1),
        );
        let a = Vector3::new(0.5, -0.2, 0.1);
        for _ in 0..1000 {
            f.predict(&a, 0.001, 0.1);
        }
        // p = v t + a t^2 / 2 at t = 1.
        let p = f.position();
        assert!((p - Vector3::new(1.25, -0.1, 0.05)).norm() < 1e-12, "{p}");
        assert!((f.velocity() - Vector3::new(1.5, -0.2, 0.1)).norm() < 1e-12);
        // Covariance grows and stays symmetric positive definite.
        assert!(f.P[(0, 0)] > 0.01 && f.P.cholesky().is_some());
    }

    #[test]
    fn velocity_measurements_pull_the_estimate_and_shrink_its_variance() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let truth = Vector3::new(0.4, -0.1, 0.0);
        let mut f = BaseFilter::new(
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::repeat(0.01),
            Vector3::repeat(1.0),
        );
        let sigma = 0.05;
        for _ in 0..2000 {
            f.predict(&Vector3::zeros(), 0.005, 0.5);
            let z = truth + Vector3::new(gauss(&mut rng), gauss(&mut rng), gauss(&mut rng)) * sigma;
            assert!(f.update_velocity(&z, sigma * sigma, 1e9));
        }
        assert!((f.velocity() - truth).norm() < 0.02, "{}", f.velocity());
        assert!(f.P[(3, 3)] < sigma * sigma);
        assert!(f.is_finite() && f.P.cholesky().is_some());
    }

    #[test]
    fn an_outlier_is_gated_out() {
        let mut f = BaseFilter::new(
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::repeat(0.01),
            Vector3::repeat(0.01),
        );
        let before = f.clone();
        assert!(!f.update_velocity(&Vector3::new(1.0, 0.0, 0.0), 0.05 * 0.05, 16.27));
        assert_eq!(f, before);
        assert!(!f.update_height(0.5, 1e-4, 10.83));
        assert_eq!(f, before);
        assert!(f.update_height(0.005, 1e-4, 10.83));
        assert!(f.position().z > 0.0);
    }

    #[test]
    fn the_kalman_update_matches_the_textbook_formula() {
        // One velocity update against K = P H^T (H P H^T + R)^-1 computed with dense algebra.
        let mut f = BaseFilter::new(
            Vector3::new(1.0, 2.0, 0.9),
            Vector3::new(0.3, 0.0, 0.0),
            Vector3::new(0.2, 0.3, 0.05),
            Vector3::new(0.4, 0.5, 0.6),
        );
        f.predict(&Vector3::new(0.1, 0.2, -0.1), 0.01, 0.7); // correlates p and v
        let mut H = SMatrix::<f64, 3, 6>::zeros();
        for i in 0..3 {
            H[(i, 3 + i)] = 1.0;
        }
        let r = 0.01;
        let z = Vector3::new(0.35, 0.05, -0.02);
        let S = H * f.P * H.transpose() + Matrix3::identity() * r;
        let K = f.P * H.transpose() * S.try_inverse().unwrap();
        let x_ref = f.x + K * (z - H * f.x);
        let P_ref = (Matrix6::identity() - K * H) * f.P;
        assert!(f.update_velocity(&z, r, 1e9));
        assert!((f.x - x_ref).norm() < 1e-12);
        assert!((f.P - P_ref).norm() < 1e-12);
    }
}
