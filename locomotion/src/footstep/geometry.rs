//! Small kinematic kernels of the planner: planar poses moved by a constant twist, the smooth
//! quintic step used for every vertical and swing profile, and angle helpers.

use super::command::Twist;
use nalgebra::Vector2;
use std::f64::consts::PI;

/// Planar pose of the virtual centre: position (m) and yaw θ (rad), world frame.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Pose2 {
    /// Position (x, y).
    pub p: Vector2<f64>,
    /// Yaw.
    pub theta: f64,
}

impl Pose2 {
    /// The pose after moving for `tau` seconds with the constant heading-frame twist `xi`: the
    /// exact SE(2) exponential (a straight line or a circular arc).
    #[inline]
    pub fn moved(&self, xi: &Twist, tau: f64) -> Pose2 {
        let dth = xi.omega * tau;
        let (a, b) = if dth.abs() < 1e-3 {
            // tau sin(x)/x and tau (1 - cos x)/x by their series (no cancellation), x = ω tau.
            let x2 = dth * dth;
            (
                tau * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0)),
                tau * dth * 0.5 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0)),
            )
        } else {
            (dth.sin() / xi.omega, (1.0 - dth.cos()) / xi.omega)
        };
        // Displacement in the heading frame, then rotated into the world.
        let dx = a * xi.vx - b * xi.vy;
        let dy = b * xi.vx + a * xi.vy;
        let (s, c) = self.theta.sin_cos();
        Pose2 {
            p: self.p + Vector2::new(c * dx - s * dy, s * dx + c * dy),
            theta: self.theta + dth,
        }
    }

    /// A point given in this pose's frame, in the world.
    #[inline]
    pub fn transform(&self, l: &Vector2<f64>) -> Vector2<f64> {
        let (s, c) = self.theta.sin_cos();
        self.p + Vector2::new(c * l.x - s * l.y, s * l.x + c * l.y)
    }

    /// A world point in this pose's frame.
    #[inline]
    pub fn inverse_transform(&self, q: &Vector2<f64>) -> Vector2<f64> {
        let (s, c) = self.theta.sin_cos();
        let d = q - self.p;
        Vector2::new(c * d.x + s * d.y, -s * d.x + c * d.y)
    }
}

/// World-frame velocity of a point at `l` (heading frame) on a body with pose yaw `theta` moving
/// with `xi`, plus its own velocity `l_dot` in the heading frame: paper Eq. 4,
/// $\dot{\mathbf r}_i = \dot{\mathbf r}_0 + \omega \times \mathbf l_i + \dot{\mathbf l}_i$.
#[inline]
pub fn point_velocity(
    theta: f64,
    xi: &Twist,
    l: &Vector2<f64>,
    l_dot: &Vector2<f64>,
) -> Vector2<f64> {
    let vx = xi.vx - xi.omega * l.y + l_dot.x;
    let vy = xi.vy + xi.omega * l.x + l_dot.y;
    let (s, c) = theta.sin_cos();
    Vector2::new(c * vx - s * vy, s * vx + c * vy)
}

/// Quintic smooth step $s(u) = 10u^3 - 15u^4 + 6u^5$ on [0, 1] with its first two derivatives;
/// zero velocity and acceleration at both ends, peak slope 15/8 at u = 1/2.
#[inline]
pub fn smooth_step(u: f64) -> (f64, f64, f64) {
    if u <= 0.0 {
        return (0.0, 0.0, 0.0);
    }
    if u >= 1.0 {
        return (1.0, 0.0, 0.0);
    }
    let u2 = u * u;
    let u3 = u2 * u;
    (
        u3 * (10.0 - 15.0 * u + 6.0 * u2),
        30.0 * u2 * (1.0 - 2.0 * u + u2),
        60.0 * u * (1.0 - 3.0 * u + 2.0 * u2),
    )
}

/// Peak slope of [`smooth_step`].
pub const SMOOTH_STEP_PEAK_SLOPE: f64 = 1.875;

/// Shortest time in which a [`smooth_step`] covers `dz` without exceeding `v_max`: the lift time
/// $T_{lf}$ of paper Eq. 7 for our polynomial profile $f(t)$, $T_{lf} = \frac{15}{8}\,\Delta H /
/// \dot r^z_{max}$ (the paper's $\Delta H / \dot r^z_{max}$ is that of a constant-speed lift).
#[inline]
pub fn lift_time(dz: f64, v_max: f64) -> f64 {
    SMOOTH_STEP_PEAK_SLOPE * dz.abs() / v_max
}

/// A smooth vertical move from `z0` by `dz` over `[t0, t0 + duration]`.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Move {
    /// Start time (s).
    pub t0: f64,
    /// Duration (s), positive.
    pub duration: f64,
    /// Height change (m).
    pub dz: f64,
}

impl Move {
    /// End time.
    #[inline]
    pub fn t1(&self) -> f64 {
        self.t0 + self.duration
    }

    /// Contribution (height offset, velocity) at time `t`.
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64) {
        let (s, ds, _) = smooth_step((t - self.t0) / self.duration);
        (self.dz * s, self.dz * ds / self.duration)
    }
}

/// Wraps an angle into (−π, π].
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    let mut x = a % (2.0 * PI);
    if x > PI {
        x -= 2.0 * PI;
    } else if x <= -PI {
        x += 2.0 * PI;
    }
    x
}

/// Of the two headings `dir` and `dir + π` that roll a wheel along direction `dir` (forward or in
/// reverse), the one closest to `current`, as a continuous angle near `current`.
#[inline]
pub fn equivalent_heading(current: f64, dir: f64) -> f64 {
    let mut d = wrap_pi(dir - current);
    if d > 0.5 * PI {
        d -= PI;
    } else if d < -0.5 * PI {
        d += PI;
    }
    current + d
}

/// Body-relative steering angle beyond which [`steering_goal`] reverses the spin instead (rad):
/// 90° plus a hysteresis of 20°, so that a wheel near ±90° does not flip back and forth.
pub const REVERSE_ABOVE: f64 = 0.5 * PI + 0.35;

/// The heading a wheel steers to for rolling along `dir`, given its `current` heading and the
/// body's yaw `body`: the equivalent heading nearest `current` (the spin reverses rather than
/// steering by more than 90°), unless that lies more than [`REVERSE_ABOVE`] from the body's
/// forward axis, where the ankle-yaw range would run out as the body turns: then the other one
/// (nearer the body's axis). A continuous angle near `current`.
#[inline]
pub fn steering_goal(current: f64, dir: f64, body: f64) -> f64 {
    let near = equivalent_heading(current, dir);
    if wrap_pi(near - body).abs() <= REVERSE_ABOVE {
        return near;
    }
    let other = near + PI;
    let alt = near - PI;
    if (other - current).abs() <= (alt - current).abs() {
        other
    } else {
        alt
    }
}

/// Distance covered in `t` seconds by a speed that starts at `v0` and moves toward `v1` at rate
/// `a` (> 0), then stays at `v1`.
#[inline]
pub fn ramp_distance(v0: f64, v1: f64, a: f64, t: f64) -> f64 {
    let tr = (v1 - v0).abs() / a;
    if t <= tr {
        let sgn = if v1 >= v0 { 1.0 } else { -1.0 };
        v0 * t + 0.5 * sgn * a * t * t
    } else {
        0.5 * (v0 + v1) * tr + v1 * (t - tr)
    }
}

/// Speed after `t` seconds of the ramp of [`ramp_distance`].
#[inline]
pub fn ramp_speed(v0: f64, v1: f64, a: f64, t: f64) -> f64 {
    let dv = (a * t.max(0.0)).min((v1 - v0).abs());
    if v1 >= v0 {
        v0 + dv
    } else {
        v0 - dv
    }
}

/// Time at which the ramp of [`ramp_distance`] has covered `d` (≥ 0); infinite if never.
#[inline]
pub fn ramp_time(v0: f64, v1: f64, a: f64, d: f64) -> f64 {
    if d <= 0.0 {
        return 0.0;
    }
    let tr = (v1 - v0).abs() / a;
    let dr = 0.5 * (v0 + v1) * tr;
    if d <= dr {
        let sgn = if v1 >= v0 { 1.0 } else { -1.0 };
        let sa = sgn * a;
        // v0 t + sa t²/2 = d.
        if sa.abs() < 1e-12 {
            return d / v0.max(1e-12);
        }
        let disc = v0 * v0 + 2.0 * sa * d;
        if disc < 0.0 {
            return f64::INFINITY;
        }
        (-v0 + disc.sqrt()) / sa
    } else if v1 > 1e-12 {
        tr + (d - dr) / v1
    } else {
        f64::INFINITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponential_matches_integration() {
        let xi = Twist::new(0.4, -0.1, 0.7);
        let p0 = Pose2 {
            p: Vector2::new(1.0, 2.0),
            theta: 0.3,
        };
        let mut p = p0;
        let n = 10_000;
        for _ in 0..n {
            p = p.moved(&xi, 2.0 / n as f64);
        }
        let q = p0.moved(&xi, 2.0);
        assert!((p.p - q.p).norm() < 1e-9 && (p.theta - q.theta).abs() < 1e-12);
        let straight = p0.moved(&Twist::new(1.0, 0.0, 0.0), 1.0);
        assert!((straight.p - Vector2::new(1.0 + 0.3f64.cos(), 2.0 + 0.3f64.sin())).norm() < 1e-12);
    }

    #[test]
    fn smooth_step_peak_and_ends() {
        let (s, ds, _) = smooth_step(0.5);
        assert!((s - 0.5).abs() < 1e-15 && (ds - 1.875).abs() < 1e-15);
        assert_eq!(smooth_step(1.0).0, 1.0);
    }

    #[test]
    fn headings_never_turn_more_than_90_degrees() {
        for k in 0..100 {
            let cur = -7.0 + 0.14 * k as f64;
            for j in 0..50 {
                let dir = -4.0 + 0.16 * j as f64;
                let h = equivalent_heading(cur, dir);
                assert!((h - cur).abs() <= 0.5 * PI + 1e-12);
                assert!(wrap_pi(2.0 * (h - dir)).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn ramp_inverse() {
        for &(v0, v1) in &[(0.0, 0.3), (0.5, 0.1), (0.2, 0.2)] {
            for k in 1..50 {
                let t = 0.05 * k as f64;
                let d = ramp_distance(v0, v1, 0.5, t);
                assert!(
                    (ramp_time(v0, v1, 0.5, d) - t).abs() < 1e-9,
                    "{v0} {v1} {t}"
                );
            }
        }
        assert!(ramp_time(0.5, 0.0, 1.0, 1.0).is_infinite());
    }
}
