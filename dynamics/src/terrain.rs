//! The terrain the feet stand on: a flat ground plus obstacles as oriented boxes in the world frame,
//! as a perception module reports them (pose and size).
//!
//! The ground surface $G$ of paper Eq. 3 is the upper envelope of the ground plane $z = z_g$ and the
//! obstacles' top faces: [`Terrain::height_at`]. The planner also needs horizontal footprints of the
//! obstacles ([`Prism`]: the smallest vertical prism over a yaw-aligned rectangle that contains the
//! box), against which a wheel's footprint (a disk around its contact point, see
//! [`wheel_footprint_radius`]) is tested with a signed distance.
//!
//! The number of obstacles is bounded by a capacity fixed at construction (default
//! [`DEFAULT_MAX_OBSTACLES`]); every update ([`Terrain::set_obstacles`], [`Terrain::push`],
//! [`Terrain::replace`], [`Terrain::remove`], [`Terrain::clear`]) works in place and never allocates.
//! Each update bumps [`Terrain::revision`], so that users can cache what they derived from it.
//!
//! Frames and units: world frame, $z$ up, metres, radians.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};

/// Default maximum number of obstacles of a [`Terrain`].
pub const DEFAULT_MAX_OBSTACLES: usize = 16;

/// A top face whose normal is within this angle of the vertical (rad) is *level*: a wheel may stand
/// on it (paper Fig. 4). Tilted boxes are only stepped over.
pub const LEVEL_TOLERANCE: f64 = 0.035;

/// Bad terrain data, refused with the terrain left as it was.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum TerrainError {
    /// More obstacles than the capacity fixed at construction.
    #[error("{requested} obstacles exceed the terrain's capacity of {capacity}")]
    CapacityExceeded {
        /// The capacity fixed at construction.
        capacity: usize,
        /// The number of obstacles asked for.
        requested: usize,
    },
    /// An obstacle index out of range.
    #[error("obstacle index {index} out of range (the terrain holds {len})")]
    IndexOutOfRange {
        /// The index given.
        index: usize,
        /// The number of obstacles held.
        len: usize,
    },
    /// A pose or size that is not finite, or a size that is not positive.
    #[error("obstacle {field} must be finite{}", if *.positive { " and positive" } else { "" })]
    InvalidObstacle {
        /// Which field: `"position"`, `"orientation"` or `"size"`.
        field: &'static str,
        /// Whether the field must also be positive.
        positive: bool,
    },
    /// A ground height that is not finite.
    #[error("ground height {0} m must be finite")]
    InvalidGround(f64),
}

/// An obstacle: a box of edge lengths `size` (m, along its own axes) whose centre and orientation
/// in the world frame are `world_from_box`, as a perception module reports it.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Obstacle {
    /// Pose of the box centre in the world frame.
    pub world_from_box: Isometry3<f64>,
    /// Full edge lengths along the box's x, y, z axes (m), all positive.
    pub size: Vector3<f64>,
}

impl Obstacle {
    /// A box resting on a plane at height `base_z` (world frame): its footprint centred at `(x, y)`,
    /// turned by `yaw` about the vertical, `size` = (length along its x, width along its y, height).
    pub fn resting(x: f64, y: f64, base_z: f64, yaw: f64, size: Vector3<f64>) -> Self {
        Self {
            world_from_box: Isometry3::from_parts(
                Translation3::new(x, y, base_z + 0.5 * size.z),
                UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
            ),
            size,
        }
    }

    /// A box of given centre (world frame, m), roll-pitch-yaw orientation (rad) and size (m).
    pub fn from_centre_rpy(centre: Vector3<f64>, rpy: Vector3<f64>, size: Vector3<f64>) -> Self {
        Self {
            world_from_box: Isometry3::from_parts(
                Translation3::from(centre),
                UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z),
            ),
            size,
        }
    }

    /// Checks that the pose is finite and the size finite and positive.
    ///
    /// # Errors
    /// [`TerrainError::InvalidObstacle`] naming the faulty field.
    pub fn validate(&self) -> Result<(), TerrainError> {
        let t = &self.world_from_box.translation.vector;
        if !t.iter().all(|v| v.is_finite()) {
            return Err(TerrainError::InvalidObstacle {
                field: "position",
                positive: false,
            });
        }
        let q = self.world_from_box.rotation.quaternion();
        if !q.coords.iter().all(|v| v.is_finite()) || (q.norm() - 1.0).abs() > 1e-6 {
            return Err(TerrainError::InvalidObstacle {
                field: "orientation",
                positive: false,
            });
        }
        if !self.size.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(TerrainError::InvalidObstacle {
                field: "size",
                positive: true,
            });
        }
        Ok(())
    }

    /// The eight corners in the world frame.
    pub fn corners(&self) -> [Point3<f64>; 8] {
        let h = 0.5 * self.size;
        let mut out = [Point3::origin(); 8];
        for (k, c) in out.iter_mut().enumerate() {
            let sx = if k & 1 == 0 { -h.x } else { h.x };
            let sy = if k & 2 == 0 { -h.y } else { h.y };
            let sz = if k & 4 == 0 { -h.z } else { h.z };
            *c = self.world_from_box * Point3::new(sx, sy, sz);
        }
        out
    }

    /// Signed distance (m) from a world point to the box surface: negative inside.
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        let q = self.world_from_box.inverse_transform_point(p);
        let h = 0.5 * self.size;
        let d = Vector3::new(q.x.abs() - h.x, q.y.abs() - h.y, q.z.abs() - h.z);
        let outside = Vector3::new(d.x.max(0.0), d.y.max(0.0), d.z.max(0.0)).norm();
        outside + d.x.max(d.y).max(d.z).min(0.0)
    }

    /// Height of the box's upper surface above `(x, y)` (world frame), or `None` when the vertical
    /// line through `(x, y)` misses the box. Exact for any orientation (a ray against the box slabs).
    pub fn top_at(&self, x: f64, y: f64) -> Option<f64> {
        let q = self
            .world_from_box
            .inverse_transform_point(&Point3::new(x, y, 0.0));
        let d = self.world_from_box.inverse_transform_vector(&Vector3::z());
        let h = 0.5 * self.size;
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        for k in 0..3 {
            if d[k].abs() < 1e-12 {
                if q[k].abs() > h[k] {
                    return None;
                }
            } else {
                let a = (-h[k] - q[k]) / d[k];
                let b = (h[k] - q[k]) / d[k];
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        (t0 <= t1).then_some(t1)
    }

    /// Whether the top face is level within [`LEVEL_TOLERANCE`]: some box axis is within that angle
    /// of the vertical.
    pub fn is_level(&self) -> bool {
        let r = self.world_from_box.rotation;
        let cos_tol = LEVEL_TOLERANCE.cos();
        (0..3).any(|k| {
            let mut e = Vector3::zeros();
            e[k] = 1.0;
            (r * e).z.abs() >= cos_tol
        })
    }

    /// The obstacle's footprint prism (see [`Prism`]).
    pub fn prism(&self) -> Prism {
        // Yaw of the box axis that is most horizontal-and-long: take the box x axis projected on the
        // ground, or its y axis when x is (nearly) vertical.
        let r = self.world_from_box.rotation;
        let ex = r * Vector3::x();
        let ey = r * Vector3::y();
        let axis = if ex.xy().norm() > 1e-6 { ex } else { ey };
        let yaw = axis.y.atan2(axis.x);
        let (s, c) = yaw.sin_cos();
        let corners = self.corners();
        let (mut lo, mut hi) = (
            Vector2::repeat(f64::INFINITY),
            Vector2::repeat(f64::NEG_INFINITY),
        );
        let (mut zmin, mut zmax) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in &corners {
            // Coordinates in the yaw-aligned frame.
            let u = Vector2::new(c * p.x + s * p.y, -s * p.x + c * p.y);
            lo = lo.inf(&u);
            hi = hi.sup(&u);
            zmin = zmin.min(p.z);
            zmax = zmax.max(p.z);
        }
        let mid = 0.5 * (lo + hi);
        Prism {
            centre: Vector2::new(c * mid.x - s * mid.y, s * mid.x + c * mid.y),
            cos_yaw: c,
            sin_yaw: s,
            half_extents: 0.5 * (hi - lo),
            bottom: zmin,
            top: zmax,
            level: self.is_level(),
        }
    }
}

/// The smallest vertical prism over a yaw-aligned rectangle that contains an obstacle: exact for a
/// box standing level, conservative for a tilted one. World frame, m.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Prism {
    /// Centre of the rectangle (x, y).
    pub centre: Vector2<f64>,
    /// Cosine of the rectangle's yaw.
    pub cos_yaw: f64,
    /// Sine of the rectangle's yaw.
    pub sin_yaw: f64,
    /// Half edge lengths of the rectangle along its own axes.
    pub half_extents: Vector2<f64>,
    /// Lowest point of the obstacle (m).
    pub bottom: f64,
    /// Highest point of the obstacle (m): the height a wheel must clear.
    pub top: f64,
    /// Whether the top face is level, so a wheel may stand on it at height `top`.
    pub level: bool,
}

impl Prism {
    /// Signed distance (m) from a horizontal point to the rectangle: negative inside, its magnitude
    /// then the distance to the nearest edge.
    #[inline]
    pub fn signed_distance(&self, p: &Vector2<f64>) -> f64 {
        let dx = p.x - self.centre.x;
        let dy = p.y - self.centre.y;
        // q = R(yaw)^T (p - centre), reflected into the first quadrant.
        let qx = (self.cos_yaw * dx + self.sin_yaw * dy).abs() - self.half_extents.x;
        let qy = (-self.sin_yaw * dx + self.cos_yaw * dy).abs() - self.half_extents.y;
        let ox = qx.max(0.0);
        let oy = qy.max(0.0);
        (ox * ox + oy * oy).sqrt() + qx.max(qy).min(0.0)
    }

    /// Lower bound of the distance from any point of the segment `a`–`b` to the rectangle
    /// (a cheap cull: distance to the rectangle's circumscribed circle).
    #[inline]
    pub fn segment_distance_lower_bound(&self, a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
        let ab = b - a;
        let l2 = ab.norm_squared();
        let u = if l2 > 0.0 {
            ((self.centre - a).dot(&ab) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a + u * ab - self.centre).norm() - self.half_extents.norm()
    }
}

/// Radius (m) of the smallest disk around a wheel's contact point that contains the ground
/// projection of the wheel (a cylinder of `radius` and `width` with a horizontal axis, any heading):
/// $\sqrt{r^2 + (w/2)^2}$.
#[inline]
pub fn wheel_footprint_radius(radius: f64, width: f64) -> f64 {
    (radius * radius + 0.25 * width * width).sqrt()
}

/// A wheel as a cylinder with a horizontal spin axis, for intersection checks.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct WheelCylinder {
    /// Contact point: the wheel's lowest point (world frame, m), hub − r·ẑ.
    pub contact: Vector3<f64>,
    /// Heading of the wheel's rolling direction in the world frame (rad).
    pub heading: f64,
    /// Wheel radius (m).
    pub radius: f64,
    /// Wheel width (m).
    pub width: f64,
}

impl WheelCylinder {
    /// Depth (m) by which the cylinder penetrates a box (0 when apart or touching). Computed on a
    /// dense sampling of the cylinder (rim circles, the tread between and the side disks, 0.2 mm
    /// chord error) and of the box's corners and edges inside the cylinder.
    pub fn penetration(&self, obstacle: &Obstacle) -> f64 {
        let hub = self.contact + Vector3::new(0.0, 0.0, self.radius);
        let (s, c) = self.heading.sin_cos();
        let fwd = Vector3::new(c, s, 0.0);
        let axis = Vector3::new(-s, c, 0.0);
        let up = Vector3::z();
        // Cull: the cylinder's bounding sphere against the box's.
        let reach = wheel_footprint_radius(self.radius, self.width);
        let centre_dist = (obstacle.world_from_box.translation.vector - hub).norm();
        if centre_dist > reach + 0.5 * obstacle.size.norm() {
            return 0.0;
        }
        let mut depth = 0.0_f64;
        const N_AROUND: usize = 96;
        const N_ACROSS: usize = 8;
        const N_RADIAL: usize = 6;
        for a in 0..N_AROUND {
            let phi = std::f64::consts::TAU * a as f64 / N_AROUND as f64;
            let radial = phi.cos() * fwd + phi.sin() * up;
            for w in 0..=N_ACROSS {
                let off = self.width * (w as f64 / N_ACROSS as f64 - 0.5);
                let p = hub + self.radius * radial + off * axis;
                depth = depth.max(-obstacle.signed_distance(&Point3::from(p)));
            }
            for k in 1..N_RADIAL {
                let rho = self.radius * k as f64 / N_RADIAL as f64;
                for side in [-0.5, 0.5] {
                    let p = hub + rho * radial + side * self.width * axis;
                    depth = depth.max(-obstacle.signed_distance(&Point3::from(p)));
                }
            }
        }
        // Box corners and edge points inside the cylinder.
        let corners = obstacle.corners();
        for i in 0..8usize {
            for j in 0..8usize {
                if i < j && (i ^ j).count_ones() == 1 {
                    for k in 0..=16 {
                        let u = k as f64 / 16.0;
                        let p = corners[i].coords * (1.0 - u) + corners[j].coords * u;
                        let d = p - hub;
                        let along = d.dot(&axis);
                        let radial = (d - along * axis).norm();
                        let inside = (self.radius - radial).min(0.5 * self.width - along.abs());
                        depth = depth.max(inside);
                    }
                }
            }
        }
        depth.max(0.0)
    }
}

/// Where a vertical line meets the terrain surface.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct SurfacePoint {
    /// Height of the surface (m).
    pub height: f64,
    /// The obstacle whose top it is, or `None` for the ground.
    pub obstacle: Option<usize>,
}

/// Flat ground at a height plus up to `capacity` oriented boxes.
#[derive(Clone, Debug, PartialEq)]
pub struct Terrain {
    ground_height: f64,
    capacity: usize,
    obstacles: Vec<Obstacle>,
    prisms: Vec<Prism>,
    revision: u64,
}

impl Default for Terrain {
    /// Flat ground at $z = 0$, room for [`DEFAULT_MAX_OBSTACLES`] obstacles.
    fn default() -> Self {
        Self::new(0.0, DEFAULT_MAX_OBSTACLES)
    }
}

impl Terrain {
    /// Flat ground at `ground_height` (m; a non-finite value is taken as 0) with room for `capacity`
    /// obstacles.
    ///
    /// # Allocation
    /// Allocates the obstacle buffers once; no other method allocates.
    pub fn new(ground_height: f64, capacity: usize) -> Self {
        Self {
            ground_height: if ground_height.is_finite() {
                ground_height
            } else {
                0.0
            },
            capacity,
            obstacles: Vec::with_capacity(capacity),
            prisms: Vec::with_capacity(capacity),
            revision: 0,
        }
    }

    /// Height of the ground plane (m).
    pub fn ground_height(&self) -> f64 {
        self.ground_height
    }

    /// Moves the ground plane.
    ///
    /// # Errors
    /// [`TerrainError::InvalidGround`] for a non-finite height.
    pub fn set_ground_height(&mut self, h: f64) -> Result<(), TerrainError> {
        if !h.is_finite() {
            return Err(TerrainError::InvalidGround(h));
        }
        self.ground_height = h;
        self.revision += 1;
        Ok(())
    }

    /// Maximum number of obstacles, fixed at construction.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// The obstacles, in the order they were given.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The obstacles' footprint prisms, in the same order.
    pub fn prisms(&self) -> &[Prism] {
        &self.prisms
    }

    /// Number of obstacles.
    pub fn len(&self) -> usize {
        self.obstacles.len()
    }

    /// Whether there is no obstacle.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// A counter bumped by every change, for caches derived from the terrain.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// Replaces all obstacles (a perception update).
    ///
    /// # Errors
    /// [`TerrainError::CapacityExceeded`] or [`TerrainError::InvalidObstacle`]; the terrain is then
    /// left as it was.
    ///
    /// # Allocation
    /// None.
    pub fn set_obstacles(&mut self, obstacles: &[Obstacle]) -> Result<(), TerrainError> {
        if obstacles.len() > self.capacity {
            return Err(TerrainError::CapacityExceeded {
                capacity: self.capacity,
                requested: obstacles.len(),
            });
        }
        for o in obstacles {
            o.validate()?;
        }
        self.obstacles.clear();
        self.prisms.clear();
        for o in obstacles {
            self.obstacles.push(*o);
            self.prisms.push(o.prism());
        }
        self.revision += 1;
        Ok(())
    }

    /// Adds an obstacle and returns its index.
    ///
    /// # Errors
    /// [`TerrainError::CapacityExceeded`] when full, [`TerrainError::InvalidObstacle`].
    pub fn push(&mut self, obstacle: Obstacle) -> Result<usize, TerrainError> {
        obstacle.validate()?;
        if self.obstacles.len() >= self.capacity {
            return Err(TerrainError::CapacityExceeded {
                capacity: self.capacity,
                requested: self.obstacles.len() + 1,
            });
        }
        self.obstacles.push(obstacle);
        self.prisms.push(obstacle.prism());
        self.revision += 1;
        Ok(self.obstacles.len() - 1)
    }

    /// Replaces obstacle `index` (a moved or re-measured obstacle).
    ///
    /// # Errors
    /// [`TerrainError::IndexOutOfRange`], [`TerrainError::InvalidObstacle`].
    pub fn replace(&mut self, index: usize, obstacle: Obstacle) -> Result<(), TerrainError> {
        obstacle.validate()?;
        if index >= self.obstacles.len() {
            return Err(TerrainError::IndexOutOfRange {
                index,
                len: self.obstacles.len(),
            });
        }
        self.obstacles[index] = obstacle;
        self.prisms[index] = obstacle.prism();
        self.revision += 1;
        Ok(())
    }

    /// Removes obstacle `index`; the later ones move down by one.
    ///
    /// # Errors
    /// [`TerrainError::IndexOutOfRange`].
    pub fn remove(&mut self, index: usize) -> Result<Obstacle, TerrainError> {
        if index >= self.obstacles.len() {
            return Err(TerrainError::IndexOutOfRange {
                index,
                len: self.obstacles.len(),
            });
        }
        self.prisms.remove(index);
        self.revision += 1;
        Ok(self.obstacles.remove(index))
    }

    /// Removes every obstacle.
    pub fn clear(&mut self) {
        self.obstacles.clear();
        self.prisms.clear();
        self.revision += 1;
    }

    /// Height of the surface $G$ (paper Eq. 3) above `(x, y)`: the highest of the ground and the
    /// obstacles' upper surfaces there (m).
    pub fn height_at(&self, x: f64, y: f64) -> f64 {
        self.surface_at(x, y).height
    }

    /// The surface above `(x, y)`: its height and which obstacle, if any, it belongs to.
    pub fn surface_at(&self, x: f64, y: f64) -> SurfacePoint {
        let mut best = SurfacePoint {
            height: self.ground_height,
            obstacle: None,
        };
        let p = Vector2::new(x, y);
        for (i, (o, pr)) in self.obstacles.iter().zip(&self.prisms).enumerate() {
            if pr.signed_distance(&p) > 0.0 {
                continue;
            }
            if let Some(top) = o.top_at(x, y) {
                if top > best.height {
                    best = SurfacePoint {
                        height: top,
                        obstacle: Some(i),
                    };
                }
            }
        }
        best
    }

    /// The highest obstacle top (m) within horizontal distance `radius` of `(x, y)`, with its index;
    /// `None` when no obstacle footprint comes that close.
    pub fn highest_within(&self, x: f64, y: f64, radius: f64) -> Option<(usize, f64)> {
        let p = Vector2::new(x, y);
        let mut best: Option<(usize, f64)> = None;
        for (i, pr) in self.prisms.iter().enumerate() {
            if pr.signed_distance(&p) < radius && best.is_none_or(|(_, t)| pr.top > t) {
                best = Some((i, pr.top));
            }
        }
        best
    }

    /// The first obstacle that the footprint disk (radius `radius`) of a foot moving straight from
    /// `from` to `to` (horizontal, world frame) touches and whose top is above `above` (m): the
    /// fraction $u \in [0, 1]$ of the segment where it first touches, and the obstacle's index.
    pub fn first_obstacle_along(
        &self,
        from: Vector2<f64>,
        to: Vector2<f64>,
        radius: f64,
        above: f64,
    ) -> Option<(f64, usize)> {
        let mut best: Option<(f64, usize)> = None;
        let len = (to - from).norm();
        for (i, pr) in self.prisms.iter().enumerate() {
            if pr.top <= above || pr.segment_distance_lower_bound(&from, &to) >= radius {
                continue;
            }
            if let Some(u) = first_entry(pr, &from, &to, len, radius) {
                if best.is_none_or(|(b, _)| u < b) {
                    best = Some((u, i));
                }
            }
        }
        best
    }

    /// Depth (m) by which a wheel penetrates the terrain: the deepest of its penetration into any
    /// obstacle ([`WheelCylinder::penetration`]) and of its lowest point below the ground plane.
    pub fn wheel_penetration(&self, wheel: &WheelCylinder) -> f64 {
        let mut depth = (self.ground_height - wheel.contact.z).max(0.0);
        for o in &self.obstacles {
            depth = depth.max(wheel.penetration(o));
        }
        depth
    }
}

/// First fraction of the segment at which the signed distance to `pr` drops below `radius`.
/// The signed distance is convex along a line, so the set below `radius` is one interval; it is
/// found from the minimiser (golden-section search) and a bisection on the entering side.
fn first_entry(
    pr: &Prism,
    a: &Vector2<f64>,
    b: &Vector2<f64>,
    len: f64,
    radius: f64,
) -> Option<f64> {
    let f = |u: f64| pr.signed_distance(&(a + u * (b - a)));
    if f(0.0) < radius {
        return Some(0.0);
    }
    let tol = if len > 0.0 { 1e-5 / len } else { 1.0 };
    // Golden-section search for the minimiser.
    let g = 0.618_033_988_749_895;
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut x1 = hi - g * (hi - lo);
    let mut x2 = lo + g * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    while hi - lo > tol {
        if f1 < f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    let umin = 0.5 * (lo + hi);
    if f(umin) >= radius {
        return None;
    }
    let (mut outside, mut inside) = (0.0, umin);
    while inside - outside > tol {
        let m = 0.5 * (outside + inside);
        if f(m) < radius {
            inside = m;
        } else {
            outside = m;
        }
    }
    Some(inside)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brick() -> Obstacle {
        Obstacle::resting(1.0, 0.2, 0.0, 0.0, Vector3::new(1.2, 0.3, 0.15))
    }

    #[test]
    fn height_of_ground_and_top() {
        let mut t = Terrain::default();
        t.push(brick()).unwrap();
        assert_eq!(t.height_at(0.0, 0.0), 0.0);
        assert!((t.height_at(1.0, 0.2) - 0.15).abs() < 1e-12);
        assert_eq!(t.surface_at(1.5, 0.3).obstacle, Some(0));
        assert_eq!(t.height_at(1.7, 0.2), 0.0);
    }

    #[test]
    fn tilted_box_top_by_ray() {
        let o = Obstacle::from_centre_rpy(
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(0.0, 0.3, 0.0),
            Vector3::new(1.0, 1.0, 0.2),
        );
        // Top face plane: through (0,0,0.1/cos) tilted by pitch 0.3: z = 0.1/cos(0.3) - x tan(0.3).
        let z = o.top_at(0.2, 0.0).unwrap();
        assert!((z - (0.1 / 0.3f64.cos() - 0.2 * 0.3f64.tan())).abs() < 1e-12);
        assert!(!o.is_level());
        let p = o.prism();
        assert!(p.top >= z);
        assert!(o.top_at(5.0, 0.0).is_none());
    }

    #[test]
    fn prism_signed_distance() {
        let p = Obstacle::resting(0.0, 0.0, 0.0, 0.5, Vector3::new(2.0, 1.0, 0.1)).prism();
        assert!((p.signed_distance(&Vector2::zeros()) + 0.5).abs() < 1e-12);
        let dir = Vector2::new(0.5f64.cos(), 0.5f64.sin());
        assert!((p.signed_distance(&(2.0 * dir)) - 1.0).abs() < 1e-12);
        assert!(p.level);
    }

    #[test]
    fn capacity_and_updates_do_not_grow() {
        let mut t = Terrain::new(0.0, 2);
        t.push(brick()).unwrap();
        t.push(brick()).unwrap();
        assert_eq!(
            t.push(brick()),
            Err(TerrainError::CapacityExceeded {
                capacity: 2,
                requested: 3
            })
        );
        let r = t.revision();
        assert!(t.set_obstacles(&[brick(); 3]).is_err());
        assert_eq!(t.revision(), r);
        assert_eq!(t.len(), 2);
        let mut bad = brick();
        bad.size.z = -1.0;
        assert!(matches!(
            t.replace(0, bad),
            Err(TerrainError::InvalidObstacle { field: "size", .. })
        ));
        t.remove(0).unwrap();
        assert_eq!(t.len(), 1);
        assert_eq!(t.prisms().len(), 1);
    }

    #[test]
    fn first_obstacle_along_a_segment() {
        let mut t = Terrain::default();
        t.push(Obstacle::resting(
            1.0,
            0.0,
            0.0,
            0.0,
            Vector3::new(0.1, 1.0, 0.1),
        ))
        .unwrap();
        let (u, i) = t
            .first_obstacle_along(Vector2::new(0.0, 0.0), Vector2::new(2.0, 0.0), 0.1, 0.0)
            .unwrap();
        assert_eq!(i, 0);
        // Touches when the disk's front reaches x = 0.95: centre at 0.85.
        assert!((2.0 * u - 0.85).abs() < 1e-4);
        assert!(t
            .first_obstacle_along(Vector2::new(0.0, 1.0), Vector2::new(2.0, 1.0), 0.1, 0.0)
            .is_none());
        assert!(t
            .first_obstacle_along(Vector2::new(0.0, 0.0), Vector2::new(2.0, 0.0), 0.1, 0.2)
            .is_none());
    }

    #[test]
    fn wheel_penetration() {
        let o = Obstacle::resting(1.0, 0.0, 0.0, 0.0, Vector3::new(0.1, 1.0, 0.1));
        let w = |x: f64, z: f64| WheelCylinder {
            contact: Vector3::new(x, 0.0, z),
            heading: 0.0,
            radius: 0.078,
            width: 0.07,
        };
        assert_eq!(w(0.5, 0.0).penetration(&o), 0.0);
        // Resting on top: touching, no penetration.
        assert!(w(1.0, 0.1).penetration(&o) < 1e-9);
        // Driven into the face.
        assert!(w(0.90, 0.0).penetration(&o) > 0.02);
        // A thin wall piercing the wheel sideways.
        let wall = Obstacle::resting(0.0, 0.0, 0.0, 0.0, Vector3::new(1.0, 0.005, 0.3));
        assert!(w(0.0, 0.0).penetration(&wall) > 0.002);
        let mut t = Terrain::default();
        t.push(o).unwrap();
        assert!(t.wheel_penetration(&w(0.0, -0.01)) >= 0.01 - 1e-12);
    }
}
