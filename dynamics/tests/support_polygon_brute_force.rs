//! Support polygons against an independent brute force: an edge of the convex hull is a pair of
//! points with all others on one side (O(n³)), and the signed margin is the distance to the
//! nearest such edge. Random contact sets of every size up to 8 legs, also near-degenerate ones.

use hylo_dynamics::{SupportKind, SupportPolygon};
use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn cross(o: Vector2<f64>, a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// Hull edges (as ordered pairs with every point on the left or on the line) by brute force.
fn brute_edges(p: &[Vector2<f64>]) -> Vec<(Vector2<f64>, Vector2<f64>)> {
    let mut edges = vec![];
    for i in 0..p.len() {
        for j in 0..p.len() {
            if i == j || (p[i] - p[j]).norm() < 1e-9 {
                continue;
            }
            if p.iter().all(|&q| cross(p[i], p[j], q) >= -1e-12) {
                // keep only maximal edges: no other point strictly beyond the ends on the line
                let d = p[j] - p[i];
                let maximal = p.iter().all(|&q| {
                    cross(p[i], p[j], q).abs() > 1e-12 || {
                        let s = (q - p[i]).dot(&d) / d.norm_squared();
                        (-1e-12..=1.0 + 1e-12).contains(&s)
                    }
                });
                let dup = edges.iter().any(|(a, b): &(Vector2<f64>, Vector2<f64>)| {
                    (a - p[i]).norm() < 1e-12 && (b - p[j]).norm() < 1e-12
                });
                if maximal && !dup {
                    edges.push((p[i], p[j]));
                }
            }
        }
    }
    edges
}

fn seg_dist(z: Vector2<f64>, a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    let ab = b - a;
    let s = ((z - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (z - (a + ab * s)).norm()
}

#[test]
fn hull_and_margin_match_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(2020);
    let mut polygons = 0;
    for trial in 0..3000 {
        let legs = 1 + trial % 8;
        let pts: Vec<Vector3<f64>> = (0..legs)
            .map(|_| {
                if trial % 5 == 0 {
                    // on a lattice: many collinear and duplicate points
                    Vector3::new(
                        rng.gen_range(-2..=2) as f64 * 0.1,
                        rng.gen_range(-2..=2) as f64 * 0.1,
                        0.0,
                    )
                } else {
                    Vector3::new(
                        rng.gen_range(-0.5..0.5),
                        rng.gen_range(-0.5..0.5),
                        rng.gen_range(0.0..0.2),
                    )
                }
            })
            .collect();
        let contacts: Vec<bool> = (0..legs).map(|_| rng.gen_bool(0.8)).collect();
        let mut sp = SupportPolygon::with_capacity(legs);
        sp.set_contacts(&pts, &contacts);
        let xy: Vec<Vector2<f64>> = pts
            .iter()
            .zip(&contacts)
            .filter(|(_, &c)| c)
            .map(|(p, _)| p.xy())
            .collect();
        if sp.kind() != SupportKind::Polygon {
            // degenerate: all points on one line (or one point)
            if xy.len() >= 3 {
                let (a, b) = (sp.vertices()[0], *sp.vertices().last().unwrap());
                for q in &xy {
                    assert!(
                        seg_dist(*q, a, b) < 1e-9,
                        "trial {trial}: point off the degenerate support"
                    );
                }
            }
            continue;
        }
        polygons += 1;
        let edges = brute_edges(&xy);
        assert_eq!(
            edges.len(),
            sp.vertices().len(),
            "trial {trial}: edge count"
        );
        for e in sp.edges() {
            assert!(
                edges.iter().any(|(a, b)| {
                    let d = (b - a).normalize();
                    (Vector2::new(d.y, -d.x) - e.normal).norm() < 1e-9
                        && (e.normal.dot(a) - e.offset).abs() < 1e-9
                }),
                "trial {trial}: edge {e:?} is not a hull edge"
            );
        }
        for _ in 0..20 {
            let z = Vector2::new(rng.gen_range(-0.8..0.8), rng.gen_range(-0.8..0.8));
            let inside = edges.iter().all(|(a, b)| cross(*a, *b, z) >= 0.0);
            let boundary = edges
                .iter()
                .map(|(a, b)| seg_dist(z, *a, *b))
                .fold(f64::INFINITY, f64::min);
            let expect = if inside { boundary } else { -boundary };
            assert!(
                (sp.margin(&z) - expect).abs() < 1e-9,
                "trial {trial}: margin {} vs {expect}",
                sp.margin(&z)
            );
        }
        // the centroid is inside
        let c = sp.centroid().unwrap();
        assert!(sp.margin(&c) > 0.0);
    }
    assert!(polygons > 1500);
}
