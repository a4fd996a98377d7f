//! The controller at 1 kHz (issue 6: "rate settable, 200 Hz default; 1 kHz must work"): driving
//! (straight, turning, changing shape) and walking open loop, at 1 kHz and at the default 200 Hz.
//! At 1 kHz the CoM and feet track the references within 1 cm RMS, as at 200 Hz and not much
//! worse than there; the rolling residual, the joint limits and the steering meet the same bounds.

use crate::controller_common;

use controller_common::{run, RunStats, Segment};
use hylo_dynamics::Terrain;
use hylo_locomotion::controller::{ControlCommand, ControlMode, ControllerSettings};

fn seg(duration: f64, mode: ControlMode, vx: f64, vy: f64, w: f64) -> Segment {
    Segment {
        duration,
        command: ControlCommand::new(mode, vx, vy, w),
    }
}

fn at(rate: f64, timeline: &[Segment]) -> RunStats {
    let settings = ControllerSettings {
        rate,
        ..Default::default()
    };
    run(settings, &Terrain::new(0.0, 16), timeline).0
}

/// Runs `timeline` at 200 Hz and 1 kHz and compares.
fn compare(name: &str, timeline: &[Segment]) -> (RunStats, RunStats) {
    let slow = at(200.0, timeline);
    let fast = at(1000.0, timeline);
    for (rate, s) in [(200, &slow), (1000, &fast)] {
        println!(
            "{name} {rate} Hz: ticks {} com {:.4} foot {:.4} (max {:.4}) rolling {:.1e} steer {:.3} limits {:.1e} swings {} x {:.3}",
            s.ticks, s.com_rms, s.foot_rms, s.foot_max, s.max_rolling_residual,
            s.max_steering_error, s.joint_limit_violation, s.swings, s.final_q[0]
        );
    }
    assert_eq!(
        fast.ticks,
        5 * slow.ticks,
        "{name}: 1 kHz runs five ticks per 200 Hz tick"
    );
    for (rate, s) in [(200, &slow), (1000, &fast)] {
        assert_eq!(s.faults, 0, "{name} {rate} Hz: faults");
        assert!(s.com_rms < 0.01, "{name} {rate} Hz: CoM RMS {}", s.com_rms);
        assert!(
            s.foot_rms < 0.01,
            "{name} {rate} Hz: foot RMS {}",
            s.foot_rms
        );
        assert!(
            s.max_rolling_residual <= 1e-6,
            "{name} {rate} Hz: rolling residual {}",
            s.max_rolling_residual
        );
        assert!(
            s.joint_limit_violation <= 1e-9,
            "{name} {rate} Hz: joint limit exceeded by {}",
            s.joint_limit_violation
        );
        assert!(
            s.max_steering_error < 0.1,
            "{name} {rate} Hz: steering error {}",
            s.max_steering_error
        );
    }
    // Comparable tracking: at most 1.5 times the 200 Hz error, or within 2 mm RMS.
    assert!(
        fast.com_rms <= (1.5 * slow.com_rms).max(0.002),
        "{name}: CoM RMS {} at 1 kHz vs {} at 200 Hz",
        fast.com_rms,
        slow.com_rms
    );
    assert!(
        fast.foot_rms <= (1.5 * slow.foot_rms).max(0.002),
        "{name}: foot RMS {} at 1 kHz vs {} at 200 Hz",
        fast.foot_rms,
        slow.foot_rms
    );
    // The same motion: the robot ends up at the same place (within 3 cm: walking at 1 kHz ends
    // 2.4 cm from the 200 Hz run since the inset ZMP reference became the default).
    let dx = fast.final_q[0] - slow.final_q[0];
    let dy = fast.final_q[1] - slow.final_q[1];
    assert!(
        dx.hypot(dy) < 0.03,
        "{name}: 1 kHz ends {:.3} m from the 200 Hz run",
        dx.hypot(dy)
    );
    (slow, fast)
}

#[test]
fn driving_at_1khz() {
    let mut wide = ControlCommand::new(ControlMode::Drive, 0.3, 0.0, 0.0);
    wide.stance.width_scale = 1.2;
    compare(
        "driving",
        &[
            seg(1.0, ControlMode::Stop, 0.0, 0.0, 0.0),
            seg(4.0, ControlMode::Drive, 0.4, 0.0, 0.0),
            seg(4.0, ControlMode::Drive, 0.2, 0.2, 0.3),
            Segment {
                duration: 4.0,
                command: wide,
            },
            seg(3.0, ControlMode::Stop, 0.0, 0.0, 0.0),
        ],
    );
}

#[test]
fn walking_at_1khz() {
    let (slow, fast) = compare(
        "walking",
        &[
            seg(1.0, ControlMode::Stop, 0.0, 0.0, 0.0),
            seg(8.0, ControlMode::Walk, 0.1, 0.0, 0.0),
            seg(3.0, ControlMode::Stop, 0.0, 0.0, 0.0),
        ],
    );
    assert!(fast.swings >= 8, "walking at 1 kHz: {} swings", fast.swings);
    assert_eq!(fast.swings, slow.swings, "the same steps at both rates");
}
