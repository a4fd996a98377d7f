//! Condensed prediction matrices of the jerk model over a horizon (paper Eq. 12 stacked).
//!
//! Stacking Eq. 12 over $N$ knot intervals expresses the states at knots $1..N$ as affine functions
//! of the initial state $\mathbf X^0$ and the jerks $\mathbf U = (\dddot C^0, \dots, \dddot C^{N-1})$:
//!
//! $$\mathbf C = \mathbf P_{ps}\mathbf X^0 + \mathbf P_{pu}\mathbf U,\quad
//! \dot{\mathbf C} = \mathbf P_{vs}\mathbf X^0 + \mathbf P_{vu}\mathbf U,\quad
//! \ddot{\mathbf C} = \mathbf P_{as}\mathbf X^0 + \mathbf P_{au}\mathbf U,$$
//!
//! with $\mathbf P_{\cdot s} \in \mathbb R^{N\times 3}$ and lower-triangular
//! $\mathbf P_{\cdot u} \in \mathbb R^{N\times N}$ (row $i$ is knot $i + 1$). With the cart-table
//! parameter $K_k$ of each knot (paper Eq. 11), the ZMP follows as
//! $\mathbf Z = \mathbf P_{zs}\mathbf X^0 + \mathbf P_{zu}\mathbf U$,
//! $\mathbf P_{z\cdot} = \mathbf P_{p\cdot} - \operatorname{diag}(K)\,\mathbf P_{a\cdot}$.

use nalgebra::DMatrix;

use crate::jerk_model::{propagate, AxisState, JerkModel};

/// The condensed prediction matrices of one axis over `n` knot intervals.
///
/// # Allocation
/// [`Prediction::new`] allocates the six matrices; [`Prediction::zmp_into`] writes into buffers the
/// caller allocated once.
#[derive(Clone, Debug, PartialEq)]
pub struct Prediction {
    model: JerkModel,
    n: usize,
    pos_from_state: DMatrix<f64>,
    pos_from_jerk: DMatrix<f64>,
    vel_from_state: DMatrix<f64>,
    vel_from_jerk: DMatrix<f64>,
    acc_from_state: DMatrix<f64>,
    acc_from_jerk: DMatrix<f64>,
}

impl Prediction {
    /// The matrices of `model` over `n` knot intervals (knots `1..=n`).
    pub fn new(model: &JerkModel, n: usize) -> Self {
        let mut p = Self {
            model: *model,
            n,
            pos_from_state: DMatrix::zeros(n, 3),
            pos_from_jerk: DMatrix::zeros(n, n),
            vel_from_state: DMatrix::zeros(n, 3),
            vel_from_jerk: DMatrix::zeros(n, n),
            acc_from_state: DMatrix::zeros(n, 3),
            acc_from_jerk: DMatrix::zeros(n, n),
        };
        // Free response: X^k = A^k X^0, column s of A^k is the response to the unit state e_s.
        let a = model.a();
        let mut a_pow = *a;
        for k in 0..n {
            for s in 0..3 {
                p.pos_from_state[(k, s)] = a_pow[(0, s)];
                p.vel_from_state[(k, s)] = a_pow[(1, s)];
                p.acc_from_state[(k, s)] = a_pow[(2, s)];
            }
            a_pow = a * a_pow;
        }
        // Forced response: the jerk of interval j reaches knot k > j as A^{k-1-j} B, which depends
        // on k - j only (Toeplitz).
        let mut resp = *model.b();
        for lag in 0..n {
            for j in 0..n - lag {
                let k = j + lag;
                p.pos_from_jerk[(k, j)] = resp[0];
                p.vel_from_jerk[(k, j)] = resp[1];
                p.acc_from_jerk[(k, j)] = resp[2];
            }
            resp = a * resp;
        }
        p
    }

    /// Number of knot intervals $N$.
    pub fn horizon(&self) -> usize {
        self.n
    }

    /// The jerk model the matrices were built from.
    pub fn model(&self) -> &JerkModel {
        &self.model
    }

    /// $\mathbf P_{ps}$ ($N\times 3$): knot positions from the initial state.
    pub fn pos_from_state(&self) -> &DMatrix<f64> {
        &self.pos_from_state
    }

    /// $\mathbf P_{pu}$ ($N\times N$, lower triangular): knot positions from the jerks.
    pub fn pos_from_jerk(&self) -> &DMatrix<f64> {
        &self.pos_from_jerk
    }

    /// $\mathbf P_{vs}$ ($N\times 3$): knot velocities from the initial state.
    pub fn vel_from_state(&self) -> &DMatrix<f64> {
        &self.vel_from_state
    }

    /// $\mathbf P_{vu}$ ($N\times N$): knot velocities from the jerks.
    pub fn vel_from_jerk(&self) -> &DMatrix<f64> {
        &self.vel_from_jerk
    }

    /// $\mathbf P_{as}$ ($N\times 3$): knot accelerations from the initial state.
    pub fn acc_from_state(&self) -> &DMatrix<f64> {
        &self.acc_from_state
    }

    /// $\mathbf P_{au}$ ($N\times N$): knot accelerations from the jerks.
    pub fn acc_from_jerk(&self) -> &DMatrix<f64> {
        &self.acc_from_jerk
    }

    /// ZMP prediction matrices for the per-knot cart-table parameters `k` (paper Eq. 11):
    /// $\mathbf P_{zs} = \mathbf P_{ps} - \operatorname{diag}(K)\mathbf P_{as}$ into `zmp_from_state`
    /// ($N\times 3$) and $\mathbf P_{zu} = \mathbf P_{pu} - \operatorname{diag}(K)\mathbf P_{au}$ into
    /// `zmp_from_jerk` ($N\times N$).
    ///
    /// `k[i]` is $K$ at knot $i + 1$ (s²), length $N$.
    ///
    /// # Panics
    /// If a length does not match the horizon.
    ///
    /// # Allocation
    /// None.
    pub fn zmp_into(
        &self,
        k: &[f64],
        zmp_from_state: &mut DMatrix<f64>,
        zmp_from_jerk: &mut DMatrix<f64>,
    ) {
        let n = self.n;
        assert_eq!(k.len(), n, "one K per knot 1..=N");
        assert_eq!(zmp_from_state.shape(), (n, 3));
        assert_eq!(zmp_from_jerk.shape(), (n, n));
        for s in 0..3 {
            for i in 0..n {
                // P_zs = P_ps − K P_as
                zmp_from_state[(i, s)] =
                    self.pos_from_state[(i, s)] - k[i] * self.acc_from_state[(i, s)];
            }
        }
        for j in 0..n {
            for i in 0..n {
                // P_zu = P_pu − K P_au (zero above the diagonal)
                zmp_from_jerk[(i, j)] =
                    self.pos_from_jerk[(i, j)] - k[i] * self.acc_from_jerk[(i, j)];
            }
        }
    }

    /// The states at knots `0..=N` for the initial state `x0` and the jerks `jerks` (length $N$),
    /// by Eq. 12 applied knot by knot, into `out` (length $N + 1$, `out[0] = x0`).
    ///
    /// # Panics
    /// If a length does not match the horizon. Allocation: none.
    pub fn rollout(&self, x0: &AxisState, jerks: &[f64], out: &mut [AxisState]) {
        assert_eq!(jerks.len(), self.n);
        assert_eq!(out.len(), self.n + 1);
        out[0] = *x0;
        let dt = self.model.dt();
        for (j, &u) in jerks.iter().enumerate() {
            // X^{j+1} = A X^j + B u_j (paper Eq. 12), written out
            out[j + 1] = propagate(&out[j], u, dt);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DVector, Vector3};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn condensed_matches_rollout() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for n in [0usize, 1, 2, 5, 16, 30] {
            let m = JerkModel::new(0.07).unwrap();
            let p = Prediction::new(&m, n);
            let x0 = Vector3::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0), 0.3);
            let u = DVector::from_fn(n, |_, _| rng.gen_range(-5.0..5.0));
            let mut states = vec![Vector3::zeros(); n + 1];
            p.rollout(&x0, u.as_slice(), &mut states);
            let c = p.pos_from_state() * x0 + p.pos_from_jerk() * &u;
            let v = p.vel_from_state() * x0 + p.vel_from_jerk() * &u;
            let a = p.acc_from_state() * x0 + p.acc_from_jerk() * &u;
            for k in 0..n {
                let tol = 1e-12 * (1.0 + states[k + 1].norm());
                assert!((c[k] - states[k + 1][0]).abs() < tol);
                assert!((v[k] - states[k + 1][1]).abs() < tol);
                assert!((a[k] - states[k + 1][2]).abs() < tol);
            }
            // ZMP prediction against Z = C − K C̈ on the rollout
            let ks: Vec<f64> = (0..n).map(|_| rng.gen_range(0.05..0.12)).collect();
            let mut zs = DMatrix::zeros(n, 3);
            let mut zu = DMatrix::zeros(n, n);
            p.zmp_into(&ks, &mut zs, &mut zu);
            let z = &zs * x0 + &zu * &u;
            for k in 0..n {
                let expect = states[k + 1][0] - ks[k] * states[k + 1][2];
                assert!((z[k] - expect).abs() < 1e-12 * (1.0 + expect.abs()));
            }
        }
    }
}
