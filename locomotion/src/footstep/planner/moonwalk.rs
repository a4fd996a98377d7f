//! Moonwalk (paper Eq. 9): each foot swings forward by the stride and rolls back to where it
//! lifted off over $T_{sw}$, so that $\int_t^{t+T}\dot{\mathbf r}_i\,dt = 0$ and the robot stays
//! in place. The swings run on the walking gait's clock (`walking.rs`).

use super::super::command::Twist;
use super::super::geometry::smooth_step;
use super::leg::Leg;
use super::HybridPlanner;
use nalgebra::{Vector2, Vector3};

impl HybridPlanner {
    /// The moonwalk's stride in the world frame for a commanded `twist`: its linear velocity
    /// over one gait period, at most the maximum stride, turned by the heading.
    pub(super) fn moonwalk_stride(&self, twist: &Twist) -> Vector2<f64> {
        let s = &self.settings;
        let sv = Vector2::new(twist.vx, twist.vy) * (s.swing_time + s.stance_time);
        let sv = if sv.norm() > s.max_stride {
            sv * (s.max_stride / sv.norm())
        } else {
            sv
        };
        let (sn, cs) = self.pose.theta.sin_cos();
        Vector2::new(cs * sv.x - sn * sv.y, sn * sv.x + cs * sv.y)
    }
}

impl Leg {
    /// Moonwalk support at `t`: rolls back from the foothold to the lift-off place over
    /// `swing_time` (Eq. 9), then stands there.
    pub(super) fn roll_back(&mut self, t: f64, swing_time: f64) {
        let k = ((t - self.step.roll_back_t0) / swing_time).clamp(0.0, 1.0);
        let (sk, dsk, _) = smooth_step(k);
        let d = self.step.xy_lo - self.step.xy_to;
        let xy = self.step.xy_to + d * sk;
        let vxy = d * (dsk / swing_time);
        self.pos = Vector3::new(xy.x, xy.y, self.support_z);
        self.vel = Vector3::new(vxy.x, vxy.y, 0.0);
        if k >= 1.0 {
            self.step.rolling_back = false;
            self.pos = Vector3::new(self.step.xy_lo.x, self.step.xy_lo.y, self.support_z);
            self.vel = Vector3::zeros();
        }
    }
}
