//! Obstacles in the robot's way are hit, and the contact list says what touched what.

use crate::common;

use hylo_sim::{BoxObstacle, ContactPartner, ObstacleFace, Scene, Sim, SimSettings};

/// Drives all wheels at `omega` (rad/s) for `steps` physics steps, holding the posture; returns
/// every contact description seen with an obstacle, in order of first appearance.
fn drive_into(sim: &mut Sim, omega: f64, steps: usize) -> Vec<(String, hylo_sim::Contact)> {
    let hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let mut vel = vec![0.0; sim.dof()];
    for w in 0..sim.wheel_count() {
        vel[sim.wheel_joint(w)] = omega;
    }
    let _ = sim.set_command(&hold, &vel).unwrap();
    let mut seen: Vec<(String, hylo_sim::Contact)> = Vec::new();
    for _ in 0..steps {
        sim.step();
        let contacts = sim.contacts().to_vec();
        for c in contacts {
            if matches!(c.partner, ContactPartner::Obstacle { .. }) {
                let d = sim.describe(&c);
                if !seen.iter().any(|(s, _)| *s == d) {
                    seen.push((d, c));
                }
            }
        }
    }
    seen
}

#[test]
fn a_low_brick_is_hit_by_the_front_wheels_on_its_side() {
    // 10 cm brick across the path, its near face 0.3 m ahead of the front wheels' rims.
    let scene = Scene::with_obstacles(vec![BoxObstacle::on_ground(
        "brick", 0.78, 0.0, 0.0, 0.3, 1.2, 0.10,
    )]);
    let mut sim = common::pholus(&scene, &SimSettings::default());
    let seen = drive_into(&mut sim, 4.0, 2500);
    assert!(!seen.is_empty(), "nothing touched the brick");
    let (first, c) = &seen[0];
    assert!(c.wheel.is_some(), "first contact was not a wheel: {first}");
    let link = sim.link_name(c.link);
    assert!(
        link == "wheel_link_lf" || link == "wheel_link_rf",
        "first contact: {first}"
    );
    assert_eq!(
        c.partner,
        ContactPartner::Obstacle {
            index: 0,
            face: ObstacleFace::Side
        },
        "{first}"
    );
    assert!(first.contains("the side of obstacle 0 (brick)"), "{first}");
    // The contact normal points back at the robot (−x) and the brick stops the robot: a 7.8 cm wheel
    // cannot roll up a 10 cm step.
    assert!(c.normal.x < -0.7, "normal {}", c.normal);
    let x = sim.ground_truth().q[0];
    assert!(
        x < 0.45,
        "the robot got past the brick's face: base x = {x}"
    );
}

#[test]
fn a_wall_is_hit_by_a_leg_and_reported_with_the_link_name() {
    let scene = Scene::with_obstacles(vec![BoxObstacle::on_ground(
        "wall", 0.9, 0.0, 0.0, 0.2, 2.0, 1.0,
    )]);
    let mut sim = common::pholus(&scene, &SimSettings::default());
    let seen = drive_into(&mut sim, 4.0, 2500);
    let legs: Vec<&String> = seen
        .iter()
        .filter(|(_, c)| c.wheel.is_none())
        .map(|(d, _)| d)
        .collect();
    assert!(
        !legs.is_empty(),
        "no non-wheel contact with the wall; seen: {seen:?}"
    );
    // Pholus's front knees point forward, ahead of the wheel rims: the thigh (knee cylinder) or
    // the shank of a front leg hits first.
    assert!(
        legs.iter()
            .any(|d| (d.starts_with("thigh_") || d.starts_with("shank_"))
                && d.contains("the side of obstacle 0 (wall)")),
        "{legs:?}"
    );
}

#[test]
fn standing_on_a_platform_reports_the_wheels_on_its_top() {
    let scene = Scene::with_obstacles(vec![BoxObstacle::on_ground(
        "platform", 0.0, 0.0, 0.0, 1.5, 1.0, 0.15,
    )]);
    let mut sim = common::pholus(&scene, &SimSettings::default());
    let mut q = sim.ground_truth().q.clone();
    q[2] += 0.15;
    sim.reset(&q).unwrap();
    sim.step_n(1000);
    let wheels = sim.wheels().to_vec();
    for (k, w) in wheels.iter().enumerate() {
        assert!(w.in_contact, "wheel {k}");
        assert_eq!(
            w.partner,
            Some(ContactPartner::Obstacle {
                index: 0,
                face: ObstacleFace::Top
            }),
            "wheel {k}"
        );
        assert!(
            (w.position.z - 0.15).abs() < 2e-3,
            "wheel {k} contact height {}",
            w.position.z
        );
    }
    assert!(sim.contacts().iter().all(|c| c.wheel.is_some()));
}

#[test]
fn a_planner_terrain_becomes_the_same_scene_and_back() {
    use hylo_dynamics::terrain::{Obstacle, Terrain};
    use nalgebra::Vector3;
    let mut terrain = Terrain::new(0.05, 4);
    terrain
        .push(Obstacle::resting(
            1.2,
            0.3,
            0.05,
            0.2,
            Vector3::new(1.2, 0.3, 0.15),
        ))
        .unwrap();
    let scene = Scene::from_terrain(&terrain);
    assert_eq!(scene.ground_height, 0.05);
    assert_eq!(scene.obstacles[0].name, "obstacle_0");
    assert!((scene.obstacles[0].top_height() - 0.20).abs() < 1e-12);
    let back = scene.terrain(4).unwrap();
    assert_eq!(back.obstacles(), terrain.obstacles());
    assert_eq!(back.ground_height(), 0.05);

    // The robot stands on the raised ground, and MuJoCo's box is where the terrain says.
    let mut sim = common::pholus(&scene, &SimSettings::default());
    sim.step_n(500);
    let wheels = sim.wheels().to_vec();
    for w in &wheels {
        assert_eq!(w.partner, Some(ContactPartner::Floor));
        assert!(
            (w.position.z - 0.05).abs() < 2e-3,
            "contact at z = {}",
            w.position.z
        );
    }
    let model = sim.mj_model();
    let g = (0..model.ffi().ngeom as usize)
        .find(|&g| sim.geom_name(g) == "obstacle_0")
        .unwrap();
    let p = sim.mj_data().geom_xpos()[g];
    let c = terrain.obstacles()[0].world_from_box.translation.vector;
    assert!((Vector3::new(p[0], p[1], p[2]) - c).norm() < 1e-12);
    assert!((terrain.height_at(1.2, 0.3) - 0.20).abs() < 1e-9);
}
