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

/// What [`SupportPolygon::update_contacts`] had to do.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum SupportUpdate {
    /// Same contacts, same points: nothing changed.
    Unchanged,
    /// Same contacts, every point moved by the same vector (rolling or standing feet carried
    /// along): vertices and offsets moved, edge normals kept bit for bit.
    Translated,
    /// Same contacts, moved rigidly (turned, and translated) from the shape of the last rebuild,
    /// within [`GEOMETRY_TOLERANCE`]: the same vertices in the same order at their new places,
    /// edge normals and offsets recomputed from them; the shape, and so whether it survives a
    /// shrink, is the one of the last rebuild (a turning robot's support, without a new hull).
    Turned,
    /// The hull was recomputed.
    Rebuilt,
}

/// The support region of one instant, stored in place.
#[derive(Clone, Debug, PartialEq)]
pub struct SupportPolygon {
    capacity: usize,
    kind: SupportKind,
    /// Counter-clockwise vertices; the first `len` are valid (hull construction uses the rest).
    vertices: Vec<Vector2<f64>>,
    /// Input index of every vertex (`usize::MAX` for shrink candidates).
    source: Vec<usize>,
    len: usize,
    /// `edges[i]` runs from vertex `i` to vertex `i + 1` (Polygon); a segment keeps its normal
    /// and direction in `edges[0]` and `edges[1]`.
    edges: Vec<HalfPlane>,
    /// Hull input (contacts, or shrink candidates) and their input indices.
    scratch: Vec<Vector2<f64>>,
    scratch_index: Vec<usize>,
    /// The input of the last rebuild by [`Self::update_contacts`] / [`Self::set_contacts`].
    ref_points: Vec<Vector2<f64>>,
    ref_contacts: Vec<bool>,
    ref_len: usize,
    ref_valid: bool,
    /// Centroid minus vertex 0, computed at each rebuild (a translation keeps it).
    centroid_offset: Vector2<f64>,
    /// The edges were last set by a [`SupportUpdate::Turned`]: they are no longer those of the
    /// reference shape, which a translation would keep.
    turned: bool,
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
        let scratch = max_contacts
            .max(max_contacts * max_contacts.saturating_sub(1) / 2)
            .max(1);
        Self {
            capacity: max_contacts,
            kind: SupportKind::None,
            vertices: vec![Vector2::zeros(); 2 * scratch + 1],
            source: vec![usize::MAX; 2 * scratch + 1],
            len: 0,
            edges: vec![
                HalfPlane {
                    normal: Vector2::zeros(),
                    offset: 0.0
                };
                max_contacts.max(2)
            ],
            scratch: vec![Vector2::zeros(); scratch],
            scratch_index: vec![usize::MAX; scratch],
            ref_points: vec![Vector2::zeros(); max_contacts],
            ref_contacts: vec![false; max_contacts],
            ref_len: 0,
            ref_valid: false,
            centroid_offset: Vector2::zeros(),
            turned: false,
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

    /// Counter-clockwise vertices (polygon; starting at the same contact as the previous polygon
    /// when that contact is still a vertex), the two ends (segment), the point, or nothing.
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
        for (i, (p, &c)) in points.iter().zip(in_contact).enumerate() {
            if c {
                assert!(
                    m < self.capacity,
                    "more contacts than the polygon's capacity"
                );
                self.scratch[m] = Vector2::new(p.x, p.y);
                self.scratch_index[m] = i;
                m += 1;
            }
        }
        self.hull_of_scratch(m);
        self.turned = false;
        if points.len() <= self.capacity {
            for (i, p) in points.iter().enumerate() {
                self.ref_points[i] = Vector2::new(p.x, p.y);
            }
            self.ref_contacts[..points.len()].copy_from_slice(in_contact);
            self.ref_len = points.len();
            self.ref_valid = true;
        } else {
            self.ref_valid = false;
        }
    }

    /// As [`Self::set_contacts`], but cheaper when the contacts are those of the last rebuild,
    /// only carried along by one common translation (within [`GEOMETRY_TOLERANCE`] of it, measured
    /// against the shape of the last rebuild, so that it cannot drift): then the vertices are the new
    /// points and the edge normals stay bit for bit the same, which keeps a QP's constraint matrix
    /// unchanged while the feet roll.
    ///
    /// # Panics
    /// If the slices differ in length or are longer than the capacity. Allocation: none.
    pub fn update_contacts(
        &mut self,
        points: &[Vector3<f64>],
        in_contact: &[bool],
    ) -> SupportUpdate {
        assert_eq!(points.len(), in_contact.len());
        assert!(
            points.len() <= self.capacity,
            "more points than the capacity"
        );
        let n = points.len();
        let same_contacts = self.ref_valid
            && self.ref_len == n
            && self.ref_contacts[..n]
                .iter()
                .zip(in_contact)
                .all(|(a, b)| a == b);
        if !same_contacts {
            self.set_contacts(points, in_contact);
            return SupportUpdate::Rebuilt;
        }
        // one common translation d, measured against the shape of the last rebuild
        let mut d = None;
        for ((p, r), &c) in points.iter().zip(&self.ref_points[..n]).zip(in_contact) {
            if !c {
                continue;
            }
            let e = Vector2::new(p.x - r.x, p.y - r.y);
            match d {
                None => d = Some(e),
                Some(d) => {
                    if (e.x - d.x).abs() > GEOMETRY_TOLERANCE
                        || (e.y - d.y).abs() > GEOMETRY_TOLERANCE
                    {
                        if self.turn_rigidly(points, in_contact) {
                            return SupportUpdate::Turned;
                        }
                        self.set_contacts(points, in_contact);
                        return SupportUpdate::Rebuilt;
                    }
                }
            }
        }
        if d.is_none() {
            return SupportUpdate::Unchanged;
        }
        if self.turned {
            // the edges are a turned shape's: a translation of the reference must turn them back
            if self.turn_rigidly(points, in_contact) {
                return SupportUpdate::Turned;
            }
            self.set_contacts(points, in_contact);
            return SupportUpdate::Rebuilt;
        }
        let xy = |p: &Vector3<f64>| Vector2::new(p.x, p.y);
        let mut moved = false;
        for i in 0..self.len {
            let v = xy(&points[self.source[i]]);
            moved |= v != self.vertices[i];
            self.vertices[i] = v;
        }
        if !moved {
            return SupportUpdate::Unchanged;
        }
        match self.kind {
            SupportKind::Polygon => {
                for i in 0..self.len {
                    self.edges[i].offset = self.edges[i].normal.dot(&self.vertices[i]);
                }
            }
            SupportKind::Segment => {
                let a = self.vertices[0];
                self.edges[0].offset = self.edges[0].normal.dot(&a);
                self.edges[1].offset = self.edges[1].normal.dot(&a);
            }
            SupportKind::Point | SupportKind::None => {}
        }
        SupportUpdate::Translated
    }

    /// [`SupportUpdate::Turned`]: if the supporting `points` are the reference points of the last
    /// rebuild moved by one rotation and translation (within [`GEOMETRY_TOLERANCE`]), moves the
    /// polygon with them and returns true; otherwise changes nothing and returns false.
    fn turn_rigidly(&mut self, points: &[Vector3<f64>], in_contact: &[bool]) -> bool {
        if self.kind != SupportKind::Polygon || self.len < 3 {
            return false;
        }
        let n = points.len();
        let xy = |p: &Vector3<f64>| Vector2::new(p.x, p.y);
        // the rotation from the first two vertices of the hull (apart by construction)
        let (i0, i1) = (self.source[0], self.source[1]);
        let (r0, r1) = (self.ref_points[i0], self.ref_points[i1]);
        let (p0, p1) = (xy(&points[i0]), xy(&points[i1]));
        let (a, b) = (r1 - r0, p1 - p0);
        let (c, s) = (a.dot(&b), a.x * b.y - a.y * b.x);
        let norm = (c * c + s * s).sqrt();
        if norm.is_nan() || norm <= 0.0 {
            return false;
        }
        let (c, s) = (c / norm, s / norm);
        for i in 0..n {
            if !in_contact[i] {
                continue;
            }
            let r = self.ref_points[i] - r0;
            let expected = p0 + Vector2::new(c * r.x - s * r.y, s * r.x + c * r.y);
            let e = xy(&points[i]) - expected;
            if e.x.abs() > GEOMETRY_TOLERANCE || e.y.abs() > GEOMETRY_TOLERANCE {
                return false;
            }
        }
        for i in 0..self.len {
            self.vertices[i] = xy(&points[self.source[i]]);
        }
        for i in 0..self.len {
            let a = self.vertices[i];
            let d = (self.vertices[(i + 1) % self.len] - a).normalize();
            let normal = Vector2::new(d.y, -d.x);
            self.edges[i] = HalfPlane {
                normal,
                offset: normal.dot(&a),
            };
        }
        if let Some(c) = self.compute_centroid() {
            self.centroid_offset = c - self.vertices[0];
        }
        self.turned = true;
        true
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
        for (i, s) in self.scratch_index[..points.len()].iter_mut().enumerate() {
            *s = i;
        }
        self.hull_of_scratch(points.len());
        self.ref_valid = false;
    }

    /// Andrew's monotone chain on `scratch[..m]`, then classification and edges.
    fn hull_of_scratch(&mut self, m: usize) {
        // the input point the last polygon started at (contacts only, not shrink candidates)
        let prev_first = match self.kind {
            SupportKind::Polygon if self.len > 0 => self.source[0],
            _ => usize::MAX,
        };
        let pts = &mut self.scratch[..m];
        let idx = &mut self.scratch_index[..m];
        // insertion sort by (x, y): m is a handful
        for i in 1..pts.len() {
            let mut j = i;
            while j > 0 && (pts[j - 1].x, pts[j - 1].y) > (pts[j].x, pts[j].y) {
                pts.swap(j - 1, j);
                idx.swap(j - 1, j);
                j -= 1;
            }
        }
        if m == 0 {
            self.len = 0;
            self.kind = SupportKind::None;
            return;
        }
        let out = &mut self.vertices;
        let src = &mut self.source;
        let mut k = 0usize;
        // lower hull
        for (p, &i) in pts.iter().zip(idx.iter()) {
            while k >= 2 && cross(&out[k - 2], &out[k - 1], p) <= 0.0 {
                k -= 1;
            }
            out[k] = *p;
            src[k] = i;
            k += 1;
        }
        // upper hull
        let lower_len = k + 1;
        for (p, &i) in pts.iter().zip(idx.iter()).rev().skip(1) {
            while k >= lower_len && cross(&out[k - 2], &out[k - 1], p) <= 0.0 {
                k -= 1;
            }
            out[k] = *p;
            src[k] = i;
            k += 1;
        }
        // the last point repeats the first
        let mut len = if m > 1 { k - 1 } else { 1 };
        // farthest pair of hull vertices
        let (mut a, mut b, mut diameter) = (0, 0, 0.0);
        for i in 0..len {
            for j in i + 1..len {
                let dij = (out[i] - out[j]).norm_squared();
                if dij > diameter {
                    (a, b, diameter) = (i, j, dij);
                }
            }
        }
        if diameter.sqrt() <= GEOMETRY_TOLERANCE {
            len = 1;
            self.kind = SupportKind::Point;
        } else if len < 3 || Self::width(&out[..len]) <= GEOMETRY_TOLERANCE {
            // collinear: the segment between the farthest pair, in sorted order
            let (a, b) = if (out[a].x, out[a].y) <= (out[b].x, out[b].y) {
                (a, b)
            } else {
                (b, a)
            };
            let (pa, pb, sa, sb) = (out[a], out[b], src[a], src[b]);
            out[0] = pa;
            out[1] = pb;
            src[0] = sa;
            src[1] = sb;
            len = 2;
            self.kind = SupportKind::Segment;
            // direction and normal, kept while the segment is only translated
            let d = (pb - pa).normalize();
            let n = Vector2::new(d.y, -d.x);
            self.edges[0] = HalfPlane {
                normal: n,
                offset: n.dot(&pa),
            };
            self.edges[1] = HalfPlane {
                normal: d,
                offset: d.dot(&pa),
            };
        } else {
            self.kind = SupportKind::Polygon;
            // Start at the vertex the last polygon started at, if it is still one: a turning
            // polygon then keeps its edge order (and a QP its rows) instead of starting over at
            // whichever vertex is lowest in x.
            if prev_first != usize::MAX {
                if let Some(p) = src[..len].iter().position(|&i| i == prev_first) {
                    out[..len].rotate_left(p);
                    src[..len].rotate_left(p);
                }
            }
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
        if let Some(c) = self.compute_centroid() {
            self.centroid_offset = c - self.vertices[0];
        }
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
        match self.kind {
            SupportKind::None => None,
            _ => Some(self.vertices[0] + self.centroid_offset),
        }
    }

    fn compute_centroid(&self) -> Option<Vector2<f64>> {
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
                out.source[..self.len].copy_from_slice(&self.source[..self.len]);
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
        out.ref_valid = false;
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
        if self.kind == SupportKind::Polygon && !self.survives_shrink(margin) {
            return Err(ZmpConstraintError::Collapsed);
        }
        Ok(self.zmp_rows(margin, band, out))
    }

    /// The rows of [`Self::zmp_constraints`] without the collapse check, for a caller that knows
    /// the polygon survives the shrink (it was checked before a [`SupportUpdate::Translated`]).
    /// Row normals are those of the last rebuild, bit for bit.
    ///
    /// # Panics
    /// If `out` is shorter than `max(capacity, 2)`. Allocation: none.
    pub fn zmp_rows(&self, margin: f64, band: f64, out: &mut [ZmpRow]) -> usize {
        assert!(out.len() >= self.capacity.max(2), "too few constraint rows");
        let v = self.vertices();
        match self.kind {
            SupportKind::None => 0,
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
                2
            }
            SupportKind::Segment => {
                let (a, b) = (v[0], v[1]);
                let across = self.edges[0];
                let along = self.edges[1];
                let (n, d) = (across.normal, along.normal);
                let l = d.dot(&(b - a));
                let cut = margin.max(0.0).min(l / 2.0);
                out[0] = ZmpRow {
                    normal: n,
                    lower: across.offset - band,
                    upper: across.offset + band,
                };
                out[1] = ZmpRow {
                    normal: d,
                    lower: along.offset + cut - band,
                    upper: along.offset + l - cut + band,
                };
                2
            }
            SupportKind::Polygon => {
                for (row, e) in out.iter_mut().zip(self.edges()) {
                    *row = ZmpRow {
                        normal: e.normal,
                        lower: f64::NEG_INFINITY,
                        upper: e.offset - margin,
                    };
                }
                self.len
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
    fn rolling_contacts_translate_without_touching_the_normals() {
        let base = [
            Vector3::new(0.25, 0.22, 0.0),
            Vector3::new(0.25, -0.22, 0.0),
            Vector3::new(-0.25, 0.22, 0.0),
            Vector3::new(-0.25, -0.22, 0.0),
        ];
        for contacts in [
            [true; 4],
            [false, true, true, true],
            [false, true, false, true],
            [true, false, false, false],
        ] {
            let mut rolling = SupportPolygon::with_capacity(4);
            let mut fresh = SupportPolygon::with_capacity(4);
            assert_eq!(
                rolling.update_contacts(&base, &contacts),
                SupportUpdate::Rebuilt
            );
            assert_eq!(
                rolling.update_contacts(&base, &contacts),
                SupportUpdate::Unchanged
            );
            let normals: Vec<_> = (0..2).map(|i| rolling.edges[i].normal).collect();
            let mut rows = [ZmpRow::FREE; 4];
            let mut rows_fresh = [ZmpRow::FREE; 4];
            for step in 1..2000 {
                let d = Vector3::new(0.0123 * step as f64, -0.004 * step as f64, 0.0);
                let pts = base.map(|p| p + d);
                let up = rolling.update_contacts(&pts, &contacts);
                assert_eq!(up, SupportUpdate::Translated);
                fresh.set_contacts(&pts, &contacts);
                assert_eq!(rolling.kind(), fresh.kind());
                for (a, b) in rolling.vertices().iter().zip(fresh.vertices()) {
                    assert!((a - b).norm() < 1e-12);
                }
                for (e, n) in rolling.edges.iter().zip(&normals) {
                    assert_eq!(e.normal, *n);
                }
                let r = rolling.zmp_rows(0.02, 0.01, &mut rows);
                let rf = fresh.zmp_constraints(0.02, 0.01, &mut rows_fresh).unwrap();
                assert_eq!(r, rf);
                for (a, b) in rows[..r].iter().zip(&rows_fresh[..r]) {
                    assert!((a.normal - b.normal).norm() < 1e-12);
                    assert!(a.lower == b.lower || (a.lower - b.lower).abs() < 1e-12);
                    assert!((a.upper - b.upper).abs() < 1e-12);
                }
            }
            // a change of shape or contacts rebuilds
            let mut moved = base;
            moved[1].x += 0.01;
            if contacts[1] {
                assert_eq!(
                    rolling.update_contacts(&moved, &contacts),
                    SupportUpdate::Rebuilt
                );
            }
            let mut other = contacts;
            other[0] = !other[0];
            assert_eq!(
                rolling.update_contacts(&moved, &other),
                SupportUpdate::Rebuilt
            );
        }
    }

    #[test]
    fn a_turning_polygon_keeps_its_edge_order() {
        // a rectangle of feet turned in 2° steps through a full turn: the polygon turns with it
        // without a new hull and starts at the same foot, so edge i keeps turning with the body
        // (a QP's row i stays row i)
        let feet = [(0.25, 0.22), (0.25, -0.22), (-0.25, 0.22), (-0.25, -0.22)];
        let mut poly = SupportPolygon::with_capacity(4);
        let mut first = None;
        for step in 0..=180 {
            let yaw = f64::from(step).to_radians() * 2.0;
            let (s, c) = yaw.sin_cos();
            let pts: Vec<Vector3<f64>> = feet
                .iter()
                .map(|&(x, y)| Vector3::new(0.3 + c * x - s * y, -0.1 + s * x + c * y, 0.0))
                .collect();
            let update = poly.update_contacts(&pts, &[true; 4]);
            if step > 0 && step < 180 {
                // moved rigidly: no new hull (after the full turn, a translation of the start)
                assert_eq!(update, SupportUpdate::Turned, "yaw {yaw}");
            }
            assert_eq!(poly.kind(), SupportKind::Polygon);
            // the same region as a hull built afresh: every fresh edge is one of ours
            let mut fresh = SupportPolygon::with_capacity(4);
            fresh.set_contacts(&pts, &[true; 4]);
            for e in fresh.edges() {
                assert!(
                    poly.edges()
                        .iter()
                        .any(|f| (f.normal - e.normal).norm() < 1e-12
                            && (f.offset - e.offset).abs() < 1e-12),
                    "yaw {yaw}"
                );
            }
            let (cen, cen_fresh) = (poly.centroid().unwrap(), fresh.centroid().unwrap());
            assert!((cen - cen_fresh).norm() < 1e-12);
            let v0 = poly.vertices()[0];
            let foot = pts
                .iter()
                .position(|p| (p.xy() - v0).norm() < 1e-12)
                .expect("vertex 0 is a foot");
            assert_eq!(*first.get_or_insert(foot), foot, "yaw {yaw}");
            // edge 0 turns with the body: its normal is the body's at this yaw
            let n0 = poly.edges()[0].normal;
            let body = Vector2::new(c * n0.x + s * n0.y, -s * n0.x + c * n0.y);
            assert!(
                (body - poly_body_normal(&feet, foot)).norm() < 1e-12,
                "yaw {yaw}"
            );
            // still counter-clockwise, every foot inside
            for p in &pts {
                assert!(poly.margin(&p.xy()) > -1e-12);
            }
            assert!(poly.area() > 0.0);
        }
        // a change of shape is no rigid motion: rebuilt
        let mut pts: Vec<Vector3<f64>> =
            feet.iter().map(|&(x, y)| Vector3::new(x, y, 0.0)).collect();
        let mut p = SupportPolygon::with_capacity(4);
        p.update_contacts(&pts, &[true; 4]);
        pts[0].x += 0.05;
        assert_eq!(p.update_contacts(&pts, &[true; 4]), SupportUpdate::Rebuilt);
        // and a fresh polygon starts at the lowest vertex in x, as before
        let mut fresh = SupportPolygon::with_capacity(4);
        let pts: Vec<Vector3<f64>> = feet.iter().map(|&(x, y)| Vector3::new(x, y, 0.0)).collect();
        fresh.set_contacts(&pts, &[true; 4]);
        assert_eq!(fresh.vertices()[0], v(-0.25, -0.22));
    }

    /// Outward normal, in the body frame, of the rectangle's edge leaving `foot` counter-clockwise.
    fn poly_body_normal(feet: &[(f64, f64); 4], foot: usize) -> Vector2<f64> {
        let mut p = SupportPolygon::with_capacity(4);
        let pts: Vec<Vector3<f64>> = feet.iter().map(|&(x, y)| Vector3::new(x, y, 0.0)).collect();
        p.set_contacts(&pts, &[true; 4]);
        let start = p
            .vertices()
            .iter()
            .position(|q| *q == v(feet[foot].0, feet[foot].1));
        p.edges()[start.expect("a rectangle's corner")].normal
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
