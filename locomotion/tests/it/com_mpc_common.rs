//! Fixtures of the CoM MPC tests: Pholus-like stances, gaits written straight into a contact plan,
//! and a closed loop that tracks the MPC's reference perfectly (a kinematically controlled robot).
#![allow(dead_code)]

use hylo_dynamics::{ContactPlan, SupportPolygon};
use hylo_locomotion::com_mpc::{ComMpc, ComMpcRobot, ComMpcSettings, ComState, MpcReport};
use nalgebra::{Vector2, Vector3};

/// Nominal foot contact points of Pholus (LF, RF, LH, RH) about the pelvis (m).
pub const FEET: [(f64, f64); 4] = [(0.25, 0.22), (0.25, -0.22), (-0.25, 0.22), (-0.25, -0.22)];
/// Control period (s): 200 Hz.
pub const TICK: f64 = 0.005;

/// A gait: contact point and status of every leg at absolute time t.
pub trait Gait {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool);
}

/// Fills `plan` for the tick at time `t` (knot k at t + k dt).
pub fn fill_plan(plan: &mut ContactPlan, gait: &dyn Gait, t: f64) {
    for k in 0..plan.n_knots() {
        let tk = t + plan.knot_time(k);
        for leg in 0..plan.n_legs() {
            let (p, c) = gait.foot(leg, tk);
            plan.set(k, leg, p, c);
        }
    }
}

/// All four feet still, centred at `centre`.
pub struct Stand {
    pub centre: Vector2<f64>,
    pub feet: [(f64, f64); 4],
}

impl Gait for Stand {
    fn foot(&self, leg: usize, _t: f64) -> (Vector3<f64>, bool) {
        let (x, y) = self.feet[leg];
        (
            Vector3::new(self.centre.x + x, self.centre.y + y, 0.0),
            true,
        )
    }
}

/// Driving (paper Eq. 4 with ω = 0): all feet roll at `velocity`.
pub struct Drive {
    pub velocity: Vector2<f64>,
}

impl Gait for Drive {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        let (x, y) = FEET[leg];
        (
            Vector3::new(x + self.velocity.x * t, y + self.velocity.y * t, 0.0),
            true,
        )
    }
}

/// Driving on a circle (paper Eq. 4): the pelvis moves at `speed` along a circle of `radius` about
/// the origin's left, turning with it (yaw rate speed / radius, counter-clockwise); the feet keep
/// their places about the pelvis. Pelvis at (0, 0), heading +x, at t = 0.
pub struct Turn {
    pub speed: f64,
    pub radius: f64,
}

impl Turn {
    /// Pelvis position and yaw at time t.
    pub fn pose(&self, t: f64) -> (Vector2<f64>, f64) {
        let yaw = self.speed / self.radius * t;
        (
            Vector2::new(self.radius * yaw.sin(), self.radius * (1.0 - yaw.cos())),
            yaw,
        )
    }

    /// The CoM state of steady turning at t = 0: on the circle, its speed along +x, the
    /// centripetal acceleration toward +y.
    pub fn start(&self, height: f64) -> ComState {
        ComState {
            position: Vector3::new(0.0, 0.0, height),
            velocity: Vector3::new(self.speed, 0.0, 0.0),
            acceleration: Vector3::new(0.0, self.speed * self.speed / self.radius, 0.0),
        }
    }
}

impl Gait for Turn {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        let (p, yaw) = self.pose(t);
        let (x, y) = FEET[leg];
        let (s, c) = yaw.sin_cos();
        (
            Vector3::new(p.x + c * x - s * y, p.y + s * x + c * y, 0.0),
            true,
        )
    }
}

/// Static walking (paper Eqs. 5-6), lift sequence LF → RH → RF → LH: each leg swings for `t_swing`
/// once per cycle of 4 `t_swing` + 4 `t_double` and moves `step` forward; the others stand still
/// (triangle support while one swings, the full rectangle in between).
pub struct Walk {
    pub step: f64,
    pub t_swing: f64,
    pub t_double: f64,
    /// Time of the first lift-off.
    pub start: f64,
}

impl Walk {
    fn slot(&self) -> f64 {
        self.t_swing + self.t_double
    }
}

impl Gait for Walk {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        // order in the cycle: LF(0) → RH(3) → RF(1) → LH(2)
        let order = [0usize, 2, 3, 1][leg];
        let cycle = 4.0 * self.slot();
        let lift = self.start + order as f64 * self.slot();
        let (x, y) = FEET[leg];
        if t < lift {
            return (Vector3::new(x, y, 0.0), true);
        }
        let n_done = ((t - lift) / cycle).floor();
        let phase = t - lift - n_done * cycle;
        let (progress, swing) = if phase < self.t_swing {
            (phase / self.t_swing, true)
        } else {
            (1.0, false)
        };
        let fx = x + self.step * (n_done + progress);
        let lift_h = if swing {
            0.05 * (std::f64::consts::PI * progress).sin()
        } else {
            0.0
        };
        (Vector3::new(fx, y, lift_h), !swing)
    }
}

/// The robot of these tests: four legs, the CoM 0.9 m above the feet.
pub const QUADRUPED: ComMpcRobot = ComMpcRobot {
    n_legs: 4,
    nominal_height: 0.9,
};

/// Builds an MPC for `settings` and its plan.
pub fn mpc(settings: ComMpcSettings) -> (ComMpc, ContactPlan) {
    let mpc = ComMpc::new(QUADRUPED, settings).expect("valid settings");
    let plan = mpc.model().contact_plan_template();
    (mpc, plan)
}

/// One logged tick.
#[derive(Clone, Debug)]
pub struct Logged {
    pub t: f64,
    pub state: ComState,
    pub jerk: Vector3<f64>,
    pub report: MpcReport,
}

/// Closed loop over `duration` at 200 Hz from `start`: the robot tracks the reference exactly, so
/// the next measured state is the reference sampled one tick later. Logs every tick.
pub fn run(
    mpc: &mut ComMpc,
    plan: &mut ContactPlan,
    gait: &dyn Gait,
    start: ComState,
    duration: f64,
) -> Vec<Logged> {
    let mut state = start;
    let mut log = Vec::new();
    let ticks = (duration / TICK).round() as usize;
    for i in 0..ticks {
        let t = i as f64 * TICK;
        fill_plan(plan, gait, t);
        let out = mpc.step(t, &state, plan).expect("valid input");
        let here = out.trajectory.sample(t);
        log.push(Logged {
            t,
            state: here.state,
            jerk: here.jerk,
            report: out.report.clone(),
        });
        state = out.trajectory.sample(t + TICK).state;
    }
    log
}

/// The support polygon of the gait at time t.
pub fn polygon_at(gait: &dyn Gait, t: f64) -> SupportPolygon {
    let mut p = SupportPolygon::with_capacity(4);
    let mut pts = [Vector3::zeros(); 4];
    let mut c = [false; 4];
    for leg in 0..4 {
        (pts[leg], c[leg]) = gait.foot(leg, t);
    }
    p.set_contacts(&pts, &c);
    p
}
