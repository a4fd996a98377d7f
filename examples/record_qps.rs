//! Records the CoM MPC and whole-body IK QPs of real controller ticks for the solver benchmark
//! (issue 6): `cargo run --release --example record_qps [OUT_DIR]` writes
//! `{mpc,ik}_{drive,walk,crossing}.qp` (format: [`hylo_testkit::qp_record`]) into `OUT_DIR` (default
//! `benches/data/`), which `cargo bench --bench qp -- recorded` replays.
//!
//! Each file holds consecutive 200 Hz ticks of Pholus run open loop ([`hylo::open_loop`], the runs
//! of `benches/tick.rs` and `hylo latency`): 200 ticks of the MPC, 50 of the IK (its dense 47×47
//! Hessian changes every tick, ~14 kB a tick as text), around an event:
//!
//! * drive: the change from driving straight at 0.4 m/s to turning at t = 5 s (MPC from 150 ticks,
//!   IK from 10 ticks before it);
//! * walk and crossing: the first leg lifting (the first step of the walk; the left front leg
//!   stepping over the thin plane; MPC from 60 ticks, IK from 10 ticks before it).
//!
//! The MPC's QP is the hard-constrained one (`ComMpcWorkspace::qp`); on a tick where the controller
//! dropped the hard constraints its rows are written switched off (lo = −∞, hi = +∞), which is
//! the soft problem the controller solved. The IK's is `WholeBodyIk::problem` (rolling equalities of
//! wheels in the air are zero rows, as the controller passes them).

use std::path::PathBuf;

use hylo::locomotion::com_mpc::HardConstraints;
use hylo::open_loop::{OpenLoop, OpenLoopMode};
use hylo::solver::QpProblem;
use hylo_testkit::qp_record::QpSequenceWriter;

/// Ticks recorded of the MPC and of the IK.
const MPC_TICKS: u64 = 200;
const IK_TICKS: u64 = 50;
const RATE: f64 = 200.0;
/// Ticks recorded before the event, MPC and IK.
const MPC_BEFORE: u64 = 60;
const MPC_BEFORE_DRIVE: u64 = 150;
const IK_BEFORE: u64 = 10;

/// The tick of the event: the command change (drive), the first lift-off (walk, crossing).
fn event(mode: OpenLoopMode) -> u64 {
    if mode == OpenLoopMode::Drive {
        return (5.0 * RATE) as u64;
    }
    let mut ol = OpenLoop::new(mode, RATE).expect("controller");
    loop {
        ol.step();
        if ol.controller().contacts().any(|c| !c) {
            // The tick just run (number ticks() - 1) lifted a leg.
            return ol.ticks() - 1;
        }
        assert!(ol.ticks() < 20_000, "{}: no leg ever lifted", mode.name());
    }
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("benches/data"));
    std::fs::create_dir_all(&out).expect("output directory");
    // The recorded sequences of `benches/qp.rs` (bound has none).
    for mode in [
        OpenLoopMode::Drive,
        OpenLoopMode::Walk,
        OpenLoopMode::Crossing,
    ] {
        let event = event(mode);
        let before = if mode == OpenLoopMode::Drive {
            MPC_BEFORE_DRIVE
        } else {
            MPC_BEFORE
        };
        let start = event - before;
        let ik_window = event - IK_BEFORE..event - IK_BEFORE + IK_TICKS;
        let mut ol = OpenLoop::new(mode, RATE).expect("controller");
        while ol.ticks() < start {
            ol.step();
        }
        let (mut ik, mut mpc): (Option<QpSequenceWriter>, Option<QpSequenceWriter>) = (None, None);
        let comment = |qp: &str, from: u64, ticks: u64| {
            format!(
                "{qp} QPs of {ticks} consecutive ticks of `hylo::open_loop` mode {} at {RATE} Hz on Pholus\n(generated kinematics) from tick {from} (t = {:.3} s); written by examples/record_qps.rs",
                mode.name(),
                from as f64 / RATE
            )
        };
        let (mut dropped, mut swinging) = (0, 0);
        for _ in 0..MPC_TICKS {
            let tick = ol.ticks();
            ol.step();
            let ctrl = ol.controller();
            assert!(ctrl.report().is_ok(), "{}: fault", mode.name());
            swinging += ctrl.contacts().any(|c| !c) as usize;
            // IK
            if ik_window.contains(&tick) {
                let p = ctrl.ik().problem();
                let problem = QpProblem {
                    h: p.h.as_slice(),
                    g: p.g.as_slice(),
                    a_eq: p.a_eq.as_slice(),
                    b_eq: p.b_eq.as_slice(),
                    lb: p.lb.as_slice(),
                    ub: p.ub.as_slice(),
                    ..Default::default()
                };
                ik.get_or_insert_with(|| {
                    QpSequenceWriter::new(
                        &format!("ik_{}", mode.name()),
                        problem.g.len(),
                        problem.b_eq.len(),
                        0,
                        &comment("whole-body IK", ik_window.start, IK_TICKS),
                    )
                })
                .push(&problem);
            }
            // MPC
            let q = ctrl.mpc().workspace().qp();
            let enforced = ctrl
                .report()
                .mpc
                .is_some_and(|m| m.hard_constraints == HardConstraints::Enforced);
            let off_lo = vec![f64::NEG_INFINITY; q.m];
            let off_hi = vec![f64::INFINITY; q.m];
            dropped += (!enforced) as usize;
            let problem = QpProblem {
                h: q.hessian,
                g: q.gradient,
                c: q.constraint_matrix,
                lo: if enforced { q.lower } else { &off_lo },
                hi: if enforced { q.upper } else { &off_hi },
                ..Default::default()
            };
            mpc.get_or_insert_with(|| {
                QpSequenceWriter::new(
                    &format!("mpc_{}", mode.name()),
                    q.n,
                    0,
                    q.m,
                    &comment("CoM MPC", start, MPC_TICKS),
                )
            })
            .push(&problem);
        }
        for w in [ik, mpc].into_iter().flatten() {
            let text = w.finish();
            let name = text
                .lines()
                .find_map(|l| l.strip_prefix("name "))
                .unwrap()
                .to_string();
            let path = out.join(format!("{name}.qp"));
            std::fs::write(&path, &text).expect("write");
            eprintln!(
                "{}: {} ticks, {:.0} kB",
                path.display(),
                w.len(),
                text.len() as f64 / 1e3
            );
        }
        eprintln!(
            "{}: event at tick {event}, MPC from {start}, a leg in the air on {swinging} ticks, MPC hard constraints dropped on {dropped}",
            mode.name()
        );
    }
}
