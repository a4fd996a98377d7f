//! Driving onto a 15 cm brick with the left legs (paper Sec. IV-B, Fig. 7): the CoM height follows
//! the mean height of the supporting feet, K varies, and the ZMP computed with the true K of the
//! followed trajectory stays in the support polygon.

use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_dynamics::support_polygon::mean_support_height;
use hylo_dynamics::STANDARD_GRAVITY;
use hylo_locomotion::com_mpc::{ComMpcSettings, ComState, HardConstraints};
use nalgebra::{Vector2, Vector3};

const V: f64 = 0.3;
const BRICK: (f64, f64) = (1.0, 2.2);
const HEIGHT: f64 = 0.15;
const T_SWING: f64 = 0.8;

/// Feet roll forward at V; the left feet (LF, LH) step onto the brick and off it again.
struct Brick;

impl Brick {
    fn ground(x: f64, y: f64) -> f64 {
        if y > 0.0 && (BRICK.0..=BRICK.1).contains(&x) {
            HEIGHT
        } else {
            0.0
        }
    }
}

impl Gait for Brick {
    fn foot(&self, leg: usize, t: f64) -> (Vector3<f64>, bool) {
        let (x0, y) = FEET[leg];
        let x = x0 + V * t;
        if y > 0.0 {
            // lift 0.15 m before the edge, land after T_SWING
            for edge in [BRICK.0, BRICK.1] {
                let lift = (edge - 0.15 - x0) / V;
                if (lift..lift + T_SWING).contains(&t) {
                    let s = (t - lift) / T_SWING;
                    let z = HEIGHT * s.min(1.0) + 0.05 + 0.1 * (std::f64::consts::PI * s).sin();
                    return (Vector3::new(x, y, z), false);
                }
            }
        }
        (Vector3::new(x, y, Self::ground(x, y)), true)
    }
}

#[test]
fn height_follows_the_brick_and_the_true_k_zmp_stays_inside() {
    let (mut mpc, mut plan) = mpc(ComMpcSettings::default());
    let log = run(
        &mut mpc,
        &mut plan,
        &Brick,
        ComState::at_rest(Vector3::new(0.0, 0.0, 0.9)),
        10.0,
    );
    let g = STANDARD_GRAVITY;
    let (mut k_min, mut k_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut worst = f64::INFINITY;
    let mut worst_const_k = f64::INFINITY;
    let mut z_max: f64 = 0.0;
    for l in &log {
        assert_eq!(
            l.report.hard_constraints,
            HardConstraints::Enforced,
            "t = {}",
            l.t
        );
        assert!(l.report.status.is_usable());
        for &k in l.report.k() {
            k_min = k_min.min(k);
            k_max = k_max.max(k);
        }
        // the true K of the followed trajectory: height above the support plane at this instant
        let mut pts = [Vector3::zeros(); 4];
        let mut c = [false; 4];
        for leg in 0..4 {
            (pts[leg], c[leg]) = Brick.foot(leg, l.t);
        }
        let h = mean_support_height(&pts, &c).unwrap();
        let s = &l.state;
        let k_true = (s.position.z - h) / (s.acceleration.z + g);
        let zmp = s.position.xy() - s.acceleration.xy() * k_true;
        let poly = polygon_at(&Brick, l.t);
        worst = worst.min(poly.margin(&zmp));
        let zmp_const = s.position.xy() - s.acceleration.xy() * (0.9 / g);
        worst_const_k = worst_const_k.min(poly.margin(&zmp_const));
        z_max = z_max.max(s.position.z);
    }
    println!("K in [{k_min:.5}, {k_max:.5}] s²; worst true-K margin {worst:.4} m (constant K: {worst_const_k:.4}); max CoM z {z_max:.4}");
    assert!(
        k_max - k_min > 2e-3,
        "K must vary along the brick: [{k_min}, {k_max}]"
    );
    assert!(
        worst >= 0.0,
        "the true-K ZMP leaves the support by {worst} m"
    );
    // on the brick (both left feet up: mean support height 0.075 m) the CoM is 0.9 m above it
    let on = log.iter().find(|l| (l.t - 5.0).abs() < 1e-9).unwrap();
    assert!(
        (on.state.position.z - 0.975).abs() < 5e-3,
        "z on the brick {}",
        on.state.position.z
    );
    // it rises when stepping on: smooth, bounded vertical acceleration
    let max_acc_z = log
        .iter()
        .map(|l| l.state.acceleration.z.abs())
        .fold(0.0, f64::max);
    assert!(max_acc_z < 0.2 * g, "vertical acceleration {max_acc_z}");
    // and falls back after stepping off
    let off = log.last().unwrap();
    assert!(
        (off.state.position.z - 0.9).abs() < 0.01,
        "z after the brick {}",
        off.state.position.z
    );
    assert!(z_max < 0.99);
    // the MPC's own knots: margins ≥ 0 everywhere
    for l in &log {
        assert!(
            l.report.min_margin() >= 0.0,
            "t = {}: {}",
            l.t,
            l.report.min_margin()
        );
    }
    let _ = Vector2::<f64>::zeros();
}
