//! The robot's collision primitives and the poser of `hylo run --rerun`'s replay: the primitives
//! are the simulated ones (wheels marked, poses in their link's frame), and the poser puts the
//! links where the simulation does at the same configuration.

use crate::common;

use hylo_sim::{GeomShape, InputError, Scene, SimSettings};
use nalgebra::UnitQuaternion;

#[test]
fn the_primitives_are_the_simulated_ones_with_the_wheels_marked() {
    let sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let geoms = sim.robot_geoms();
    assert!(!geoms.is_empty());
    for w in 0..sim.wheel_count() {
        let wheel: Vec<_> = geoms.iter().filter(|g| g.wheel == Some(w)).collect();
        assert!(!wheel.is_empty(), "wheel {w} has a primitive");
        for g in wheel {
            // the wheel's round primitive has the radius the simulation reports
            let r = match g.shape {
                GeomShape::Cylinder { radius, .. } | GeomShape::Sphere { radius } => radius,
                GeomShape::Ellipsoid { radii } => radii.x.max(radii.z),
                ref other => panic!("wheel {w}: {other:?}"),
            };
            assert!((r - sim.wheel_radius(w)).abs() < 1e-9, "{}: {r}", g.name);
        }
    }
    for g in &geoms {
        assert!(
            g.link > 0 && g.link < sim.link_count(),
            "{}: a robot link",
            g.name
        );
        assert!(
            g.name.starts_with(&format!("{}/", sim.link_name(g.link))),
            "{}",
            g.name
        );
        assert!(
            !matches!(g.shape, GeomShape::Other),
            "{}: a primitive",
            g.name
        );
    }
    assert_eq!(sim.link_name(sim.root_link()), "pelvis");
}

#[test]
fn the_poser_puts_the_links_where_the_simulation_does() {
    let mut sim = common::pholus(&Scene::flat(), &SimSettings::default());
    let mut q = vec![0.0; 7 + sim.dof()];
    let rot = UnitQuaternion::from_euler_angles(0.1, -0.2, 0.7);
    q[..3].copy_from_slice(&[0.3, -0.2, 1.1]);
    q[3..7].copy_from_slice(&[rot.i, rot.j, rot.k, rot.w]);
    for (j, v) in q[7..].iter_mut().enumerate() {
        *v = 0.1 * ((j % 5) as f64 - 2.0);
    }
    sim.reset(&q).expect("valid configuration");
    let mut poser = sim.poser();
    poser.set_configuration(&q).expect("valid configuration");
    for link in 1..sim.link_count() {
        let a = sim.link_pose(link);
        let b = poser.link_pose(link);
        assert!(
            (a.translation.vector - b.translation.vector).norm() < 1e-9
                && a.rotation.angle_to(&b.rotation) < 1e-9,
            "{}: {a} vs {b}",
            sim.link_name(link)
        );
    }
    // a bad configuration is refused and the poses stay
    let before = poser.link_pose(sim.root_link());
    let mut bad = q.clone();
    bad[2] = f64::NAN;
    assert!(matches!(
        poser.set_configuration(&bad),
        Err(InputError::NonFinite { .. })
    ));
    assert!(matches!(
        poser.set_configuration(&q[..5]),
        Err(InputError::Length { .. })
    ));
    assert_eq!(poser.link_pose(sim.root_link()), before);
}
