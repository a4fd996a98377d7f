//! Driving at constant velocity (paper Eq. 4): steady tracking of the moving polygon with zero jerk;
//! driving on a circle: the QP's frame turns with the polygons, so the constraint matrix is kept.

use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_locomotion::com_mpc::{ComMpcSettings, ComState};
use nalgebra::{Vector2, Vector3};

const V: Vector2<f64> = Vector2::new(0.5, -0.2);

#[test]
fn steady_state_is_kept_with_zero_jerk() {
    for hard in [true, false] {
        let (mut mpc, mut plan) = mpc(ComMpcSettings {
            hard_constraints: hard,
            ..Default::default()
        });
        let drive = Drive { velocity: V };
        // the polygon centre moves as c(t) = V t: start on it with its velocity
        let start = ComState {
            position: Vector3::new(0.0, 0.0, 0.9),
            velocity: Vector3::new(V.x, V.y, 0.0),
            acceleration: Vector3::zeros(),
        };
        let log = run(&mut mpc, &mut plan, &drive, start, 4.0);
        // rolling feet translate the polygons: after the first tick only g and the bounds change,
        // so the solver keeps its factorisation
        for l in &log[1..] {
            assert!(!l.report.hessian_updated, "t = {}", l.t);
            assert!(!l.report.constraint_matrix_updated, "t = {}", l.t);
        }
        for l in &log {
            let err = (l.state.position.xy() - V * l.t).norm();
            assert!(err < 1e-9, "t = {}: tracking error {err}", l.t);
            assert!(l.jerk.norm() < 1e-7, "t = {}: jerk {}", l.t, l.jerk.norm());
            assert!((l.state.velocity.xy() - V).norm() < 1e-9);
            assert!(l.report.min_margin() > 0.2);
        }
    }
}

#[test]
fn from_rest_it_settles_into_steady_tracking() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    let drive = Drive { velocity: V };
    let log = run(
        &mut mpc,
        &mut plan,
        &drive,
        ComState::at_rest(Vector3::new(0.0, 0.0, 0.9)),
        10.0,
    );
    let err = |l: &Logged| (l.state.position.xy() - V * l.t).norm();
    let last = log.last().unwrap();
    assert!(err(last) < 1e-6, "tracking error {}", err(last));
    assert!((last.state.velocity.xy() - V).norm() < 1e-6);
    assert!(last.jerk.norm() < 1e-5, "jerk {}", last.jerk.norm());
    // monotone settling, second by second
    let per_second: Vec<f64> = log.iter().step_by(200).skip(1).map(err).collect();
    for w in per_second.windows(2) {
        assert!(w[1] < w[0], "{per_second:?}");
    }
    // the ZMP stays in the moving polygon at every knot, also while catching up
    for l in &log {
        assert!(l.report.min_margin() >= 0.0);
    }
}

#[test]
fn turning_keeps_the_constraint_matrix_and_tracks_in_world_axes() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    let turn = Turn {
        speed: 0.4,
        radius: 1.2,
    };
    // 8 s at 1/3 rad/s: the polygons turn by 2.7 rad
    let mut state = turn.start(0.9);
    let (mut kept, mut counted) = (0, 0);
    let mut turned = 0.0;
    let mut last_yaw = None;
    for i in 0..1600 {
        let t = i as f64 * TICK;
        fill_plan(&mut plan, &turn, t);
        let out = mpc.step(t, &state, &plan).expect("valid input");
        let report = out.report.clone();
        state = out.trajectory.sample(t + TICK).state;
        let yaw = mpc.workspace().qp().frame_yaw();
        if let Some(last) = last_yaw {
            let d: f64 = yaw - last;
            turned += d.sin().atan2(d.cos());
        }
        last_yaw = Some(yaw);
        if t < 1.0 {
            continue;
        }
        counted += 1;
        kept += usize::from(!report.constraint_matrix_updated);
        // in world axes: the ZMP follows the polygon centroids (a centripetal offset of
        // K v²/R ≈ 1.2 cm) and stays in every polygon
        for (z, r) in report.predicted_zmp()[1..]
            .iter()
            .zip(&report.zmp_reference()[1..])
        {
            assert!((z - r).norm() < 0.03, "t = {t}: ZMP {z} vs reference {r}");
        }
        assert!(report.min_margin() > 0.1, "t = {t}");
        // and the CoM on the circle
        let (p, _) = turn.pose(t + TICK);
        assert!(
            (state.position.xy() - p).norm() < 0.03,
            "t = {t}: CoM {} vs pelvis {p}",
            state.position.xy()
        );
    }
    assert!(
        turned > 2.0,
        "the QP's frame turned by {turned} rad, the polygons by 2.7"
    );
    assert!(
        kept * 100 >= 95 * counted,
        "the constraint matrix was rebuilt on {} of {counted} ticks",
        counted - kept
    );
}

#[test]
fn a_moved_plan_gives_the_moved_trajectory() {
    // Eq. 13's cost is the same in any horizontal axes: moving the last plan and every later
    // contact plan rigidly moves the solution with them (the QP's own frame included)
    let (mut a, mut plan_a) = mpc(ComMpcSettings::default());
    let (mut b, mut plan_b) = mpc(ComMpcSettings::default());
    let walk = Walk {
        step: 0.3,
        t_swing: 0.4,
        t_double: 0.2,
        start: 0.5,
    };
    let (pivot, delta, dpsi) = (Vector2::new(0.2, -0.1), Vector2::new(0.05, 0.03), 0.7_f64);
    let (s, c) = dpsi.sin_cos();
    let point = |p: Vector3<f64>| {
        let d = p.xy() - pivot;
        Vector3::new(
            c * d.x - s * d.y + pivot.x + delta.x,
            s * d.x + c * d.y + pivot.y + delta.y,
            p.z,
        )
    };
    let vector = |v: Vector3<f64>| Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z);
    let mut state = ComState::at_rest(Vector3::new(0.0, 0.0, 0.9));
    let mut moved = false;
    for i in 0..1000 {
        let t = i as f64 * TICK;
        fill_plan(&mut plan_a, &walk, t);
        if i == 300 {
            b.move_world(pivot, delta, dpsi);
            moved = true;
        }
        for k in 0..plan_a.n_knots() {
            for leg in 0..4 {
                let p = plan_a.points_at(k)[leg];
                let p = if moved { point(p) } else { p };
                plan_b.set(k, leg, p, plan_a.contacts_at(k)[leg]);
            }
        }
        // measured 1 cm off the plan: below the reset threshold, so both start from their plans
        state.position.x += 0.01;
        let state_b = if moved {
            ComState {
                position: point(state.position),
                velocity: vector(state.velocity),
                acceleration: vector(state.acceleration),
            }
        } else {
            state
        };
        let ta = a.step(t, &state, &plan_a).unwrap().trajectory.clone();
        let tb = b.step(t, &state_b, &plan_b).unwrap().trajectory.clone();
        for (ka, kb) in ta.knots().iter().zip(tb.knots()) {
            let (pa, va) = if moved {
                (point(ka.position), vector(ka.velocity))
            } else {
                (ka.position, ka.velocity)
            };
            assert!((pa - kb.position).amax() < 1e-7, "t = {t}");
            assert!((va - kb.velocity).amax() < 1e-6, "t = {t}");
        }
        state = ta.sample(t + TICK).state;
    }
    // non-finite moves are ignored
    let before = b.workspace().trajectory().clone();
    b.move_world(Vector2::new(f64::NAN, 0.0), delta, dpsi);
    assert_eq!(*b.workspace().trajectory(), before);
}
