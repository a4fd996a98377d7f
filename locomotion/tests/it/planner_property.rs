//! Property test over random obstacles and speeds: no wheel (a cylinder of the model's radius and
//! width) ever intersects an obstacle, and paper Eqs. 2-3 hold at every tick.
//!
//! The verdict comes from an oracle written here from the paper and the generated boxes, not from
//! the planner's own `check_kinematics` or the terrain's height and penetration queries: Eq. 2 as
//! the distance of every pair of feet against $\underline L_{ij}, \bar L_{ij}$, Eq. 3 as a
//! supporting foot's height against the top of the box under it (or the ground), and the wheels
//! as points sampled on their surface against each box. The planner's reported status must agree
//! with the oracle, and `the_oracle_catches_what_it_checks` shows that the oracle fails on
//! outputs that break each property.
use crate::planner_support;

use hylo_dynamics::{Obstacle, Terrain};
use hylo_locomotion::footstep::{
    FootReference, HybridPlanner, LocomotionCommand, MotionMode, PlannerModel, PlannerSettings,
};
use nalgebra::{Vector2, Vector3};
use planner_support::DT;
use proptest::prelude::*;

/// A box resting on the ground (z = 0), as the test generated it.
#[derive(Clone, Copy, Debug)]
struct Block {
    /// Centre of the footprint (m).
    centre: Vector2<f64>,
    /// Yaw (rad).
    yaw: f64,
    /// Length along its x, width along its y, height (m).
    size: Vector3<f64>,
}

impl Block {
    fn obstacle(&self) -> Obstacle {
        Obstacle::resting(self.centre.x, self.centre.y, 0.0, self.yaw, self.size)
    }

    /// `p` in the box's frame: origin at the footprint's centre on the ground, x along its length.
    fn local(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let (s, c) = self.yaw.sin_cos();
        let (dx, dy) = (p.x - self.centre.x, p.y - self.centre.y);
        Vector3::new(c * dx + s * dy, -s * dx + c * dy, p.z)
    }

    /// Whether (x, y) lies on the footprint.
    fn covers(&self, x: f64, y: f64) -> bool {
        let l = self.local(&Vector3::new(x, y, 0.0));
        l.x.abs() <= 0.5 * self.size.x && l.y.abs() <= 0.5 * self.size.y
    }

    /// Distance from `p` to the box (m; zero inside).
    fn distance(&self, p: &Vector3<f64>) -> f64 {
        let l = self.local(p);
        let dx = (l.x.abs() - 0.5 * self.size.x).max(0.0);
        let dy = (l.y.abs() - 0.5 * self.size.y).max(0.0);
        let dz = (-l.z).max(l.z - self.size.z).max(0.0);
        (dx * dx + dy * dy + dz * dz).sqrt()
    }

    /// How deep `p` lies inside the box (m; zero or negative outside).
    fn depth(&self, p: &Vector3<f64>) -> f64 {
        let l = self.local(p);
        (0.5 * self.size.x - l.x.abs())
            .min(0.5 * self.size.y - l.y.abs())
            .min(l.z)
            .min(self.size.z - l.z)
    }
}

/// What the oracle found wrong with one tick's feet, if anything.
#[derive(Clone, Debug, PartialEq)]
enum Violation {
    /// Paper Eq. 2: feet `i` and `j` are `distance` apart, outside $(\underline L_{ij}, \bar L_{ij})$.
    Eq2 { i: usize, j: usize, distance: f64 },
    /// Paper Eq. 3: supporting foot `leg` is `gap` off the surface under it.
    Eq3 { leg: usize, gap: f64 },
    /// The wheel of `leg` reaches `depth` into a box.
    Penetration { leg: usize, depth: f64 },
}

/// Height of the surface at (x, y): the highest box top covering it, else the ground.
fn surface(blocks: &[Block], x: f64, y: f64) -> f64 {
    blocks
        .iter()
        .filter(|b| b.covers(x, y))
        .map(|b| b.size.z)
        .fold(0.0, f64::max)
}

/// Points on the surface of an upright wheel of radius `r` and width `w` whose lowest point is
/// `contact` and which rolls along `heading`: three rims (both faces and the middle) every 2.5°,
/// and rings at a quarter, half and three quarters of the radius on both faces.
fn wheel_points(contact: &Vector3<f64>, heading: f64, r: f64, w: f64) -> Vec<Vector3<f64>> {
    let forward = Vector3::new(heading.cos(), heading.sin(), 0.0);
    let axle = Vector3::z().cross(&forward);
    let hub = contact + r * Vector3::z();
    let mut points = vec![];
    for k in 0..144 {
        let phi = k as f64 * std::f64::consts::TAU / 144.0;
        let radial = phi.cos() * forward + phi.sin() * Vector3::z();
        for s in [-0.5 * w, 0.0, 0.5 * w] {
            points.push(hub + r * radial + s * axle);
        }
        for rho in [0.25, 0.5, 0.75] {
            for s in [-0.5 * w, 0.5 * w] {
                points.push(hub + rho * r * radial + s * axle);
            }
        }
    }
    points
}

/// Paper Eqs. 2-3 and the wheels' clearance of every box, checked on `feet`.
fn oracle(
    model: &PlannerModel,
    tolerance: f64,
    blocks: &[Block],
    feet: &[FootReference],
) -> Vec<Violation> {
    let mut found = vec![];
    for i in 0..feet.len() {
        for j in (i + 1)..feet.len() {
            let distance = (feet[i].position - feet[j].position).norm();
            if !(model.min_distance(i, j) < distance && distance < model.max_distance(i, j)) {
                found.push(Violation::Eq2 { i, j, distance });
            }
        }
    }
    for (leg, f) in feet.iter().enumerate() {
        if f.in_contact {
            let gap = f.position.z - surface(blocks, f.position.x, f.position.y);
            if gap.abs() > tolerance {
                found.push(Violation::Eq3 { leg, gap });
            }
        }
        // Only boxes within the wheel's bounding sphere can hold one of its points (the sphere
        // around the hub through the rims' edges): the others are skipped, which finds the same.
        let (r, w) = (model.wheel_radius, model.wheel_width);
        let hub = f.position + r * Vector3::z();
        let reach = r.hypot(0.5 * w) + 1e-9;
        let near: Vec<&Block> = blocks
            .iter()
            .filter(|b| b.distance(&hub) <= reach)
            .collect();
        if near.is_empty() {
            continue;
        }
        let points = wheel_points(&f.position, f.steering_yaw, r, w);
        let depth = points
            .iter()
            .flat_map(|p| near.iter().map(move |b| b.depth(p)))
            .fold(f64::NEG_INFINITY, f64::max);
        // A point on a face lies at depth 0: allow rounding, not a reach into the box.
        if depth > 1e-6 {
            found.push(Violation::Penetration { leg, depth });
        }
    }
    found
}

fn block() -> impl Strategy<Value = Block> {
    (
        0.8f64..3.0,   // x of the footprint centre
        -0.6f64..0.6,  // y
        -0.4f64..0.4,  // yaw
        0.02f64..1.5,  // length
        0.05f64..1.2,  // width
        0.01f64..0.32, // height (some too tall to cross)
    )
        .prop_map(|(x, y, yaw, lx, ly, h)| Block {
            centre: Vector2::new(x, y),
            yaw,
            size: Vector3::new(lx, ly, h),
        })
}

/// The blocks that leave the start clear (nothing within 0.55 m of the robot), as terrain.
fn clear_of_the_start(blocks: &[Block]) -> (Vec<Block>, Terrain) {
    let mut kept = vec![];
    let mut terrain = Terrain::default();
    for b in blocks {
        let mut t = Terrain::default();
        t.push(b.obstacle()).unwrap();
        if t.prisms()[0].signed_distance(&Vector2::zeros()) > 0.55 {
            terrain.push(b.obstacle()).unwrap();
            kept.push(*b);
        }
    }
    (kept, terrain)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn no_wheel_ever_intersects_an_obstacle_and_eqs_2_3_hold(
        blocks in proptest::collection::vec(block(), 1..4),
        v in 0.05f64..0.6,
        omega in -0.15f64..0.15,
        drive in proptest::bool::weighted(0.15),
    ) {
        let model = hylo_testkit::pholus::planner_model();
        let settings = PlannerSettings::default();
        let (blocks, terrain) = clear_of_the_start(&blocks);
        let mut planner = HybridPlanner::new(&model, &settings).unwrap();
        planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
        let mode = if drive { MotionMode::Drive } else { MotionMode::HybridCrossing };
        let cmd = LocomotionCommand::new(mode, v, 0.0, omega);
        for k in 1..=(20.0 / DT) as usize {
            let out = planner.tick(k as f64 * DT, &cmd, &terrain).unwrap();
            prop_assert!(out.is_finite());
            let found = oracle(&model, settings.surface_tolerance, &blocks, &out.feet);
            prop_assert!(found.is_empty(), "t = {}: {:?}", out.time, found);
            prop_assert!(
                out.status.kinematics.holds(),
                "t = {}: the planner reports {:?}, the oracle finds none",
                out.time,
                out.status.kinematics
            );
        }
    }
}

/// The oracle is not vacuous: on a planner's real output it finds nothing, and it finds each kind
/// of violation once the output is broken that way.
#[test]
fn the_oracle_catches_what_it_checks() {
    let model = hylo_testkit::pholus::planner_model();
    let settings = PlannerSettings::default();
    let brick = Block {
        centre: Vector2::new(1.5, 0.222),
        yaw: 0.0,
        size: Vector3::new(0.4, 0.3, 0.1),
    };
    let (blocks, terrain) = clear_of_the_start(&[brick]);
    assert_eq!(blocks.len(), 1);
    let mut planner = HybridPlanner::new(&model, &settings).unwrap();
    planner.reset_nominal(0.0, 0.0, 0.0, 0.0, &terrain);
    let cmd = LocomotionCommand::new(MotionMode::Drive, 0.2, 0.0, 0.0);
    let feet = planner.tick(DT, &cmd, &terrain).unwrap().feet.clone();
    let tol = settings.surface_tolerance;
    assert_eq!(oracle(&model, tol, &blocks, &feet), vec![]);

    // Eq. 2: LF brought within 0.15 m of RF.
    let mut close = feet.clone();
    close[0].position = close[1].position + Vector3::new(0.0, 0.15, 0.0);
    assert!(oracle(&model, tol, &blocks, &close)
        .iter()
        .any(|v| matches!(v, Violation::Eq2 { i: 0, j: 1, .. })));

    // Eq. 3: a supporting foot 1 cm above the ground.
    let mut floating = feet.clone();
    floating[2].position.z += 0.01;
    assert!(oracle(&model, tol, &blocks, &floating)
        .iter()
        .any(|v| matches!(v, Violation::Eq3 { leg: 2, .. })));

    // Eq. 3 on a box top: a supporting foot on the ground where the brick stands.
    let mut under = feet.clone();
    under[0].position = Vector3::new(1.5, 0.222, 0.0);
    assert!(oracle(&model, tol, &blocks, &under)
        .iter()
        .any(|v| matches!(v, Violation::Eq3 { leg: 0, .. })));

    // A wheel pushed 2 cm into the brick's side (lifted, so that only the clearance is at stake).
    let mut into = feet.clone();
    into[0].in_contact = false;
    into[0].position = Vector3::new(1.3 - model.wheel_radius + 0.02, 0.222, 0.0);
    assert!(oracle(&model, tol, &blocks, &into)
        .iter()
        .any(|v| matches!(v, Violation::Penetration { leg: 0, depth } if *depth > 0.015)));
}
