//! Support polygons: the convex hull of the supporting contact points, $\operatorname{conv}\{\mathbf
//! r_i\}$ of paper Eqs. 10-11, its edges as half-planes, a shrink margin, the centroid used as the ZMP
//! reference (paper Eq. 13) and the signed stability margin of a ZMP.
//!
//! With fewer than three (non-collinear) contacts the support has no interior: a segment (two
//! contacts, as in pace- or bounding-like crossings, paper Fig. 3 b-c) or a point. Its hard ZMP
//! constraint is then a band of settable half-width around the segment or point
//! ([`SupportPolygon::zmp_constraints`]).
//!
//! Everything is computed in the horizontal plane (x, y) of the world frame, in metres. A
//! [`SupportPolygon`] is sized once for a maximal number of contacts (the robot's number of legs) and
//! refilled in place; nothing allocates after [`SupportPolygon::with_capacity`].

use nalgebra::{Vector2, Vector3};

/// Distance below which points are taken as coincident or collinear (m).
pub const GEOMETRY_TOLERANCE: f64 = 1e-9;

/// The shape of a support region.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum SupportKind {
    /// No supporting contact (flight): no ZMP constraint exists.
    #[default]
    None,
    /// One contact, or all contacts coincide.
    Point,
    /// Two contacts, or all contacts on one line.
    Segment,
    /// Three or more contacts spanning an area.
    Polygon,
}

/// A closed half-plane $\mathbf n \cdot \mathbf p \le o$ with unit outward normal $\mathbf n$.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct HalfPlane {
    /// Unit outward normal.
    pub normal: Vector2<f64>,
    /// Offset $o$ (m).
    pub offset: f64,
}

impl HalfPlane {
    /// Signed distance of `p` to the boundary line: $o - \mathbf n\cdot\mathbf p$, positive inside.
    #[inline]
    pub fn distance(&self, p: &Vector2<f64>) -> f64 {
        self.offset - self.normal.dot(p)
    }
}

/// One linear ZMP constraint row $l \le \mathbf a \cdot \mathbf Z \le u$ (bounds may be infinite).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct ZmpRow {
    /// Row direction $\mathbf a$ (unit).
    pub normal: Vector2<f64>,
    /// Lower bound $l$ (m), possibly $-\infty$.
    pub lower: f64,
    /// Upper bound $u$ (m), possibly $+\infty$.
    pub upper: f64,
}

impl ZmpRow {
    /// Row that constrains nothing.
    pub const FREE: ZmpRow = ZmpRow {
        normal: Vector2::new(0.0, 0.0),
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
    };
}

/// Why a hard ZMP constraint cannot be formed.
#[derive(Copy, Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ZmpConstraintError {
    /// The shrink margin leaves nothing of the polygon (it is smaller than twice the margin).
    #[error("the support polygon collapses under the shrink margin")]
    Collapsed,
}

/// The support region of one instant, stored in place.
#[derive(Clone, Debug, PartialEq)]
pub struct SupportPolygon {
    capacity: usize,
    kind: SupportKind,
    /// Counter-clockwise vertices; the first `len` are valid (hull construction uses the rest).
    vertices: Vec<Vector2<f64>>,
    len: usize,
    /// `edges[i]` runs from vertex `i` to vertex `i + 1` (Polygon only).
    edges: Vec<HalfPlane>,
    /// Hull input (contacts, or shrink candidates).
    scratch: Vec<Vector2<f64>>,
}

#[inline]
fn cross(o: &Vector2<f64>, a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// Distance from `p` to the segment `a`–`b`.
fn distance_to_segment(p: &Vector2<f64>, a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    let ab = b - a;
    let l2 = ab.norm_squared();
    if l2 <= 0.0 {
        return (p - a).norm();
    }
    let s = ((p - a).dot(&ab) / l2).clamp(0.0, 1.0);
    (p - (a + ab * s)).norm()
}

impl SupportPolygon {
    /// An empty support region for at most `max_contacts` contacts.
    ///
    /// # Allocation
    /// Allocates its buffers here, once.
    pub fn with_capacity(max_contacts: usize) -> Self {
        // Shrinking intersects every pair of edge lines: up to c(c-1)/2 candidate vertices.
        let scratch = max_contacts.max(max_contacts * max_contacts.saturating_sub(1) / 2);
        Self {
            capacity: max_contacts,
            kind: SupportKind::None,
            vertices: vec![Vector2::zeros(); 2 * scratch + 1],
            len: 0,
            edges: vec![
                HalfPlane {
                    normal: Vector2::zeros(),
                    offset: 0.0
                };
                max_contacts.max(1)
            ],
            scratch: vec![Vector2::zeros(); scratch.max(1)],
        }
    }

    /// Maximal number of contacts.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Shape of the region.
    pub fn kind(&self) -> SupportKind {
        self.kind
    }

    /// Counter-clockwise vertices (polygon), the two ends (segment), the point, or nothing.
    pub fn vertices(&self) -> &[Vector2<f64>] {
        &self.vertices[..self.len]
    }

    /// The edges as half-planes with outward normals (polygon only; empty otherwise).
    pub fn edges(&self) -> &[HalfPlane] {
        match self.kind {
            SupportKind::Polygon => &self.edges[..self.len],
            _ => &[],
        }
    }

    /// Sets the region to the convex hull of the supporting contacts: the points of `points`
    /// (world frame, m; only x and y are used) whose `in_contact` flag is set.
    ///
    /// # Panics
    /// If the two slices differ in length or more contacts are supporting than the capacity.
    ///
    /// # Allocation
    /// None.
    pub fn set_contacts(&mut self, points: &[Vector3<f64>], in_contact: &[bool]) {
        assert_eq!(points.len(), in_contact.len());
        let mut m = 0;
        for (p, &c) in points.iter().zip(in_contact) {
            if c {
                assert!(
                    m < self.capacity,
                    "more contacts than the polygon's capacity"
                );
                self.scratch[m] = Vector2::new(p.x, p.y);
                m += 1;
            }
        }
        self.hull_of_scratch(m);
    }

    /// Sets the region to the convex hull of `points` (x, y; m).
    ///
    /// # Panics
    /// If there are more points than the capacity. Allocation: none.
    pub fn set_points(&mut self, points: &[Vector2<f64>]) {
        assert!(
            points.len() <= self.capacity,
            "more points than the capacity"
        );
        self.scratch[..points.len()].copy_from_slice(points);
        self.hull_of_scratch(points.len());
    }

    /// Andrew's monotone chain on `scratch[..m]`, then classification and edges.
    fn hull_of_scratch(&mut self, m: usize) {
        let pts = &mut self.scratch[..m];
        // insertion sort by (x, y): m is a handful
        for i in 1..pts.len() {
            let mut j = i;
            while j > 0 && (pts[j - 1].x, pts[j - 1].y) > (pts[j].x, pts[j].y) {
                pts.swap(j - 1, j);
                j -= 1;
            }
        }
        let out = &mut self.vertices;
        let mut k = 0usize;
        if m == 0 {
            self.len = 0;
            self.kind = SupportKind::None;
            return;
        }
        // lower hull
        for p in pts.iter() {
            while k >= 2 && cross(&out[k - 2], &out[k - 1], p) <= 0.0 {
                k -= 1;
            }
            out[k] = *p;
            k += 1;
        }
        // upper hull
        let lower_len = k + 1;
        for p in pts.iter().rev().skip(1) {
            while k >= lower_len && cross(&out[k - 2], &out[k - 1], p) <= 0.0 {
                k -= 1;
            }
            out[k] = *p;
            k += 1;
        }
        // the last point repeats the first
        let mut len = if m > 1 { k - 1 } else { 1 };
        // extreme points: the two ends of the sorted order are hull vertices
        let first = pts[0];
        let last = pts[m - 1];
        let diameter = (last - first).norm().max(
            // the sort is lexicographic, so also look at the farthest hull pair
            (0..len)
                .flat_map(|i| (i + 1..len).map(move |j| (i, j)))
                .map(|(i, j)| (out[i] - out[j]).norm())
                .fold(0.0, f64::max),
        );
        if diameter <= GEOMETRY_TOLERANCE {
            out[0] = first;
            len = 1;
            self.kind = SupportKind::Point;
        } else if len < 3 || Self::width(&out[..len]) <= GEOMETRY_TOLERANCE {
            // collinear: the segment between the farthest pair
            let (mut a, mut b, mut d) = (0, 0, -1.0);
            for i in 0..len {
                for j in i + 1..len {
                    let dij = (out[i] - out[j]).norm();
                    if dij > d {
                        (a, b, d) = (i, j, dij);
                    }
                }
            }
            let (pa, pb) = (out[a], out[b]);
            out[0] = pa;
            out[1] = pb;
            len = 2;
            self.kind = SupportKind::Segment;
        } else {
            self.kind = SupportKind::Polygon;
            for i in 0..len {
                let a = out[i];
                let b = out[(i + 1) % len];
                let d = (b - a).normalize();
                // outward normal of a counter-clockwise edge
                let normal = Vector2::new(d.y, -d.x);
                self.edges[i] = HalfPlane {
                    normal,
                    offset: normal.dot(&a),
                };
            }
        }
        self.len = len;
    }

    /// Width of a convex polygon: the smallest, over its edges, of the largest vertex distance to
    /// the edge's line.
    fn width(v: &[Vector2<f64>]) -> f64 {
        let n = v.len();
        let mut w = f64::INFINITY;
        for i in 0..n {
            let a = v[i];
            let b = v[(i + 1) % n];
            let l = (b - a).norm();
            if l <= 0.0 {
                continue;
            }
            let far = v
                .iter()
                .map(|p| cross(&a, &b, p).abs() / l)
                .fold(0.0, f64::max);
            w = w.min(far);
        }
        w
    }

    /// Area (m²): zero unless a polygon.
    pub fn area(&self) -> f64 {
        if self.kind != SupportKind::Polygon {
            return 0.0;
        }
        let v = self.vertices();
        let o = v[0];
        let mut a2 = 0.0;
        for i in 1..v.len() - 1 {
            a2 += cross(&o, &v[i], &v[i + 1]);
        }
        a2 / 2.0
    }

    /// The reference point inside: the area centroid of a polygon, the midpoint of a segment, the
    /// point itself; `None` without contacts.
    pub fn centroid(&self) -> Option<Vector2<f64>> {
        let v = self.vertices();
        match self.kind {
            SupportKind::None => None,
            SupportKind::Point => Some(v[0]),
            SupportKind::Segment => Some((v[0] + v[1]) / 2.0),
            SupportKind::Polygon => {
                // fan triangulation about v0 (relative coordinates for accuracy far from the origin)
                let o = v[0];
                let mut a2 = 0.0;
                let mut c = Vector2::zeros();
                for i in 1..v.len() - 1 {
                    let w = cross(&o, &v[i], &v[i + 1]);
                    a2 += w;
                    c += ((v[i] - o) + (v[i + 1] - o)) * w;
                }
                Some(o + c / (3.0 * a2))
            }
        }
    }

    /// Signed stability margin of the ZMP `z` (m): for a polygon, the distance to the nearest edge
    /// when inside (positive) and minus the distance to the polygon when outside; for a segment or
    /// a point, minus the distance to it (never positive: there is no interior); $-\infty$ without
    /// contacts. Allocation: none.
    pub fn margin(&self, z: &Vector2<f64>) -> f64 {
        let v = self.vertices();
        match self.kind {
            SupportKind::None => f64::NEG_INFINITY,
            SupportKind::Point => -(z - v[0]).norm(),
            SupportKind::Segment => -distance_to_segment(z, &v[0], &v[1]),
            SupportKind::Polygon => {
                let inside = self
                    .edges()
                    .iter()
                    .map(|e| e.distance(z))
                    .fold(f64::INFINITY, f64::min);
                if inside >= 0.0 {
                    inside
                } else {
                    let n = v.len();
                    -(0..n)
                        .map(|i| distance_to_segment(z, &v[i], &v[(i + 1) % n]))
                        .fold(f64::INFINITY, f64::min)
                }
            }
        }
    }

    /// Whether the polygon keeps a non-empty interior set when every edge moves inwards by `margin`
    /// (m); true for `margin <= 0`. Segments, points and empty supports have no interior: false for
    /// `margin > 0`. Allocation: none.
    pub fn survives_shrink(&self, margin: f64) -> bool {
        if margin <= 0.0 {
            return self.kind != SupportKind::None;
        }
        if self.kind != SupportKind::Polygon {
            return false;
        }
        let e = self.edges();
        let tol = GEOMETRY_TOLERANCE;
        for i in 0..e.len() {
            for j in i + 1..e.len() {
                if let Some(p) = Self::intersect(&e[i], &e[j], margin) {
                    if e.iter().all(|h| h.distance(&p) >= margin - tol) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Intersection of the boundary lines of two half-planes moved inwards by `margin`.
    fn intersect(a: &HalfPlane, b: &HalfPlane, margin: f64) -> Option<Vector2<f64>> {
        let det = a.normal.x * b.normal.y - a.normal.y * b.normal.x;
        if det.abs() < 1e-12 {
            return None;
        }
        let (oa, ob) = (a.offset - margin, b.offset - margin);
        // Cramer's rule on [n_a; n_b] p = [o_a; o_b]
        Some(Vector2::new(
            (oa * b.normal.y - a.normal.y * ob) / det,
            (a.normal.x * ob - oa * b.normal.x) / det,
        ))
    }

    /// Writes into `out` the polygon shrunk by `margin` (m): the points at least `margin` inside
    /// every edge. Its kind is [`SupportKind::None`] if nothing is left; segments, points and empty
    /// supports have no interior, so they shrink to nothing for `margin > 0` (and are copied for
    /// `margin <= 0`).
    ///
    /// # Panics
    /// If `out.capacity() < self.capacity()`. Allocation: none.
    pub fn shrink_into(&self, margin: f64, out: &mut SupportPolygon) {
        assert!(out.capacity >= self.capacity, "output polygon too small");
        if self.kind != SupportKind::Polygon || margin == 0.0 {
            if margin > 0.0 {
                out.kind = SupportKind::None;
                out.len = 0;
            } else {
                out.kind = self.kind;
                out.len = self.len;
                out.vertices[..self.len].copy_from_slice(&self.vertices[..self.len]);
                out.edges[..self.edges().len()].copy_from_slice(self.edges());
            }
            return;
        }
        let e = self.edges();
        let mut m = 0;
        for i in 0..e.len() {
            for j in i + 1..e.len() {
                if let Some(p) = Self::intersect(&e[i], &e[j], margin) {
                    if e.iter()
                        .all(|h| h.distance(&p) >= margin - GEOMETRY_TOLERANCE)
                    {
                        out.scratch[m] = p;
                        m += 1;
                    }
                }
            }
        }
        out.hull_of_scratch(m);
    }

    /// The hard ZMP constraint of this support as linear rows $l \le \mathbf a\cdot\mathbf Z \le u$,
    /// written to the front of `out`; returns how many rows were written. Rows of `out` past the
    /// returned count are left untouched (a caller switches them off).
    ///
    /// - Polygon: one row per edge, $\mathbf n_e \cdot \mathbf Z \le o_e - $ `margin` (the polygon
    ///   shrunk by `margin`, m).
    /// - Segment $a$–$b$: the rectangle of half-width `band` (m) around the segment shortened by
    ///   `margin` at each end (to its midpoint if shorter than twice `margin`): two two-sided rows.
    /// - Point: the square of half-width `band` around it: two two-sided rows.
    /// - No contact: no row (the ZMP is undefined in flight).
    ///
    /// At most `max(capacity, 2)` rows are written.
    ///
    /// # Errors
    /// [`ZmpConstraintError::Collapsed`] if the polygon does not survive the shrink.
    ///
    /// # Panics
    /// If `out` is shorter than `max(capacity, 2)`. Allocation: none.
    pub fn zmp_constraints(
        &self,
        margin: f64,
        band: f64,
        out: &mut [ZmpRow],
    ) -> Result<usize, ZmpConstraintError> {
        assert!(out.len() >= self.capacity.max(2), "too few constraint rows");
        let v = self.vertices();
        match self.kind {
            SupportKind::None => Ok(0),
            SupportKind::Point => {
                let p = v[0];
                out[0] = ZmpRow {
                    normal: Vector2::x(),
                    lower: p.x - band,
                    upper: p.x + band,
                };
                out[1] = ZmpRow {
                    normal: Vector2::y(),
                    lower: p.y - band,
                    upper: p.y + band,
                };
                Ok(2)
            }
            SupportKind::Segment => {
                let (a, b) = (v[0], v[1]);
                let l = (b - a).norm();
                let d = (b - a) / l;
                let n = Vector2::new(d.y, -d.x);
                let cut = margin.max(0.0).min(l / 2.0);
                out[0] = ZmpRow {
                    normal: n,
                    lower: n.dot(&a) - band,
                    upper: n.dot(&a) + band,
                };
                out[1] = ZmpRow {
                    normal: d,
                    lower: d.dot(&a) + cut - band,
                    upper: d.dot(&b) - cut + band,
                };
                Ok(2)
            }
            SupportKind::Polygon => {
                if !self.survives_shrink(margin) {
                    return Err(ZmpConstraintError::Collapsed);
                }
                for (row, e) in out.iter_mut().zip(self.edges()) {
                    *row = ZmpRow {
                        normal: e.normal,
                        lower: f64::NEG_INFINITY,
                        upper: e.offset - margin,
                    };
                }
                Ok(self.len)
            }
        }
    }
}

/// Mean height (z, m) of the supporting contacts, `None` if no leg supports: the plane on which the
/// cart-table ZMP is taken and above which the nominal CoM height is kept (paper Sec. IV-B).
/// Allocation: none.
pub fn mean_support_height(points: &[Vector3<f64>], in_contact: &[bool]) -> Option<f64> {
    let (mut sum, mut count) = (0.0, 0usize);
    for (p, &c) in points.iter().zip(in_contact) {
        if c {
            sum += p.z;
            count += 1;
        }
    }
    (count > 0).then(|| sum / count as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn v(x: f64, y: f64) -> Vector2<f64> {
        Vector2::new(x, y)
    }

    #[test]
    fn rectangle_hull_edges_centroid_margin() {
        let mut sp = SupportPolygon::with_capacity(4);
        // given in a scrambled order
        sp.set_points(&[
            v(0.25, -0.22),
            v(-0.25, 0.22),
            v(0.25, 0.22),
            v(-0.25, -0.22),
        ]);
        assert_eq!(sp.kind(), SupportKind::Polygon);
        assert_eq!(sp.vertices().len(), 4);
        assert!((sp.area() - 0.5 * 0.44).abs() < 1e-12);
        let c = sp.centroid().unwrap();
        assert!(c.norm() < 1e-12);
        assert!((sp.margin(&c) - 0.22).abs() < 1e-12);
        assert!((sp.margin(&v(0.35, 0.0)) + 0.10).abs() < 1e-12);
        // outside a corner: Euclidean distance to the corner
        assert!((sp.margin(&v(0.28, 0.26)) + 0.05).abs() < 1e-12);
        for e in sp.edges() {
            assert!((e.normal.norm() - 1.0).abs() < 1e-12);
            assert!(e.distance(&c) > 0.0);
        }
        let mut shrunk = SupportPolygon::with_capacity(4);
        sp.shrink_into(0.05, &mut shrunk);
        assert_eq!(shrunk.kind(), SupportKind::Polygon);
        assert!((shrunk.area() - 0.4 * 0.34).abs() < 1e-12);
        assert!(sp.survives_shrink(0.21));
        assert!(!sp.survives_shrink(0.23));
        sp.shrink_into(0.23, &mut shrunk);
        assert_eq!(shrunk.kind(), SupportKind::None);
    }

    #[test]
    fn degenerate_supports() {
        let mut sp = SupportPolygon::with_capacity(4);
        sp.set_points(&[]);
        assert_eq!(sp.kind(), SupportKind::None);
        assert_eq!(sp.centroid(), None);
        assert_eq!(sp.margin(&v(0.0, 0.0)), f64::NEG_INFINITY);
        sp.set_points(&[v(1.0, 2.0)]);
        assert_eq!(sp.kind(), SupportKind::Point);
        sp.set_points(&[v(1.0, 2.0), v(1.0, 2.0)]);
        assert_eq!(sp.kind(), SupportKind::Point);
        sp.set_points(&[v(0.0, 0.0), v(1.0, 1.0), v(0.5, 0.5)]);
        assert_eq!(sp.kind(), SupportKind::Segment);
        assert_eq!(sp.vertices(), &[v(0.0, 0.0), v(1.0, 1.0)]);
        assert!((sp.margin(&v(1.0, 0.0)) + 0.5f64.sqrt()).abs() < 1e-12);
        assert!(sp.margin(&v(0.3, 0.3)).abs() < 1e-12);
        let mut rows = [ZmpRow::FREE; 4];
        assert_eq!(sp.zmp_constraints(0.05, 0.01, &mut rows), Ok(2));
        // the midpoint satisfies the band, a point 2 cm off the line does not
        let inside = |z: Vector2<f64>, rows: &[ZmpRow]| {
            rows.iter()
                .all(|r| r.lower - 1e-12 <= r.normal.dot(&z) && r.normal.dot(&z) <= r.upper + 1e-12)
        };
        assert!(inside(v(0.5, 0.5), &rows[..2]));
        assert!(!inside(v(0.5 + 0.014, 0.5 - 0.014), &rows[..2]));
        // shortened by the margin at the ends (plus the band)
        assert!(!inside(v(0.02, 0.02), &rows[..2]));
    }

    #[test]
    fn collapsed_thin_triangle() {
        let mut sp = SupportPolygon::with_capacity(4);
        sp.set_points(&[v(0.0, 0.0), v(1.0, 0.0), v(0.5, 0.02)]);
        assert_eq!(sp.kind(), SupportKind::Polygon);
        let mut rows = [ZmpRow::FREE; 4];
        assert_eq!(
            sp.zmp_constraints(0.05, 0.01, &mut rows),
            Err(ZmpConstraintError::Collapsed)
        );
        assert_eq!(sp.zmp_constraints(0.005, 0.01, &mut rows), Ok(3));
    }

    #[test]
    fn random_hulls_contain_their_points() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for cap in 1..=8usize {
            let mut sp = SupportPolygon::with_capacity(cap);
            let mut shrunk = SupportPolygon::with_capacity(cap);
            for _ in 0..200 {
                let m = rng.gen_range(0..=cap);
                let pts: Vec<_> = (0..m)
                    .map(|_| v(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)))
                    .collect();
                sp.set_points(&pts);
                for p in &pts {
                    assert!(sp.margin(p) >= -1e-12, "hull must contain its points");
                }
                if sp.kind() == SupportKind::Polygon {
                    let c = sp.centroid().unwrap();
                    assert!(sp.margin(&c) > 0.0);
                    // counter-clockwise, convex
                    let vs = sp.vertices();
                    for i in 0..vs.len() {
                        let (a, b, c) = (vs[i], vs[(i + 1) % vs.len()], vs[(i + 2) % vs.len()]);
                        assert!(cross(&a, &b, &c) > 0.0);
                    }
                    let margin = rng.gen_range(0.0..0.3);
                    sp.shrink_into(margin, &mut shrunk);
                    assert_eq!(
                        shrunk.kind() != SupportKind::None,
                        sp.survives_shrink(margin)
                    );
                    for q in shrunk.vertices() {
                        assert!((sp.margin(q) - margin) >= -1e-9);
                    }
                    let mut rows = vec![ZmpRow::FREE; cap.max(2)];
                    if let Ok(r) = sp.zmp_constraints(margin, 0.0, &mut rows) {
                        // a point satisfies the rows iff its margin is at least `margin`
                        for _ in 0..20 {
                            let z = v(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0));
                            let ok = rows[..r].iter().all(|row| row.normal.dot(&z) <= row.upper);
                            let mz = sp.margin(&z);
                            if (mz - margin).abs() > 1e-9 {
                                assert_eq!(ok, mz > margin);
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn contacts_and_height() {
        let pts = [
            Vector3::new(0.25, 0.22, 0.0),
            Vector3::new(0.25, -0.22, 0.15),
            Vector3::new(-0.25, 0.22, 0.0),
            Vector3::new(-0.25, -0.22, 0.15),
        ];
        let mut sp = SupportPolygon::with_capacity(4);
        sp.set_contacts(&pts, &[false, true, true, true]);
        assert_eq!(sp.vertices().len(), 3);
        assert!(
            (mean_support_height(&pts, &[false, true, true, true]).unwrap() - 0.1).abs() < 1e-12
        );
        assert_eq!(mean_support_height(&pts, &[false; 4]), None);
    }
}
