//! The controller as a robot runs it: fed by its own sensors through the state estimator.
//!
//! [`OnboardController`] wires the [`StateEstimator`] (IMU plus leg-and-wheel odometry) to the
//! [`Controller`]: each tick the estimator fuses this instant's IMU sample and joint encoders,
//! with the contacts the last plan had and the perceived terrain's height under each planned
//! wheel; the controller then ticks on the estimate. A real robot's loop and the simulator's
//! closed loop both call it; the simulator only feeds it.

use crate::controller::{
    ControlCommand, Controller, ControllerSettings, ControllerSetupError, MeasuredState, TickOutput,
};
use crate::description::ResolvedDescription;
use crate::estimator::{
    EstimatedState, EstimatorError, EstimatorInput, EstimatorSettings, EstimatorSetupError,
    ImuMeasurement, StateEstimator, StateEstimatorModel,
};
use hylo_dynamics::Terrain;
use hylo_robot::Kinematics;
use nalgebra::Vector3;

/// Why an [`OnboardController`] could not be built.
#[derive(Debug, thiserror::Error)]
pub enum OnboardSetupError {
    /// The controller.
    #[error("controller: {0}")]
    Controller(#[from] ControllerSetupError),
    /// The estimator.
    #[error("state estimator: {0}")]
    Estimator(#[from] EstimatorSetupError),
}

/// One instant's proprioceptive sensors.
#[derive(Copy, Clone, Debug)]
pub struct OnboardSensors<'a> {
    /// The IMU sample.
    pub imu: &'a ImuMeasurement,
    /// Joint encoder positions (rad), the model's joint order (length dof).
    pub joint_position: &'a [f64],
    /// Joint encoder velocities (rad/s), length dof.
    pub joint_velocity: &'a [f64],
}

/// The controller fed by the state estimator (see the module documentation).
pub struct OnboardController<K: Kinematics> {
    controller: Controller<K>,
    estimator: StateEstimator<K>,
    kin: K,
    /// Per leg: whether the last plan had it supporting.
    support: Vec<bool>,
    /// Per leg: the perceived terrain's height under its planned wheel.
    ground: Vec<f64>,
}

impl<K: Kinematics + Clone> OnboardController<K> {
    /// Builds the controller for `kin` and `description` with `settings`, and the estimator
    /// with `estimator` and the IMU at the description's IMU frame. The estimator starts
    /// uninitialised: call [`OnboardController::reset_position`] with where the robot stands.
    ///
    /// # Errors
    /// [`OnboardSetupError`] when a part refuses its set-up.
    pub fn new(
        kin: K,
        description: ResolvedDescription,
        settings: ControllerSettings,
        estimator: EstimatorSettings,
    ) -> Result<Self, OnboardSetupError> {
        let model = StateEstimatorModel::for_robot(&kin, &description, estimator)?;
        let estimator = StateEstimator::new(&kin, model);
        let n_legs = description.n_legs();
        let controller = Controller::new(kin.clone(), description, settings)?;
        Ok(Self {
            controller,
            estimator,
            kin,
            support: vec![true; n_legs],
            ground: vec![0.0; n_legs],
        })
    }
}

impl<K: Kinematics> OnboardController<K> {
    /// Restarts the estimate at a known base position (world frame, m), at rest: where the
    /// robot stands at start (a map's origin).
    ///
    /// # Errors
    /// [`EstimatorError::NonFinite`] for a non-finite position; nothing changes then.
    pub fn reset_position(&mut self, position: Vector3<f64>) -> Result<(), EstimatorError> {
        self.estimator.reset_state(position, Vector3::zeros())
    }

    /// Fuses this instant's `sensors`, `dt` (s) after the last update, with the last plan's
    /// contacts and the heights of `terrain` under the planned wheels; returns the estimate.
    ///
    /// # Errors
    /// [`EstimatorError`] if the estimator refuses the input (NaN, wrong lengths, ...): the
    /// estimate is then left as it was.
    ///
    /// # Allocation
    /// None.
    pub fn estimate(
        &mut self,
        dt: f64,
        sensors: &OnboardSensors<'_>,
        terrain: &Terrain,
    ) -> Result<&EstimatedState, EstimatorError> {
        let feet = &self.controller.planner().output().feet;
        for (i, g) in self.ground.iter_mut().enumerate() {
            *g = feet.get(i).map_or(terrain.ground_height(), |f| {
                terrain.height_at(f.position.x, f.position.y)
            });
        }
        let input = EstimatorInput {
            dt,
            imu: sensors.imu,
            joint_position: sensors.joint_position,
            joint_velocity: sensors.joint_velocity,
            support: &self.support,
            ground_height: &self.ground,
        };
        self.estimator.update(&self.kin, &input)
    }

    /// One controller tick on `measured` (the estimate, or another source of the base state),
    /// then the plan's contacts kept for the next estimate. See [`Controller::tick`].
    ///
    /// # Allocation
    /// None.
    pub fn tick(
        &mut self,
        measured: &MeasuredState<'_>,
        command: &ControlCommand,
        terrain: &Terrain,
    ) -> TickOutput<'_> {
        self.controller.tick(measured, command, terrain);
        for (s, c) in self.support.iter_mut().zip(self.controller.contacts()) {
            *s = c;
        }
        TickOutput {
            command: self.controller.command(),
            report: self.controller.report(),
        }
    }

    /// The controller.
    pub fn controller(&self) -> &Controller<K> {
        &self.controller
    }

    /// The last state estimate.
    pub fn estimated(&self) -> &EstimatedState {
        self.estimator.state()
    }

    /// The kinematic model the estimator runs on.
    pub fn kinematics(&self) -> &K {
        &self.kin
    }
}
