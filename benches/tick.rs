//! Controller tick latency (issue 6): the whole `Controller::tick` on Pholus with the generated
//! kinematics, and its stages — planner, kinematics update, CoM MPC, IK build (targets + QP
//! assembly), IK solve (QP update + warm-started solve + checks) — for driving, walking and
//! thin-plane crossing, and the bound's crossing a pair at a time.
//!
//! Every timed tick is a real, warm tick along a realistic trajectory: each mode runs open loop
//! ([`hylo::open_loop`]: the measured state is the commanded one) and keeps running inside the
//! benchmark, tick after tick, so that the planner's gait, the MPC's and the IK's warm starts
//! evolve as on the robot. Drive: straight at 0.4 m/s and turning, in a 12 s cycle. Walk: 0.1 m/s.
//! Crossing: 0.15 m/s, one 10 cm thin plane after another on the left (drive up, step the left
//! legs over, drive on). Bound: 0.1 m/s, one 5 cm plane across both sides after another (the
//! front pair lifts over it, then the hind pair: a line support). Each run starts 3 s into its mode (1 s standing, 2 s of the mode).
//!
//! * `tick_<mode>/whole`: `Controller::tick`;
//! * `tick_<mode>/<stage>`: the stage's share of real ticks, timed inside the tick by
//!   `Controller::tick_observed` (a clock read after each stage). A stage benchmark still runs whole
//!   ticks, so its measurement and warm-up times are scaled down by the stage's share, measured
//!   beforehand, to keep each near the whole tick's wall time.
//!
//! Before the criterion runs, a summary per mode (median and p99 of the whole tick and median of
//! each stage over 4,000 ticks, mean MPC and IK iterations, ticks with a leg in the air) goes to
//! standard error.
//!
//! Run: `cargo bench --bench tick` (a filter such as `-- tick_walk` selects).

use std::time::Duration;

use criterion::{criterion_group, Criterion};
use hylo::locomotion::controller::TickStage;
use hylo::open_loop::{OpenLoop, OpenLoopMode, StageTimes};

const RATE: f64 = 200.0;
/// Ticks run before timing: 1 s standing, 2 s into the mode.
const WARM_UP_TICKS: usize = 600;
/// Ticks of the summary.
const SUMMARY_TICKS: usize = 4000;
/// Measurement and warm-up times of the whole tick (s).
const MEASUREMENT: f64 = 3.0;
const WARM_UP: f64 = 1.0;

const STAGES: [TickStage; 5] = [
    TickStage::Planner,
    TickStage::Kinematics,
    TickStage::Mpc,
    TickStage::IkBuild,
    TickStage::IkSolve,
];

fn warmed(mode: OpenLoopMode) -> OpenLoop {
    let mut ol = OpenLoop::new(mode, RATE).expect("controller on Pholus");
    for _ in 0..WARM_UP_TICKS {
        ol.step();
    }
    ol
}

fn micros(d: Duration) -> f64 {
    d.as_secs_f64() * 1e6
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    let rank = (q * v.len() as f64).ceil() as usize;
    v[rank.clamp(1, v.len()) - 1]
}

/// Median tick and per-stage medians (µs) of `SUMMARY_TICKS` ticks, printed; returns each stage's
/// share of the median tick.
fn summary(mode: OpenLoopMode) -> [f64; 7] {
    let mut ol = warmed(mode);
    let mut whole = Vec::with_capacity(SUMMARY_TICKS);
    for _ in 0..SUMMARY_TICKS {
        whole.push(micros(ol.step()));
    }
    let mut stages: Vec<Vec<f64>> = (0..7).map(|_| Vec::with_capacity(SUMMARY_TICKS)).collect();
    let mut st: StageTimes = [Duration::ZERO; 7];
    let (mut mpc_iters, mut ik_iters, mut swinging) = (0usize, 0usize, 0usize);
    for _ in 0..SUMMARY_TICKS {
        ol.step_stages(&mut st);
        for (v, d) in stages.iter_mut().zip(&st) {
            v.push(micros(*d));
        }
        let r = ol.controller().report();
        mpc_iters += r.mpc.map_or(0, |m| m.iterations);
        ik_iters += r.ik.map_or(0, |m| m.iterations);
        swinging += ol.controller().contacts().any(|c| !c) as usize;
    }
    let median = quantile(&mut whole, 0.5);
    let p99 = quantile(&mut whole, 0.99);
    let mut line = format!(
        "tick_{}: whole median {median:.2} µs, p99 {p99:.2} µs; stage medians",
        mode.name()
    );
    let mut share = [0.0; 7];
    for (i, s) in TickStage::ALL.iter().enumerate() {
        let m = quantile(&mut stages[i], 0.5);
        share[i] = (m / median).clamp(0.01, 1.0);
        line += &format!(" {} {m:.2}", s.name());
    }
    let n = SUMMARY_TICKS as f64;
    eprintln!(
        "{line} µs; {:.2} MPC and {:.2} IK iterations per tick, a leg in the air on {:.0} % of ticks, {} faults, {} planes",
        mpc_iters as f64 / n,
        ik_iters as f64 / n,
        100.0 * swinging as f64 / n,
        ol.faults(),
        ol.planes()
    );
    share
}

fn tick(c: &mut Criterion) {
    for mode in OpenLoopMode::ALL {
        let share = summary(mode);
        let mut group = c.benchmark_group(format!("tick_{}", mode.name()));
        group
            .measurement_time(Duration::from_secs_f64(MEASUREMENT))
            .warm_up_time(Duration::from_secs_f64(WARM_UP));
        let mut ol = warmed(mode);
        group.bench_function("whole", |b| {
            b.iter_custom(|iters| (0..iters).map(|_| ol.step()).sum())
        });
        for stage in STAGES {
            let k = share[stage as usize];
            group
                .measurement_time(Duration::from_secs_f64(MEASUREMENT * k))
                .warm_up_time(Duration::from_secs_f64(WARM_UP * k));
            let mut st: StageTimes = [Duration::ZERO; 7];
            group.bench_function(stage.name(), |b| {
                b.iter_custom(|iters| {
                    let mut total = Duration::ZERO;
                    for _ in 0..iters {
                        ol.step_stages(&mut st);
                        total += st[stage as usize];
                    }
                    total
                })
            });
        }
        assert_eq!(ol.faults(), 0, "{}: a tick faulted", mode.name());
        group.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(60);
    targets = tick
}

pub fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
