//! Assembly of the whole-body IK QP (paper Eq. 14) from the tasks of Table I.
//!
//! Every task is a least-squares term $\frac{\omega_i}{2}\|A_i \dot q - b_i\|^2$ with
//! $b_i = \dot x_{ref} + K_i (x_{ref} - x)$. The dense tasks (rows of Jacobians) are written into a
//! row-major task matrix; the joint-space tasks (posture, joint velocity, regularisation, swinging
//! wheel spin) are diagonal. Then
//! $$ H = \sum_i \omega_i A_i^\top A_i + D, \qquad g = -\sum_i \omega_i A_i^\top b_i - D t .$$
//! $H$ is accumulated over each row's non-zero columns only (a leg's rows touch the base and that
//! leg's joints), which is what keeps the build cheap on a 47-coordinate robot.

#![allow(non_snake_case)]

use hylo_robot::Placements;
use nalgebra::{DMatrix, DVector, Rotation3, Unit, UnitQuaternion, Vector3};

use super::model::{WholeBodyIkModel, COM_ROWS, PELVIS_ROWS, ROLLING_ROWS, ROWS_PER_LEG};
use super::targets::IkTargets;

/// The QP data of one tick, and the scratch to build it. Sized once.
#[derive(Clone, Debug)]
pub struct IkProblem {
    /// Hessian, nv×nv, column-major.
    pub h: DMatrix<f64>,
    /// Linear cost, nv.
    pub g: DVector<f64>,
    /// Equality rows (rolling constraints), m_eq×nv; unused rows are zero with zero right side.
    pub a_eq: DMatrix<f64>,
    /// Right side of the equalities.
    pub b_eq: DVector<f64>,
    /// Which equality rows are in use this tick.
    pub eq_active: Vec<bool>,
    /// Lower bounds on the velocity (joint position and velocity limits).
    pub lb: DVector<f64>,
    /// Upper bounds on the velocity.
    pub ub: DVector<f64>,
    /// Constant part of the cost, $\frac12\sum_i \omega_i\|b_i\|^2 + \dots$, so that the objective is
    /// the weighted task residual itself.
    pub cost_offset: f64,
    // --- scratch ---
    /// Dense task rows, row-major (`rows × nv`).
    pub(crate) task_a: Vec<f64>,
    pub(crate) task_b: Vec<f64>,
    pub(crate) task_w: Vec<f64>,
    /// Diagonal tasks: weight and target per coordinate.
    pub(crate) diag_w: Vec<f64>,
    pub(crate) diag_wt: Vec<f64>,
    pub(crate) jac6: DMatrix<f64>,
    pub(crate) jac3: DMatrix<f64>,
    pub(crate) nz: Vec<usize>,
}

impl IkProblem {
    /// Buffers for `model`.
    pub fn new(model: &WholeBodyIkModel) -> Self {
        let nv = model.nv;
        let rows = model.task_rows();
        let m_eq = model.eq_rows();
        Self {
            h: DMatrix::zeros(nv, nv),
            g: DVector::zeros(nv),
            a_eq: DMatrix::zeros(m_eq, nv),
            b_eq: DVector::zeros(m_eq),
            eq_active: vec![false; m_eq],
            lb: DVector::zeros(nv),
            ub: DVector::zeros(nv),
            cost_offset: 0.0,
            task_a: vec![0.0; rows * nv],
            task_b: vec![0.0; rows],
            task_w: vec![0.0; rows],
            diag_w: vec![0.0; nv],
            diag_wt: vec![0.0; nv],
            jac6: DMatrix::zeros(6, nv),
            jac3: DMatrix::zeros(3, nv),
            nz: vec![0; nv],
        }
    }

    /// The weighted task residual $\frac12 \dot q^\top H \dot q + g^\top \dot q + c$ of a velocity.
    ///
    /// # Allocation
    /// None.
    pub fn objective(&self, v: &[f64]) -> f64 {
        let n = v.len();
        let h = self.h.as_slice();
        let mut quad = 0.0;
        for j in 0..n {
            let col = &h[j * n..(j + 1) * n];
            let hv: f64 = col.iter().zip(v).map(|(a, b)| a * b).sum();
            quad += v[j] * hv;
        }
        let lin: f64 = self.g.iter().zip(v).map(|(a, b)| a * b).sum();
        0.5 * quad + lin + self.cost_offset
    }

    /// Largest violation of the active equalities (the rolling constraint residual) by `v`.
    pub fn equality_residual(&self, v: &[f64]) -> f64 {
        let mut worst: f64 = 0.0;
        for r in 0..self.a_eq.nrows() {
            if !self.eq_active[r] {
                continue;
            }
            let mut s = -self.b_eq[r];
            for (c, vc) in v.iter().enumerate() {
                s += self.a_eq[(r, c)] * vc;
            }
            worst = worst.max(s.abs());
        }
        worst
    }
}

/// Heading (world yaw) of a wheel's rolling direction $s \times n$, or `None` when the spin axis is
/// (nearly) along the normal.
pub(crate) fn wheel_forward(spin: &Vector3<f64>, normal: &Vector3<f64>) -> Option<Vector3<f64>> {
    let f = spin.cross(normal);
    let norm = f.norm();
    (norm > 1e-3).then(|| f / norm)
}

/// Wraps an angle to (−π, π].
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut w = a % two_pi;
    if w > std::f64::consts::PI {
        w -= two_pi;
    } else if w <= -std::f64::consts::PI {
        w += two_pi;
    }
    w
}

/// Builds the QP of one tick at the configuration of `fk` (paper Eq. 14, Table I).
///
/// `dt` is the control period (s): joint position limits become velocity bounds over it.
///
/// # Allocation
/// None.
pub fn build_ik_problem<P: Placements>(
    model: &WholeBodyIkModel,
    p: &mut IkProblem,
    fk: &P,
    targets: &IkTargets,
    dt: f64,
) {
    let nv = model.nv;
    let s = &model.settings;
    let q = fk.q();
    let r = model.wheel_radius;
    let rows = model.task_rows();
    // Task-space weights in the residual unit of `task_space_unit` (see its docs).
    let ts = 1.0 / (s.task_space_unit * s.task_space_unit);
    p.task_a.fill(0.0);
    p.cost_offset = 0.0;

    // --- CoM tracking (Table I, weight 1): J_c v = ċ_ref + K_c (c_ref − c)
    fk.com_jacobian(p.jac3.as_view_mut());
    let com = fk.com();
    for k in 0..COM_ROWS {
        copy_row(&p.jac3, k, &mut p.task_a[k * nv..(k + 1) * nv]);
        p.task_b[k] = targets.com_velocity[k] + s.com_gain * (targets.com_position[k] - com[k]);
        p.task_w[k] = ts * s.com_weight;
    }

    // --- Pelvis orientation (Table I, weight 1): J_ω v = ω_ref + K_o log(R_ref Rᵀ)
    let row0 = COM_ROWS;
    fk.frame_jacobian(model.pelvis, p.jac6.as_view_mut());
    let pelvis = fk.frame_pose(model.pelvis);
    let r_now = UnitQuaternion::from_rotation_matrix(&pelvis.rotation);
    let err = (targets.pelvis_orientation * r_now.inverse()).scaled_axis();
    for k in 0..PELVIS_ROWS {
        copy_row(
            &p.jac6,
            3 + k,
            &mut p.task_a[(row0 + k) * nv..(row0 + k + 1) * nv],
        );
        p.task_b[row0 + k] = targets.pelvis_angular_velocity[k] + s.pelvis_gain * err[k];
        p.task_w[row0 + k] = ts * s.pelvis_weight;
    }

    // --- Per leg: foot tracking, steering, upright; rolling constraints for supporting wheels
    p.a_eq.fill(0.0);
    p.b_eq.fill(0.0);
    p.eq_active.fill(false);
    for (i, leg) in model.legs.iter().enumerate() {
        let t = &targets.feet[i];
        let base = COM_ROWS + PELVIS_ROWS + ROWS_PER_LEG * i;
        fk.frame_jacobian(leg.hub, p.jac6.as_view_mut());
        let hub = fk.frame_pose(leg.hub);
        let p_hub = hub.translation.vector;
        // foot tracking: J_lin v = ṗ_ref + K_f (p_ref − p)
        for k in 0..3 {
            copy_row(
                &p.jac6,
                k,
                &mut p.task_a[(base + k) * nv..(base + k + 1) * nv],
            );
            p.task_b[base + k] = t.velocity[k] + s.foot_gain * (t.position[k] - p_hub[k]);
            p.task_w[base + k] = ts * s.foot_weight;
        }
        let n = t.ground_normal;
        let spin: Unit<Vector3<f64>> = fk.joint_axis(leg.wheel);
        let spin = spin.into_inner();
        // steering: nᵀ J_ω v = ψ̇_ref + K_s (ψ_ref − ψ); heading measured in the plane ⟂ n
        let steer_row = base + 3;
        let upright_row = base + 4;
        match wheel_forward(&spin, &n) {
            Some(f) => {
                let psi = heading_about(&f, &n);
                let e = wrap_angle(t.heading - psi);
                row_combination(
                    &p.jac6,
                    &[(3, n.x), (4, n.y), (5, n.z)],
                    row_mut(&mut p.task_a, nv, steer_row),
                );
                p.task_b[steer_row] = t.heading_rate + s.steering_gain * e;
                p.task_w[steer_row] = ts * s.steering_weight;
            }
            None => {
                p.task_w[steer_row] = 0.0;
                p.task_b[steer_row] = 0.0;
            }
        }
        // Wheel upright: the steering axis a along the ground normal n. It keeps the spin axis
        // parallel to the ground (no camber) and makes steering a pure change of heading; it also
        // fixes the one redundant direction of a leg whose three pitch joints would otherwise
        // drift. The tilt a × n is removed by the tangential angular velocity of the hub:
        //   t_kᵀ J_ω v = K_u t_kᵀ (a × n),  k = 1, 2, t_k ⟂ n.
        let a = fk.joint_axis(leg.steering).into_inner();
        let tilt = a.cross(&n);
        let (t1, t2) = tangent_basis(&n);
        for (k, tk) in [t1, t2].iter().enumerate() {
            let row = upright_row + k;
            row_combination(
                &p.jac6,
                &[(3, tk.x), (4, tk.y), (5, tk.z)],
                row_mut(&mut p.task_a, nv, row),
            );
            p.task_b[row] = s.upright_gain * tk.dot(&tilt);
            p.task_w[row] = ts * s.upright_weight;
        }

        if t.support {
            // Rolling without slip at the contact point c = p_hub − r n of the wheel (spin rate θ̇):
            //   v_c = v_hub + (ω_hub + θ̇ s) × (−r n) = 0 along f and l, with f = s×n/|s×n|, l = n×f:
            //   fᵀ J_lin − r lᵀ J_ω − r |s×n| e_θ = 0      (forward speed = spin × radius)
            //   lᵀ J_lin + r fᵀ J_ω              = 0      (no lateral slip)
            if let Some(f) = wheel_forward(&spin, &n) {
                let l = n.cross(&f);
                let e0 = ROLLING_ROWS * i;
                let sxn_norm = spin.cross(&n).norm();
                for c in 0..nv {
                    let lin = Vector3::new(p.jac6[(0, c)], p.jac6[(1, c)], p.jac6[(2, c)]);
                    let ang = Vector3::new(p.jac6[(3, c)], p.jac6[(4, c)], p.jac6[(5, c)]);
                    p.a_eq[(e0, c)] = f.dot(&lin) - r * l.dot(&ang);
                    p.a_eq[(e0 + 1, c)] = l.dot(&lin) + r * f.dot(&ang);
                }
                p.a_eq[(e0, leg.wheel_v)] -= r * sxn_norm;
                p.eq_active[e0] = true;
                p.eq_active[e0 + 1] = true;
            }
        }
    }

    // --- Diagonal tasks: joint velocity (0.1), upper-body posture (0.1), regularisation,
    //     swinging wheels spun up to their rolling speed.
    for i in 0..nv {
        p.diag_wt[i] = 0.0;
        p.diag_w[i] = if model.is_wheel[i] {
            0.0
        } else if i >= 6 {
            s.regularisation
                + if model.is_leg[i] {
                    s.leg_joint_velocity_weight
                } else {
                    s.joint_velocity_weight
                }
        } else {
            s.regularisation
        };
    }
    for (joints, weight) in [
        (&model.upper_body, s.posture_weight),
        (&model.leg_posture, s.leg_posture_weight),
    ] {
        for pj in joints {
            let target = s.posture_gain * (pj.position - q[pj.q_index]);
            p.diag_w[pj.v_index] += weight;
            p.diag_wt[pj.v_index] += weight * target;
            p.cost_offset += 0.5 * weight * target * target;
        }
    }
    // Wheel spin at the planned rolling speed: for a supporting wheel this agrees with the rolling
    // constraint (and keeps H strictly convex without biasing the spin); a swinging wheel is spun
    // up so that it touches down without slipping.
    for (i, leg) in model.legs.iter().enumerate() {
        let target = targets.feet[i].rolling_speed / r;
        p.diag_w[leg.wheel_v] += s.wheel_spin_weight;
        p.diag_wt[leg.wheel_v] += s.wheel_spin_weight * target;
        p.cost_offset += 0.5 * s.wheel_spin_weight * target * target;
    }

    // --- H = Σ w aᵀa + D, g = −Σ w a b − D t, over each row's non-zero columns (lower triangle,
    //     mirrored at the end).
    p.h.fill(0.0);
    p.g.fill(0.0);
    for k in 0..rows {
        let w = p.task_w[k];
        if w == 0.0 {
            continue;
        }
        let a = &p.task_a[k * nv..(k + 1) * nv];
        let b = p.task_b[k];
        let mut m = 0;
        for (c, &x) in a.iter().enumerate() {
            if x != 0.0 {
                p.nz[m] = c;
                m += 1;
            }
        }
        let nz = &p.nz[..m];
        for (jj, &cj) in nz.iter().enumerate() {
            let waj = w * a[cj];
            // g_j −= w a_j b
            p.g[cj] -= waj * b;
            let col = &mut p.h.as_mut_slice()[cj * nv..(cj + 1) * nv];
            for &ci in &nz[jj..] {
                // H_ij += w a_i a_j (i ≥ j)
                col[ci] += waj * a[ci];
            }
        }
        p.cost_offset += 0.5 * w * b * b;
    }
    for i in 0..nv {
        p.h[(i, i)] += p.diag_w[i];
        p.g[i] -= p.diag_wt[i];
    }
    for j in 0..nv {
        for i in (j + 1)..nv {
            p.h[(j, i)] = p.h[(i, j)];
        }
    }

    // --- Bounds: joint position limits over one tick, joint velocity limits (Table I).
    for i in 0..nv {
        let vmax = model.velocity_limit(i);
        let (mut lo, mut hi) = (-vmax, vmax);
        if i >= 6 {
            let qi = q[i + 1];
            let (ql, qu) = model.position_limits(i);
            if ql.is_finite() {
                lo = lo.max((ql + s.joint_limit_margin - qi) / dt);
            }
            if qu.is_finite() {
                hi = hi.min((qu - s.joint_limit_margin - qi) / dt);
            }
            // Outside its limits (or within the margin of both) a joint may only move back
            // inwards, at most at its velocity limit: keep lo ≤ hi.
            if lo > hi {
                let mid = 0.5 * (lo + hi);
                lo = mid.clamp(-vmax, vmax);
                hi = lo;
            }
        }
        p.lb[i] = lo;
        p.ub[i] = hi;
    }
}

/// Two unit vectors spanning the plane orthogonal to the unit vector `n` (x and y for n = z).
fn tangent_basis(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let seed = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let t1 = (seed - n * n.dot(&seed)).normalize();
    let t2 = n.cross(&t1);
    (t1, t2)
}

/// The world yaw of direction `f` seen along `n` (for n = z, the usual yaw).
fn heading_about(f: &Vector3<f64>, n: &Vector3<f64>) -> f64 {
    // Rotate n onto z, then read the yaw of f in that frame.
    let rot = Rotation3::rotation_between(n, &Vector3::z()).unwrap_or_else(Rotation3::identity);
    let g = rot * f;
    g.y.atan2(g.x)
}

fn copy_row(m: &DMatrix<f64>, r: usize, out: &mut [f64]) {
    for (c, o) in out.iter_mut().enumerate() {
        *o = m[(r, c)];
    }
}

fn row_mut(a: &mut [f64], nv: usize, r: usize) -> &mut [f64] {
    &mut a[r * nv..(r + 1) * nv]
}

/// out = Σ coef · m[row, :].
fn row_combination(m: &DMatrix<f64>, terms: &[(usize, f64)], out: &mut [f64]) {
    for (c, o) in out.iter_mut().enumerate() {
        let mut s = 0.0;
        for &(r, k) in terms {
            s += k * m[(r, c)];
        }
        *o = s;
    }
}
