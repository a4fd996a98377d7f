//! Errors of the state estimator.

use hylo_robot::StateError;

/// Why a [`StateEstimatorModel`](super::StateEstimatorModel) could not be built.
#[derive(Copy, Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum EstimatorSetupError {
    /// A setting that is not finite and positive.
    #[error("estimator setting `{field}` must be finite and > 0")]
    Setting {
        /// The field.
        field: &'static str,
    },
    /// The model has a fixed base: there is nothing to estimate.
    #[error("the robot model has a fixed base")]
    FixedBase,
    /// No legs were given.
    #[error("the estimator needs at least one leg")]
    NoLegs,
    /// A leg's frame or joint is not one of the model's, or its radius is not positive.
    #[error("leg {leg}: {problem}")]
    BadLeg {
        /// Index of the leg.
        leg: usize,
        /// What is wrong.
        problem: &'static str,
    },
    /// The IMU frame is not one of the model's.
    #[error("the IMU frame is not one of the model's frames")]
    ImuFrame,
}

/// Bad input to [`StateEstimator::update`](super::StateEstimator::update). The estimate is left as
/// it was.
#[derive(Copy, Clone, Debug, PartialEq, thiserror::Error)]
pub enum EstimatorError {
    /// A slice of the wrong length.
    #[error("`{what}` has length {given}, expected {expected}")]
    Length {
        /// The argument.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        given: usize,
    },
    /// A NaN or infinite input.
    #[error("`{what}`[{index}] is not finite")]
    NonFinite {
        /// The argument.
        what: &'static str,
        /// The entry (0 for a scalar).
        index: usize,
    },
    /// The IMU quaternion is not a unit quaternion (norm off by more than 1e-3).
    #[error("IMU orientation quaternion has norm {norm}")]
    QuaternionNorm {
        /// Its norm.
        norm: f64,
    },
    /// A time step that is not in (0, `max_dt`].
    #[error("time step {dt} s outside (0, max_dt]")]
    TimeStep {
        /// The time step, s.
        dt: f64,
    },
    /// The kinematics refused the joint positions.
    #[error("kinematics: {0}")]
    Kinematics(StateError),
    /// The update produced a non-finite estimate (ill-conditioned covariance); it was discarded.
    #[error("the filter update was not finite and was discarded")]
    Numerical,
}
