//! The world the robot moves in: flat ground and box obstacles, convertible to and from
//! hylo-dynamics' [`Terrain`] (what the planner is given).

use crate::error::SettingsError;
use hylo_dynamics::terrain::{Obstacle, Terrain, TerrainError};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// A rigid box fixed in the world (a brick, a plank, a step), as a perception module reports it.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxObstacle {
    /// Name used in contact reports (need not be unique). Default `obstacle_<index>` when empty.
    pub name: String,
    /// Pose of the box centre in the world frame (`world_from_box`).
    pub pose: Isometry3<f64>,
    /// Full extents along the box's own x, y, z axes, m (all > 0).
    pub size: Vector3<f64>,
}

impl BoxObstacle {
    /// A box resting on the ground: centre of its footprint at (`x`, `y`), rotated by `yaw` (rad)
    /// about the vertical, `length` along its x, `width` along its y, `height` up.
    ///
    /// # Examples
    /// ```
    /// use hylo_sim::BoxObstacle;
    /// let brick = BoxObstacle::on_ground("brick", 1.5, 0.2, 0.0, 1.2, 0.3, 0.15);
    /// assert!((brick.top_height() - 0.15).abs() < 1e-12);
    /// ```
    pub fn on_ground(
        name: &str,
        x: f64,
        y: f64,
        yaw: f64,
        length: f64,
        width: f64,
        height: f64,
    ) -> Self {
        Self {
            name: name.to_owned(),
            pose: Isometry3::from_parts(
                Translation3::new(x, y, 0.5 * height),
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
            ),
            size: Vector3::new(length, width, height),
        }
    }

    /// The same box as a hylo-dynamics [`Obstacle`] (without its name).
    pub fn obstacle(&self) -> Obstacle {
        Obstacle {
            world_from_box: self.pose,
            size: self.size,
        }
    }

    /// Height of the highest point of the box, m.
    pub fn top_height(&self) -> f64 {
        let r = self.pose.rotation.to_rotation_matrix();
        let half = 0.5 * self.size;
        // Support function of the box in +z: sum of |R_zi| h_i.
        let reach = (0..3).map(|i| r[(2, i)].abs() * half[i]).sum::<f64>();
        self.pose.translation.z + reach
    }
}

/// Flat ground plus static box obstacles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Height of the ground plane, m. Default 0.
    pub ground_height: f64,
    /// The obstacles, in the order contact reports index them.
    pub obstacles: Vec<BoxObstacle>,
}

impl Scene {
    /// Flat ground at z = 0, no obstacles.
    pub fn flat() -> Self {
        Self::default()
    }

    /// Flat ground at z = 0 with `obstacles`.
    pub fn with_obstacles(obstacles: Vec<BoxObstacle>) -> Self {
        Self {
            ground_height: 0.0,
            obstacles,
        }
    }

    /// The ground and obstacles of a hylo-dynamics [`Terrain`]; obstacle `i` is named
    /// `obstacle_<i>`.
    pub fn from_terrain(terrain: &Terrain) -> Self {
        Self {
            ground_height: terrain.ground_height(),
            obstacles: terrain
                .obstacles()
                .iter()
                .enumerate()
                .map(|(i, o)| BoxObstacle {
                    name: format!("obstacle_{i}"),
                    pose: o.world_from_box,
                    size: o.size,
                })
                .collect(),
        }
    }

    /// This scene as a hylo-dynamics [`Terrain`] with room for `capacity` obstacles (what a
    /// perfect perception module would report).
    ///
    /// # Errors
    /// [`TerrainError`] when the obstacles exceed `capacity` or one is invalid.
    pub fn terrain(&self, capacity: usize) -> Result<Terrain, TerrainError> {
        let mut t = Terrain::new(self.ground_height, capacity);
        t.set_ground_height(self.ground_height)?;
        for o in &self.obstacles {
            t.push(o.obstacle())?;
        }
        Ok(t)
    }

    /// Checks every obstacle.
    ///
    /// # Errors
    /// [`SettingsError::BadObstacle`] for a non-finite pose or a size that is not positive.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if !self.ground_height.is_finite() {
            return Err(SettingsError::OutOfRange {
                field: "ground_height",
                expected: "finite",
            });
        }
        for (index, o) in self.obstacles.iter().enumerate() {
            let t = o.pose.translation.vector;
            let q = o.pose.rotation.coords;
            if !t.iter().chain(q.iter()).all(|v| v.is_finite()) {
                return Err(SettingsError::BadObstacle {
                    index,
                    problem: "pose is not finite",
                });
            }
            if !o.size.iter().all(|s| s.is_finite() && *s > 0.0) {
                return Err(SettingsError::BadObstacle {
                    index,
                    problem: "size must be finite and > 0",
                });
            }
        }
        Ok(())
    }
}
