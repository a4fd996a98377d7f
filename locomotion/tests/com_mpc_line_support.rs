//! A line support ahead (the front pair lifted while driving, paper Fig. 3 c): with
//! `preview_line_support` the CoM is over the hind axle when the front wheels leave the ground;
//! without it the MPC tracks the four-wheel centroid until the line is upon it and meets the lift
//! with the CoM still far ahead of the axle.
mod com_mpc_common;

use com_mpc_common::*;
use hylo_locomotion::com_mpc::{ComMpcSettings, ComState};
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

/// CoM minus hind-axle x at the lift, and the smallest ZMP margin over the run.
fn at_lift(preview: bool) -> (f64, f64) {
    let (mut mpc, mut plan) = mpc(ComMpcSettings {
        preview_line_support: preview,
        ..Default::default()
    });
    let start = ComState {
        position: Vector3::new(0.0, 0.0, 0.9),
        velocity: Vector3::new(V, 0.0, 0.0),
        acceleration: Vector3::zeros(),
    };
    let log = run(&mut mpc, &mut plan, &FrontPairLift, start, LIFT + 0.5);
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
    assert!(
        without > 0.08,
        "without preview the CoM is {without} m ahead of the axle at the lift"
    );
    // the ZMP stays in the (banded) supports throughout
    assert!(margin > -0.0101, "margin {margin}");
}
