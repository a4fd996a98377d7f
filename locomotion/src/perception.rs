//! The perception module's obstacle tracker: smooths noisy obstacle detections into the terrain
//! the controller plans on.

use crate::checks::{is_non_negative, is_positive};
use hylo_dynamics::terrain::Obstacle;
use hylo_dynamics::Terrain;
use nalgebra::{Isometry3, Translation3, Vector3};

/// Why an [`ObstacleTracker`] could not be built.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum TrackerError {
    /// A setting out of range.
    #[error("tracker setting `{name}` = {value} is out of range ({expected})")]
    Setting {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}

/// Tracks each obstacle's pose through a first-order filter of its detections,
/// $x \leftarrow x + \alpha (z - x)$ with $\alpha = 1 - e^{-1/(f\,\tau)}$ for detections at
/// rate $f$ and time constant $\tau$ (heading by spherical interpolation), from its first
/// detection after it came into view, which is taken as it is. Time constant 0: the raw
/// detections.
///
/// Obstacles are known by an index (a perception module's track id, below the capacity given
/// at set-up). A report is [`ObstacleTracker::begin_report`], then
/// [`ObstacleTracker::detected`] or [`ObstacleTracker::lost`] per obstacle, then
/// [`ObstacleTracker::publish`] into the controller's terrain.
///
/// # Allocation
/// Only in [`ObstacleTracker::new`].
#[derive(Clone, Debug)]
pub struct ObstacleTracker {
    alpha: f64,
    /// The tracked pose of each obstacle (`None` while out of view).
    tracked: Vec<Option<Isometry3<f64>>>,
    report: Vec<Obstacle>,
    /// Most obstacles in a report.
    capacity: usize,
}

impl ObstacleTracker {
    /// A tracker of up to `n_tracks` obstacles whose reports hold up to `capacity` of them, for
    /// detections at `rate` (Hz) with time constant `time_constant` (s, 0 for none).
    ///
    /// # Errors
    /// [`TrackerError::Setting`] for a rate not finite and positive, or a time constant
    /// negative or not finite.
    pub fn new(
        n_tracks: usize,
        capacity: usize,
        rate: f64,
        time_constant: f64,
    ) -> Result<Self, TrackerError> {
        if !is_positive(rate) {
            return Err(TrackerError::Setting {
                name: "rate",
                value: rate,
                expected: "finite and positive",
            });
        }
        if !is_non_negative(time_constant) {
            return Err(TrackerError::Setting {
                name: "time_constant",
                value: time_constant,
                expected: "finite and non-negative",
            });
        }
        let alpha = if time_constant > 0.0 {
            1.0 - (-1.0 / (rate * time_constant)).exp()
        } else {
            1.0
        };
        Ok(Self {
            alpha,
            tracked: vec![None; n_tracks],
            report: Vec::with_capacity(capacity),
            capacity,
        })
    }

    /// The filter's gain α per detection.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// Starts a new report (the obstacles detected since are the ones published).
    pub fn begin_report(&mut self) {
        self.report.clear();
    }

    /// Obstacle `id` is out of view: its track ends (an index beyond the tracks is ignored).
    pub fn lost(&mut self, id: usize) {
        if let Some(t) = self.tracked.get_mut(id) {
            *t = None;
        }
    }

    /// Obstacle `id` detected at `world_from_box` with `size` (m): filters its pose, adds it
    /// to the report (while the report has room) and returns the filtered pose; `None` for an
    /// index beyond the tracks (nothing is reported then).
    pub fn detected(
        &mut self,
        id: usize,
        world_from_box: Isometry3<f64>,
        size: Vector3<f64>,
    ) -> Option<Isometry3<f64>> {
        let alpha = self.alpha;
        let tracked = self.tracked.get_mut(id)?;
        let pose = match *tracked {
            Some(prev) => {
                let dp = world_from_box.translation.vector - prev.translation.vector;
                let rotation = prev
                    .rotation
                    .try_slerp(&world_from_box.rotation, alpha, 1e-9)
                    .unwrap_or(world_from_box.rotation);
                Isometry3::from_parts(
                    Translation3::from(prev.translation.vector + dp * alpha),
                    rotation,
                )
            }
            None => world_from_box,
        };
        *tracked = Some(pose);
        if self.report.len() < self.capacity {
            self.report.push(Obstacle {
                world_from_box: pose,
                size,
            });
        }
        Some(pose)
    }

    /// The obstacles of the current report.
    pub fn report(&self) -> &[Obstacle] {
        &self.report
    }

    /// Puts the report into `terrain` (see [`Terrain::set_obstacles`]).
    ///
    /// # Errors
    /// As [`Terrain::set_obstacles`]: the terrain then keeps its previous obstacles.
    pub fn publish(
        &self,
        terrain: &mut Terrain,
    ) -> Result<(), hylo_dynamics::terrain::TerrainError> {
        terrain.set_obstacles(&self.report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::UnitQuaternion;

    fn at(x: f64, yaw: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(x, 0.0, 0.0),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
        )
    }

    #[test]
    fn the_first_detection_is_taken_as_it_is_then_filtered() {
        let mut tr = ObstacleTracker::new(2, 2, 20.0, 0.25).unwrap();
        let size = Vector3::new(0.1, 0.5, 0.1);
        let a = tr.alpha();
        assert!((a - (1.0 - (-1.0f64 / 5.0).exp())).abs() < 1e-15);
        tr.begin_report();
        assert_eq!(tr.detected(0, at(1.0, 0.0), size).unwrap(), at(1.0, 0.0));
        tr.begin_report();
        let p = tr.detected(0, at(2.0, 0.2), size).unwrap();
        assert!((p.translation.x - (1.0 + a)).abs() < 1e-12);
        assert!((p.rotation.angle() - 0.2 * a).abs() < 1e-9);
        assert_eq!(tr.report().len(), 1);
        // Out of view and back: taken as it is again.
        tr.lost(0);
        tr.begin_report();
        assert_eq!(tr.detected(0, at(3.0, 0.0), size).unwrap(), at(3.0, 0.0));
    }

    #[test]
    fn without_a_time_constant_the_detections_pass_through() {
        let mut tr = ObstacleTracker::new(1, 1, 20.0, 0.0).unwrap();
        let size = Vector3::new(0.1, 0.5, 0.1);
        tr.begin_report();
        tr.detected(0, at(1.0, 0.0), size);
        tr.begin_report();
        let p = tr.detected(0, at(2.0, 0.3), size).unwrap();
        assert!((p.translation.vector - at(2.0, 0.3).translation.vector).norm() < 1e-12);
        assert!(p.rotation.angle_to(&at(2.0, 0.3).rotation) < 1e-9);
    }

    #[test]
    fn bad_settings_and_unknown_tracks_are_refused() {
        assert!(ObstacleTracker::new(1, 1, 0.0, 0.1).is_err());
        assert!(ObstacleTracker::new(1, 1, 20.0, f64::NAN).is_err());
        let mut tr = ObstacleTracker::new(1, 0, 20.0, 0.1).unwrap();
        assert_eq!(tr.detected(5, at(1.0, 0.0), Vector3::repeat(0.1)), None);
        // A full report keeps tracking but reports no more.
        assert!(tr.detected(0, at(1.0, 0.0), Vector3::repeat(0.1)).is_some());
        assert!(tr.report().is_empty());
        let mut terrain = Terrain::default();
        assert!(tr.publish(&mut terrain).is_ok());
    }
}
