//! The published facts of Pholus (paper Sec. IV; Centauro-derived leg geometry), checked from the
//! model's own kinematics. Where the leg geometry and a published figure cannot both hold, the leg
//! geometry is kept; those figures are pinned to the model's value here, with the published one
//! beside it.

use crate::common;

use hylo_robot::{neutral_configuration, FrameId, JointId, Kinematics, Placements, RobotModel};
use nalgebra::{DVector, Vector3};

const LEGS: [&str; 4] = ["lf", "rf", "lh", "rh"];
const WHEEL_RADIUS: f64 = 0.078;
const WHEEL_WIDTH: f64 = 0.07;
/// Published (paper Sec. IV).
const PUBLISHED_MASS: f64 = 92.0;
const PUBLISHED_SHOULDER_WIDTH: f64 = 0.61;
const PUBLISHED_PELVIS_LENGTH: f64 = 0.61;
const PUBLISHED_HEIGHT_STRAIGHT: f64 = 1.71;
const PUBLISHED_HEIGHT_SQUAT: f64 = 1.12;
/// What the Centauro leg geometry gives for the lowest standing posture (knees at their flexion
/// limit, wheels under the hips, steering axes vertical): the published squat height cannot hold
/// with a 0.30 m thigh, 0.20 m shank and 0.237 m ankle-to-wheel segment.
const MODEL_HEIGHT_SQUAT: f64 = 1.4137;
/// Distance between the front and hind hip-yaw axes (x = ±0.25 m, from Centauro): the published
/// "overall pelvis length" of 0.61 m is the pelvis body's length, checked separately below.
const MODEL_HIP_SPACING: f64 = 0.50;

fn q_neutral(model: &RobotModel) -> DVector<f64> {
    let mut q = DVector::zeros(model.nq());
    neutral_configuration(model, q.as_mut_slice());
    q
}

fn joint(model: &RobotModel, name: &str) -> JointId {
    model
        .joint_id(name)
        .unwrap_or_else(|| panic!("no joint {name}"))
}

fn frame(model: &RobotModel, name: &str) -> FrameId {
    Kinematics::frame_id(model, name).unwrap_or_else(|| panic!("no frame {name}"))
}

#[test]
fn dof_and_joint_names() {
    let model = common::pholus();
    assert_eq!(model.dof(), 41);
    assert_eq!((model.nq(), model.nv()), (48, 47));
    let mut expected = Vec::new();
    for leg in LEGS {
        for j in [
            "hip_yaw",
            "hip_pitch",
            "knee_pitch",
            "ankle_pitch",
            "ankle_yaw",
            "wheel",
        ] {
            expected.push(format!("{j}_{leg}"));
        }
    }
    expected.push("torso_yaw".to_owned());
    expected.push("neck_yaw".to_owned());
    expected.push("neck_pitch".to_owned());
    for side in ["l", "r"] {
        for i in 1..=7 {
            expected.push(format!("arm_{side}_{i}"));
        }
    }
    let names: Vec<&str> = Kinematics::joint_names(&model).collect();
    assert_eq!(names, expected);
    for leg in LEGS {
        assert_eq!(
            model.joint(joint(&model, &format!("wheel_{leg}"))).kind,
            hylo_robot::JointKind::Continuous
        );
    }
    assert_eq!(model.name(), "pholus");
    assert_eq!(model.bodies()[0].name, "pelvis");
}

#[test]
fn total_mass() {
    let model = common::pholus();
    assert!(
        (model.total_mass() - PUBLISHED_MASS).abs() < 1e-9,
        "mass {}",
        model.total_mass()
    );
}

#[test]
fn shoulder_width_and_arm_axis_tilt() {
    let model = common::pholus();
    let mut ws = model.new_workspace();
    let q = q_neutral(&model);
    let fk = model.forward_kinematics(&mut ws, q.as_slice()).unwrap();
    let l = fk.joint_origin(joint(&model, "arm_l_1"));
    let r = fk.joint_origin(joint(&model, "arm_r_1"));
    assert!(
        ((l - r).norm() - PUBLISHED_SHOULDER_WIDTH).abs() < 1e-9,
        "shoulder width {}",
        (l - r).norm()
    );
    for (name, lateral) in [("arm_l_1", Vector3::y()), ("arm_r_1", -Vector3::y())] {
        let a = fk.joint_axis(joint(&model, name));
        let tilt = a.dot(&lateral).clamp(-1.0, 1.0).acos().to_degrees();
        assert!(
            (tilt - 10.0).abs() < 1e-6,
            "{name} tilted {tilt} deg from the lateral axis"
        );
    }
}

#[test]
fn hip_yaw_origins_and_pelvis_length() {
    let model = common::pholus();
    let mut ws = model.new_workspace();
    let q = q_neutral(&model);
    let fk = model.forward_kinematics(&mut ws, q.as_slice()).unwrap();
    for (leg, sx, sy) in [
        ("lf", 1.0, 1.0),
        ("rf", 1.0, -1.0),
        ("lh", -1.0, 1.0),
        ("rh", -1.0, -1.0),
    ] {
        let o = fk.joint_origin(joint(&model, &format!("hip_yaw_{leg}")));
        assert!(
            (o.x - 0.25 * sx).abs() < 1e-12 && (o.y - 0.125 * sy).abs() < 1e-12,
            "hip_yaw_{leg} at {o}"
        );
    }
    let front = fk.joint_origin(joint(&model, "hip_yaw_lf"));
    let hind = fk.joint_origin(joint(&model, "hip_yaw_lh"));
    let spacing = (front - hind).norm();
    assert!((spacing - MODEL_HIP_SPACING).abs() < 1e-12);
    // The overall pelvis length is the pelvis body's (box) length.
    let robot = urdf_rs::read_file(common::pholus_urdf()).unwrap();
    let pelvis = robot.links.iter().find(|l| l.name == "pelvis").unwrap();
    let urdf_rs::Geometry::Box { size } = &pelvis.collision[0].geometry else {
        panic!("pelvis collision is not a box")
    };
    assert!((size[0] - PUBLISHED_PELVIS_LENGTH).abs() < 1e-12);
    println!(
        "pelvis: body length {:.3} m (published {PUBLISHED_PELVIS_LENGTH}); hip-yaw spacing {spacing:.3} m",
        size[0]
    );
}

#[test]
fn neutral_pose_is_a_standing_pose() {
    let model = common::pholus();
    let mut ws = model.new_workspace();
    let q = q_neutral(&model);
    let fk = model.forward_kinematics(&mut ws, q.as_slice()).unwrap();
    for (leg, sx, sy) in [
        ("lf", 1.0, 1.0),
        ("rf", 1.0, -1.0),
        ("lh", -1.0, 1.0),
        ("rh", -1.0, -1.0),
    ] {
        let hub = fk
            .frame_pose(frame(&model, &format!("wheel_hub_{leg}")))
            .translation
            .vector;
        let target = Vector3::new(0.25 * sx, 0.22 * sy, -0.86);
        assert!(
            (hub - target).abs().max() < 0.015,
            "wheel_hub_{leg} at {hub}"
        );
        // The hub sits at the wheel joint, its frame turns with steering only.
        let wheel_origin = fk.joint_origin(joint(&model, &format!("wheel_{leg}")));
        assert!((hub - wheel_origin).norm() < 1e-12);
        // Spin axis lateral, steering axis vertical.
        let spin = fk.joint_axis(joint(&model, &format!("wheel_{leg}")));
        assert!(
            (spin.into_inner() - Vector3::y()).norm() < 1e-12,
            "spin axis {spin:?}"
        );
        let steer = fk.joint_axis(joint(&model, &format!("ankle_yaw_{leg}")));
        assert!((steer.into_inner() - Vector3::z()).norm() < 1e-12);
        // Knees bent in Centauro's sense: front knees ahead of the hip-to-wheel line, hind behind.
        let knee = fk.joint_origin(joint(&model, &format!("knee_pitch_{leg}")));
        let hip = fk.joint_origin(joint(&model, &format!("hip_pitch_{leg}")));
        assert!((knee.x - hip.x) * sx > 0.03, "knee_pitch_{leg} at {knee}");
        // Knee not at a limit (not straight) and the wheel right below the hip pitch axis.
        assert!((hub.x - hip.x).abs() < 1e-9);
    }
    // CoM well inside the support rectangle.
    let com = fk.com();
    assert!(com.x.abs() < 0.03 && com.y.abs() < 1e-9, "CoM {com}");
    println!("neutral CoM {:?}", com.as_slice());
}

/// Sets leg `leg` so that its knee sits at `knee` and its wheel is right below the hip-pitch axis
/// with a vertical steering axis (hip + knee + ankle pitch = 0, all pitch axes being parallel).
fn place_leg(model: &RobotModel, q: &mut DVector<f64>, leg: &str, knee: f64) {
    let (hp, kp, ap) = (
        model.joint_idx_q(joint(model, &format!("hip_pitch_{leg}"))),
        model.joint_idx_q(joint(model, &format!("knee_pitch_{leg}"))),
        model.joint_idx_q(joint(model, &format!("ankle_pitch_{leg}"))),
    );
    let hub = frame(model, &format!("wheel_hub_{leg}"));
    let hip = joint(model, &format!("hip_pitch_{leg}"));
    let mut ws = model.new_workspace();
    let mut offset = |q: &mut DVector<f64>, h: f64| {
        q[hp] = h;
        q[kp] = knee;
        q[ap] = -(h + knee);
        let fk = model.forward_kinematics(&mut ws, q.as_slice()).unwrap();
        fk.frame_pose(hub).translation.x - fk.joint_origin(hip).x
    };
    // Bisection on the hip pitch over a bracket found by scanning.
    let mut lo = -2.0;
    let f_lo = offset(q, lo);
    let mut hi = lo;
    while hi < 2.0 {
        hi += 0.05;
        if offset(q, hi).signum() != f_lo.signum() {
            break;
        }
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if offset(q, mid).signum() == f_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let residual = offset(q, 0.5 * (lo + hi));
    assert!(residual.abs() < 1e-9);
}

/// Ground to the top of the head: `head_top` z minus the lowest wheel's bottom.
fn height(model: &RobotModel, q: &DVector<f64>) -> f64 {
    let mut ws = model.new_workspace();
    let fk = model.forward_kinematics(&mut ws, q.as_slice()).unwrap();
    let top = fk.frame_pose(frame(model, "head_top")).translation.z;
    let ground = LEGS
        .iter()
        .map(|leg| {
            fk.frame_pose(frame(model, &format!("wheel_hub_{leg}")))
                .translation
                .z
                - WHEEL_RADIUS
        })
        .fold(f64::INFINITY, f64::min);
    top - ground
}

#[test]
fn heights_straight_and_in_full_squat() {
    let model = common::pholus();
    let mut straight = q_neutral(&model);
    let mut squat = q_neutral(&model);
    for leg in LEGS {
        let lim = model
            .joint(joint(&model, &format!("knee_pitch_{leg}")))
            .limits;
        // Front knees flex positively, hind knees negatively: the extension limit is the one nearer 0.
        let (extended, flexed) = if lim.upper.abs() < lim.lower.abs() {
            (lim.upper, lim.lower)
        } else {
            (lim.lower, lim.upper)
        };
        place_leg(&model, &mut straight, leg, extended);
        place_leg(&model, &mut squat, leg, flexed);
    }
    let h_straight = height(&model, &straight);
    let h_squat = height(&model, &squat);
    println!(
        "height with straight legs {h_straight:.4} m (published {PUBLISHED_HEIGHT_STRAIGHT}), in full squat \
         {h_squat:.4} m (published {PUBLISHED_HEIGHT_SQUAT}; moved by {:+.3} m to keep the leg geometry)",
        h_squat - PUBLISHED_HEIGHT_SQUAT
    );
    assert!(
        (h_straight - PUBLISHED_HEIGHT_STRAIGHT).abs() < 1e-3,
        "straight {h_straight}"
    );
    assert!(
        (h_squat - MODEL_HEIGHT_SQUAT).abs() < 1e-3,
        "squat {h_squat}"
    );
}

#[test]
fn wheels_and_collision_geometry() {
    let robot = urdf_rs::read_file(common::pholus_urdf()).unwrap();
    for leg in LEGS {
        let wheel = robot
            .links
            .iter()
            .find(|l| l.name == format!("wheel_link_{leg}"))
            .unwrap();
        assert_eq!(wheel.collision.len(), 1);
        let c = &wheel.collision[0];
        let urdf_rs::Geometry::Cylinder { radius, length } = c.geometry else {
            panic!("wheel is not a cylinder")
        };
        assert_eq!((radius, length), (WHEEL_RADIUS, WHEEL_WIDTH));
        // The cylinder's own axis (z of its origin) along the spin axis y.
        let [r, p, y] = *c.origin.rpy;
        let axis = nalgebra::Rotation3::from_euler_angles(r, p, y) * Vector3::z();
        assert!(axis.y.abs() > 1.0 - 1e-12, "wheel cylinder axis {axis}");
    }
    for link in &robot.links {
        for c in &link.collision {
            assert!(
                matches!(
                    c.geometry,
                    urdf_rs::Geometry::Box { .. } | urdf_rs::Geometry::Cylinder { .. }
                ),
                "{} has a collision shape other than a box or cylinder",
                link.name
            );
        }
    }
}

#[test]
fn inertias_are_physical_and_bodies_not_too_light() {
    let model = common::pholus();
    for body in model.bodies() {
        let i = &body.inertia;
        assert!(i.mass >= 0.4, "body {} weighs {} kg", body.name, i.mass);
        let eig = i.rotational.symmetric_eigenvalues();
        assert!(
            eig.min() > 0.0,
            "{}: inertia not positive definite",
            body.name
        );
        let (a, b, c) = (eig[0], eig[1], eig[2]);
        assert!(
            a + b >= c && a + c >= b && b + c >= a,
            "{}: triangle inequality fails {eig}",
            body.name
        );
    }
    let robot = urdf_rs::read_file(common::pholus_urdf()).unwrap();
    for link in &robot.links {
        let m = link.inertial.mass.value;
        assert!(m == 0.0 || m >= 0.2, "link {} weighs {m} kg", link.name);
        if m == 0.0 {
            assert!(
                link.collision.is_empty(),
                "massless link {} has collision geometry",
                link.name
            );
        }
    }
}

#[test]
fn limits_are_realistic() {
    let model = common::pholus();
    for j in model.joints() {
        let l = j.limits;
        assert!(
            l.effort.is_finite() && l.effort >= 20.0 && l.effort <= 400.0,
            "{}: effort {}",
            j.name,
            l.effort
        );
        assert!(
            l.velocity.is_finite() && l.velocity >= 3.0 && l.velocity <= 25.0,
            "{}: velocity {}",
            j.name,
            l.velocity
        );
        if j.kind == hylo_robot::JointKind::Revolute {
            assert!(
                l.lower < 0.0 && l.upper > 0.0,
                "{}: neutral pose outside the limits",
                j.name
            );
        }
    }
}
