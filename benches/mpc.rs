//! CoM MPC latency: one control tick (build the QP from the contact plan and the CoM state, solve it
//! warm-started, roll out the trajectory, fill the report), at production size (Pholus: 4 legs,
//! dt = 0.1 s, horizon 1.6 s: 32 variables, 64 constraint rows), for driving and walking contacts,
//! with and without hard ZMP constraints, and stepping onto a brick (K changing every tick).
//!
//! Fixtures (plans, states) come from a closed-loop run recorded before timing; the timed closure
//! replays them tick after tick, so the solver is warm-started from the previous tick exactly as on
//! the robot. `cargo bench --bench mpc`.

use criterion::{criterion_group, criterion_main, Criterion};
use hylo_dynamics::ContactPlan;
use hylo_locomotion::com_mpc::{ComMpc, ComMpcRobot, ComMpcSettings, ComState, StateFeedback};
use nalgebra::Vector3;
use std::hint::black_box;

const TICK: f64 = 0.005;
const FEET: [(f64, f64); 4] = [(0.25, 0.22), (0.25, -0.22), (-0.25, 0.22), (-0.25, -0.22)];
/// Four legs, the CoM 0.9 m above the feet.
const ROBOT: ComMpcRobot = ComMpcRobot {
    n_legs: 4,
    nominal_height: 0.9,
};

/// Contact point and status of `leg` at time `t`.
type Gait = fn(usize, f64) -> (Vector3<f64>, bool);

fn driving(leg: usize, t: f64) -> (Vector3<f64>, bool) {
    let (x, y) = FEET[leg];
    (Vector3::new(x + 0.5 * t, y + 0.1 * t, 0.0), true)
}

/// Static walk LF → RH → RF → LH, swing 0.4 s, four-leg support 0.2 s, 0.3 m steps.
fn walking(leg: usize, t: f64) -> (Vector3<f64>, bool) {
    let (x, y) = FEET[leg];
    let slot = 0.6;
    let lift = 0.5 + [0.0, 2.0, 3.0, 1.0][leg] * slot;
    if t < lift {
        return (Vector3::new(x, y, 0.0), true);
    }
    let cycles = ((t - lift) / (4.0 * slot)).floor();
    let phase = t - lift - cycles * 4.0 * slot;
    let (s, swing) = if phase < 0.4 {
        (phase / 0.4, true)
    } else {
        (1.0, false)
    };
    (
        Vector3::new(x + 0.3 * (cycles + s), y, if swing { 0.05 } else { 0.0 }),
        !swing,
    )
}

/// Driving at 0.2 m/s while each leg in turn steps up 15 cm: the height profile and K change.
fn brick(leg: usize, t: f64) -> (Vector3<f64>, bool) {
    let (x, y) = FEET[leg];
    let lift = 0.5 + 0.6 * leg as f64;
    let swing = (lift..lift + 0.4).contains(&t);
    let z = if t >= lift + 0.4 {
        0.15
    } else if swing {
        0.2
    } else {
        0.0
    };
    (Vector3::new(x + 0.2 * t, y, z), !swing)
}

struct Fixture {
    mpc: ComMpc,
    plans: Vec<ContactPlan>,
    states: Vec<ComState>,
    next: usize,
    time: f64,
}

/// Records `ticks` closed-loop ticks of `gait`, then builds a fresh MPC (same settings, measured
/// feedback) that replays them, warmed up by one pass.
fn fixture(gait: Gait, hard: bool, ticks: usize) -> Fixture {
    let settings = ComMpcSettings {
        hard_constraints: hard,
        feedback: StateFeedback::Measured,
        ..Default::default()
    };
    let mut mpc = ComMpc::new(ROBOT, settings.clone()).unwrap();
    let mut plan = mpc.model().contact_plan_template();
    let mut state = ComState::at_rest(Vector3::new(0.0, 0.0, 0.9));
    let (mut plans, mut states) = (Vec::new(), Vec::new());
    for i in 0..ticks {
        let t = i as f64 * TICK;
        for k in 0..plan.n_knots() {
            for leg in 0..4 {
                let (p, c) = gait(leg, t + plan.knot_time(k));
                plan.set(k, leg, p, c);
            }
        }
        plans.push(plan.clone());
        states.push(state);
        state = mpc
            .step(t, &state, &plan)
            .unwrap()
            .trajectory
            .sample(t + TICK)
            .state;
    }
    let mut f = Fixture {
        mpc: ComMpc::new(ROBOT, settings).unwrap(),
        plans,
        states,
        next: 0,
        time: 0.0,
    };
    for _ in 0..ticks {
        f.tick();
    }
    f
}

impl Fixture {
    fn tick(&mut self) -> f64 {
        let i = self.next;
        self.next = (i + 1) % self.plans.len();
        self.time += TICK;
        let out = self
            .mpc
            .step(self.time, &self.states[i], &self.plans[i])
            .unwrap();
        out.trajectory.sample(self.time + TICK).state.position.x + out.report.min_margin()
    }
}

fn mpc_tick(c: &mut Criterion) {
    let mut group = c.benchmark_group("mpc_tick");
    for (name, gait, ticks) in [
        ("driving", driving as Gait, 400),
        ("walking", walking as Gait, 480),
        ("brick", brick as Gait, 600),
    ] {
        for hard in [false, true] {
            let mut f = fixture(gait, hard, ticks);
            let label = format!("{name}/{}", if hard { "hard" } else { "soft" });
            group.bench_function(label, |b| b.iter(|| black_box(f.tick())));
        }
    }
    group.finish();
}

criterion_group!(benches, mpc_tick);
criterion_main!(benches);
