//! Property test over random obstacles and speeds: no wheel (a cylinder of the model's radius and
//! width) ever intersects an obstacle, and paper Eqs. 2-3 hold at every tick.
mod planner_support;

use hylo_dynamics::{Obstacle, Terrain};
use hylo_locomotion::footstep::{
    check_kinematics, HybridPlanner, LocomotionCommand, MotionMode, PlannerModel, PlannerSettings,
};
use nalgebra::Vector3;
use planner_support::DT;
use proptest::prelude::*;

fn obstacle() -> impl Strategy<Value = Obstacle> {
    (
        0.8f64..3.0,   // x of the footprint centre
        -0.6f64..0.6,  // y
        -0.4f64..0.4,  // yaw
        0.02f64..1.5,  // length
        0.05f64..1.2,  // width
        0.01f64..0.32, // height (some too tall to cross)
    )
        .prop_map(|(x, y, yaw, lx, ly, h)| {
            Obstacle::resting(x, y, 0.0, yaw, Vector3::new(lx, ly, h))
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn no_wheel_ever_intersects_an_obstacle_and_eqs_2_3_hold(
        obstacles in proptest::collection::vec(obstacle(), 1..4),
        v in 0.05f64..0.6,
        omega in -0.15f64..0.15,
        drive in proptest::bool::weighted(0.15),
    ) {
        let model = PlannerModel::pholus();
        let settings = PlannerSettings::default();
        let mut terrain = Terrain::default();
        // Keep the start clear: nothing within 0.5 m of the robot.
        for o in &obstacles {
            let mut t = Terrain::default();
            t.push(*o).unwrap();
            if t.prisms()[0].signed_distance(&nalgebra::Vector2::zeros()) > 0.55 {
                terrain.push(*o).unwrap();
            }
        }
        let mut planner = HybridPlanner::new(&model, &settings).unwrap();
        planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
        let mode = if drive { MotionMode::Drive } else { MotionMode::HybridCrossing };
        let cmd = LocomotionCommand::new(mode, v, 0.0, omega);
        for k in 1..=(20.0 / DT) as usize {
            let out = planner.tick(k as f64 * DT, &cmd, &terrain).unwrap();
            prop_assert!(out.is_finite());
            let check = check_kinematics(&model, &settings, &out.feet, &terrain);
            prop_assert!(check.holds(), "Eqs. 2-3 at t = {}: {:?}", out.time, check);
            prop_assert_eq!(check, out.status.kinematics);
            for (leg, f) in out.feet.iter().enumerate() {
                let wheel = hylo_dynamics::WheelCylinder {
                    contact: f.position,
                    heading: f.steering_yaw,
                    radius: model.wheel_radius,
                    width: model.wheel_width,
                };
                let pen = terrain.wheel_penetration(&wheel);
                prop_assert!(pen < 1e-9, "leg {} penetrates by {} at t = {}", leg, pen, out.time);
            }
        }
    }
}
