//! Driving straight with wheel velocity commands.

use crate::common;

use hylo_sim::{Scene, SimSettings};

#[test]
fn driving_straight_moves_at_wheel_speed_times_radius_with_little_slip() {
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let dof = sim.dof();
    let mut hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let omega = 5.0; // rad/s -> 0.39 m/s
    let radius = sim.wheel_radius(0);
    let mut velocity = vec![0.0; dof];
    // Ramp up over 1 s, then hold for 3 s.
    let steps = 4000;
    let mut x_at_2s = 0.0;
    let mut max_slip_long = 0.0_f64;
    let mut max_slip_lat = 0.0_f64;
    let mut worst_tilt = 0.0_f64;
    for k in 0..steps {
        let ramp = (k as f64 / 1000.0).min(1.0);
        // The wheel servo tracks the commanded angle too: advance it with the commanded rate.
        let dt = sim.timestep();
        for w in 0..sim.wheel_count() {
            velocity[sim.wheel_joint(w)] = ramp * omega;
            hold[sim.wheel_joint(w)] += ramp * omega * dt;
        }
        let _ = sim.set_command(&hold, &velocity).unwrap();
        sim.step();
        let gt = sim.ground_truth();
        let (roll, pitch) = gt.roll_pitch();
        worst_tilt = worst_tilt.max(roll.abs()).max(pitch.abs());
        if k == 1999 {
            x_at_2s = gt.q[0];
        }
        if k >= 1500 {
            for w in sim.wheels() {
                assert!(w.in_contact);
                max_slip_long = max_slip_long.max(w.slip_longitudinal.abs());
                max_slip_lat = max_slip_lat.max(w.slip_lateral.abs());
            }
        }
    }
    let gt = sim.ground_truth().clone();
    let speed = (gt.q[0] - x_at_2s) / 2.0;
    let expected = omega * radius;
    assert!(
        (speed - expected).abs() < 0.03 * expected,
        "speed {speed:.4} m/s, wheel speed x radius {expected:.4}"
    );
    assert!(gt.q[1].abs() < 0.02, "lateral drift {}", gt.q[1]);
    let yaw = gt.base.rotation.euler_angles().2;
    assert!(
        yaw.abs() < 1f64.to_radians(),
        "heading drift {} deg",
        yaw.to_degrees()
    );
    assert!(
        worst_tilt.to_degrees() < 2.0,
        "tilt {} deg",
        worst_tilt.to_degrees()
    );
    assert!(
        max_slip_long < 0.02,
        "longitudinal slip up to {max_slip_long} m/s"
    );
    assert!(max_slip_lat < 0.01, "lateral slip up to {max_slip_lat} m/s");
    // Ground-truth velocity agrees with the displacement.
    assert!(
        (gt.v[0] - expected).abs() < 0.03 * expected,
        "vx {}",
        gt.v[0]
    );
    eprintln!(
        "speed {speed:.4} m/s (wheel speed x radius {expected:.4}), max slip long {max_slip_long:.2e} lat {max_slip_lat:.2e} m/s, tilt {:.2} deg",
        worst_tilt.to_degrees()
    );
}
