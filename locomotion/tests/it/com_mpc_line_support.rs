//! A line support ahead (the front pair lifted while driving, paper Fig. 3 c): with
//! `preview_line_support` the CoM is over the hind axle when the front wheels leave the ground;
//! without it the MPC tracks the four-wheel centroid until the line is upon it and meets the lift
//! with the CoM still far ahead of the axle.
use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_locomotion::com_mpc::{CapturePoint, ComMpcSettings, ComState, HardConstraints};
use nalgebra::Vector3;

const V: f64 = 0.1;
const LIFT: f64 = 4.0;
const LAND: f64 = 6.0;

/// Driving at `V` along x; the front pair is in the air between `LIFT` and `LAND`.
struct FrontPairLift;

impl Gait for FrontPairLift {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        let (x, y) = FEET[leg];
        let lifted = leg < 2 && (LIFT..LAND).contains(&t);
        let z = if lifted { 0.1 } else { 0.0 };
        (Vector3::new(x + V * t, y, z), !lifted)
    }
}

/// The MPC of `settings` in closed loop over [`FrontPairLift`] for `duration`, from the CoM at
/// rest over the centre, moving at `V`.
fn drive_through(settings: ComMpcSettings, duration: f64) -> Vec<Logged> {
    let (mut mpc, mut plan) = mpc(settings);
    let start = ComState {
        position: Vector3::new(0.0, 0.0, 0.9),
        velocity: Vector3::new(V, 0.0, 0.0),
        acceleration: Vector3::zeros(),
    };
    run(&mut mpc, &mut plan, &FrontPairLift, start, duration)
}

/// CoM minus hind-axle x at the lift, and the smallest ZMP margin over the run.
fn at_lift(preview: bool) -> (f64, f64) {
    let log = drive_through(
        ComMpcSettings {
            preview_line_support: preview,
            ..Default::default()
        },
        LIFT + 0.5,
    );
    let lift = log
        .iter()
        .find(|l| l.t >= LIFT - 1e-9)
        .expect("the run reaches the lift");
    let axle = FEET[2].0 + V * lift.t;
    let margin = log
        .iter()
        .map(|l| l.report.min_margin())
        .fold(f64::INFINITY, f64::min);
    (lift.state.position.x - axle, margin)
}

#[test]
fn the_com_is_over_the_axle_when_the_front_pair_lifts() {
    let (with, margin) = at_lift(true);
    let (without, _) = at_lift(false);
    println!("CoM - axle at the lift: {with:.4} m with the preview, {without:.4} m without");
    assert!(
        with.abs() < 0.03,
        "preview: CoM {with} m from the axle at the lift"
    );
    // (the capture point at the line's end pulls the CoM back toward the axle after the lift)
    assert!(
        without > 0.06,
        "without preview the CoM is {without} m ahead of the axle at the lift"
    );
    // the ZMP stays in the (banded) supports throughout
    assert!(margin > -0.0101, "margin {margin}");
}

/// Over the line phase (the front pair in the air): the largest distance of the CoM from the hind
/// axle, the CoM's and the capture point's (ξ = C + Ċ/ω) distances when the front pair lands,
/// and how many ticks held the hard constraints. No capture-point lead: the band is centred on
/// the axle.
fn through_the_line(capture: bool) -> (f64, f64, f64, usize, usize) {
    let log = drive_through(
        ComMpcSettings {
            line_capture_point: capture,
            capture_point_lead: 0.0,
            ..Default::default()
        },
        LAND + 0.5,
    );
    let (mut com, mut xi, mut at_land, mut enforced, mut ticks) = (0.0f64, 0.0, 0.0, 0, 0);
    for l in log.iter().filter(|l| (LIFT + 0.2..=LAND).contains(&l.t)) {
        let axle = FEET[2].0 + V * l.t;
        let omega = 1.0 / l.report.k()[0].sqrt();
        let c = l.state.position.x - axle;
        // relative to the axle, which drives at V
        let x = c + (l.state.velocity.x - V) / omega;
        com = com.max(c.abs());
        xi = x;
        at_land = c;
        ticks += 1;
        // the line's last knot is in the horizon until the last knot interval before the landing
        let line_ahead = l.t < LAND - 0.1 - 1e-9;
        let ok = l.report.hard_constraints == HardConstraints::Enforced
            && (!capture || !line_ahead || l.report.capture_point == CapturePoint::Held);
        enforced += usize::from(ok);
    }
    (com, xi, at_land, enforced, ticks)
}

/// With `line_capture_point` the plan keeps the capture point, hence the CoM, over the hind axle
/// until the front pair is down; without it the hard rows hold only the ZMP on the axle, and the
/// plan lets the CoM fall forward toward the four-wheel support it sees coming.
#[test]
fn the_capture_point_stays_over_the_axle_until_the_front_pair_lands() {
    let (com, xi, land, enforced, ticks) = through_the_line(true);
    println!(
        "with: |CoM - axle| <= {com:.4} m; at the landing CoM - axle {land:.4} m, xi - axle {xi:.4} m; hard {enforced}/{ticks}"
    );
    let (com_off, xi_off, land_off, _, _) = through_the_line(false);
    println!(
        "without: |CoM - axle| <= {com_off:.4} m; at the landing CoM - axle {land_off:.4} m, xi - axle {xi_off:.4} m"
    );
    assert_eq!(
        enforced, ticks,
        "the hard constraints or the capture point were dropped"
    );
    // the band is 0.01 m; the landing tick lies up to a knot interval past the row's knot, over
    // which ξ − Z grows as e^{ωt}
    assert!(
        xi.abs() < 0.015,
        "capture point {xi} m off the axle at the landing"
    );
    assert!(com < 0.02, "CoM {com} m off the axle");
    assert!(
        xi_off > 0.1,
        "without, the capture point is {xi_off} m ahead at the landing"
    );
    assert!(
        land_off > 0.03,
        "without the capture point the CoM is only {land_off} m ahead at the landing"
    );
}

/// After the line phase: the capture point at the landing (ξ − axle), the CoM's lowest and last
/// positions relative to the axle over the 1.5 s after the landing, and how many of those ticks
/// held the hard constraints.
fn after_the_line(lead: f64) -> (f64, f64, f64, usize, usize) {
    let log = drive_through(
        ComMpcSettings {
            capture_point_lead: lead,
            ..Default::default()
        },
        LAND + 1.5,
    );
    let rel = |l: &Logged| {
        let axle = FEET[2].0 + V * l.t;
        let omega = 1.0 / l.report.k()[0].sqrt();
        let c = l.state.position.x - axle;
        // relative to the axle, which drives at V
        (c, c + (l.state.velocity.x - V) / omega)
    };
    let land = log
        .iter()
        .find(|l| l.t >= LAND - 1e-9)
        .expect("the run reaches the landing");
    let xi = rel(land).1;
    let (mut lowest, mut last, mut enforced, mut ticks) = (f64::INFINITY, 0.0, 0, 0);
    for l in log.iter().filter(|l| l.t >= LAND) {
        let (c, _) = rel(l);
        lowest = lowest.min(c);
        last = c;
        ticks += 1;
        enforced += usize::from(l.report.hard_constraints == HardConstraints::Enforced);
    }
    (xi, lowest, last, enforced, ticks)
}

/// With `capture_point_lead` the line phase ends with the capture point that far toward the
/// four-wheel support that follows, and the plan carries the CoM on into it with the ZMP held in
/// the shrunk polygon; without it the CoM meets the polygon on the axle, behind the polygon's
/// shrunk rear edge, where the ZMP (kept ahead of the CoM) can only push it back.
#[test]
fn a_leading_capture_point_carries_the_com_on_into_the_next_support() {
    let (xi, lowest, last, enforced, ticks) = after_the_line(0.03);
    println!("lead 3 cm: xi - axle {xi:.4} m at the landing; CoM - axle >= {lowest:.4}, last {last:.4}; hard {enforced}/{ticks}");
    let (xi0, lowest0, last0, enforced0, ticks0) = after_the_line(0.0);
    println!("no lead: xi - axle {xi0:.4} m at the landing; CoM - axle >= {lowest0:.4}, last {last0:.4}; hard {enforced0}/{ticks0}");
    // (as above: the band's 0.01 m and up to a knot interval of growth past the row's knot)
    assert!(
        (xi - 0.035).abs() < 0.015,
        "capture point {xi} m ahead of the axle at the landing"
    );
    assert_eq!(
        enforced, ticks,
        "hard constraints dropped after the landing"
    );
    assert!(
        lowest > 0.01,
        "the CoM fell back to {lowest} m from the axle"
    );
    assert!(
        last > 0.15,
        "the CoM is only {last} m into the polygon 1.5 s after the landing"
    );
    // without the lead the CoM meets the polygon behind its shrunk rear edge and falls back
    assert!(xi0.abs() < 0.015);
    assert!(
        last0 < 0.0,
        "without the lead the CoM went on {last0} m into the polygon"
    );
    assert!(enforced0 == ticks0);
}
