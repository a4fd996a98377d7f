//! Errors of the per-tick kinematics.

/// A configuration (or velocity) that the kinematics refuse.
///
/// Returned by `forward_kinematics`, [`integrate`](crate::integrate) and
/// [`difference`](crate::difference); the outputs are left untouched when it is.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum StateError {
    /// `q[index]` (or `v[index]`) is NaN or infinite.
    #[error("coordinate {index} is not a finite number")]
    NonFinite {
        /// Index of the coordinate.
        index: usize,
    },
    /// The base quaternion `q[3..7]` is too far from unit norm to be an orientation
    /// (|‖quat‖ − 1| > [`QUATERNION_NORM_TOLERANCE`](crate::QUATERNION_NORM_TOLERANCE)).
    #[error("base quaternion has norm {norm}, not 1")]
    QuaternionNorm {
        /// Its norm.
        norm: f64,
    },
    /// The time step is NaN, infinite or negative.
    #[error("time step {dt} is not a finite non-negative number")]
    TimeStep {
        /// The time step, s.
        dt: f64,
    },
}
