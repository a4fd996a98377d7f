//! A static support polygon: the CoM converges to its centre (the area centroid) and stays there.

use crate::com_mpc_common;

use com_mpc_common::*;
use hylo_dynamics::SupportPolygon;
use hylo_locomotion::com_mpc::{ComMpcSettings, ComState, HardConstraints, StateFeedback};
use nalgebra::{Vector2, Vector3};

/// An irregular quadrilateral: its area centroid differs from the mean of its vertices.
const KITE: [(f64, f64); 4] = [(0.35, 0.20), (0.25, -0.22), (-0.25, 0.30), (-0.30, -0.22)];

fn centroid(feet: &[(f64, f64); 4], centre: Vector2<f64>) -> Vector2<f64> {
    let mut p = SupportPolygon::with_capacity(4);
    let pts: Vec<_> = feet
        .iter()
        .map(|(x, y)| centre + Vector2::new(*x, *y))
        .collect();
    p.set_points(&pts);
    p.centroid().unwrap()
}

#[test]
fn com_converges_to_the_polygon_centre() {
    let centre = Vector2::new(1.0, -0.5);
    let target = centroid(&KITE, centre);
    let vertex_mean = KITE
        .iter()
        .fold(Vector2::zeros(), |a, (x, y)| a + Vector2::new(*x, *y))
        / 4.0
        + centre;
    assert!(
        (target - vertex_mean).norm() > 5e-3,
        "fixture must tell the two centres apart"
    );
    for feedback in [StateFeedback::PreviousPlan, StateFeedback::Measured] {
        for hard in [true, false] {
            let (mut mpc, mut plan) = mpc(ComMpcSettings {
                feedback,
                hard_constraints: hard,
                ..Default::default()
            });
            let stand = Stand { centre, feet: KITE };
            let start = ComState::at_rest(Vector3::new(centre.x + 0.12, centre.y - 0.08, 0.9));
            let log = run(&mut mpc, &mut plan, &stand, start, 6.0);
            let last = log.last().unwrap();
            let err = (last.state.position.xy() - target).norm();
            assert!(
                err < 1e-4,
                "{feedback:?} hard={hard}: CoM {err} m from the centre"
            );
            assert!(last.state.velocity.norm() < 1e-4);
            assert!(last.state.acceleration.norm() < 1e-3);
            assert!(
                (last.state.position.z - 0.9).abs() < 1e-9,
                "flat ground keeps the nominal height"
            );
            // the ZMP reference is the centroid at every knot
            for z in last.report.zmp_reference() {
                assert!((z - target).norm() < 1e-12);
            }
            // converged: the error shrinks over the run
            let early = (log[200].state.position.xy() - target).norm();
            assert!(err < 0.01 * early);
            for l in &log {
                assert!(l.report.status.is_usable());
                let expect = if hard {
                    HardConstraints::Enforced
                } else {
                    HardConstraints::Disabled
                };
                assert_eq!(l.report.hard_constraints, expect);
                assert!(l.report.min_margin() > 0.0);
            }
        }
    }
}

/// Three legs support (LF lifted): the inset ZMP reference lies `margin` inside the diagonal
/// RF–LH, on the line from the triangle's centroid toward the centroid of all four feet, and the
/// CoM settles there instead of at the triangle's centroid (11 cm away).
#[test]
fn inset_zmp_reference_keeps_its_margin_from_the_nearest_edge() {
    use hylo_locomotion::com_mpc::ZmpReference;
    struct ThreeLegs(Vector2<f64>);
    impl Gait for ThreeLegs {
        fn foot(&self, leg: usize, _t: f64) -> (Vector3<f64>, bool) {
            let (x, y) = FEET[leg];
            (Vector3::new(self.0.x + x, self.0.y + y, 0.0), leg != 0)
        }
    }
    let centre = Vector2::new(0.4, 0.1);
    let margin = 0.05;
    let (mut mpc, mut plan) = mpc(ComMpcSettings {
        zmp_reference: ZmpReference::Inset { margin },
        ..Default::default()
    });
    let gait = ThreeLegs(centre);
    // At rest over the triangle's centroid (the CoM of a robot standing on three legs).
    let start = ComState::at_rest(Vector3::new(centre.x - 0.0833, centre.y - 0.0733, 0.9));
    let log = run(&mut mpc, &mut plan, &gait, start, 6.0);
    let last = log.last().unwrap();
    // The diagonal through RF and LH, outward normal away from RH.
    let (rf, lh, rh) = (FEET[1], FEET[2], FEET[3]);
    let a = centre + Vector2::new(rf.0, rf.1);
    let b = centre + Vector2::new(lh.0, lh.1);
    let d = (b - a).normalize();
    let mut n = Vector2::new(-d.y, d.x);
    if n.dot(&(centre + Vector2::new(rh.0, rh.1) - a)) > 0.0 {
        n = -n;
    }
    let triangle = (a + b + centre + Vector2::new(rh.0, rh.1)) / 3.0;
    for z in last.report.zmp_reference() {
        let inside = -n.dot(&(z - a));
        assert!((inside - margin).abs() < 1e-9, "{inside} from the diagonal");
        // on the segment from the triangle's centroid toward the feet's centroid (`centre`)
        let u = (centre - triangle).normalize();
        let w = z - triangle;
        assert!((w.x * u.y - w.y * u.x).abs() < 1e-9 && w.dot(&u) > 0.0);
    }
    let com = last.state.position.xy();
    let zref = last.report.zmp_reference()[1];
    assert!(
        (com - zref).norm() < 1e-3,
        "CoM {com:?} vs reference {zref:?}"
    );
    assert!(
        (com - triangle).norm() > 0.05,
        "well short of the triangle's centroid"
    );
}
