//! Errors of the planner: misuse of the API or invalid input data. How a plan turned out (slowed
//! down, stopped before an obstacle) is not an error but part of the output's status.

use super::model::ModelError;
use super::settings::SettingsError;

/// Misuse of [`HybridPlanner`](super::HybridPlanner) or bad input; the planner is left as it was.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlannerError {
    /// The model is inconsistent.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The settings are out of range.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// A command with NaN or infinite velocity or stance.
    #[error("command is not finite")]
    NonFiniteCommand,
    /// A stance scale that is not positive.
    #[error("stance scales must be positive")]
    InvalidStance,
    /// A tick time that is not finite or does not advance.
    #[error("tick time {time} s does not advance from {previous} s")]
    TimeNotAdvancing {
        /// The time given (s).
        time: f64,
        /// The previous tick's time (s).
        previous: f64,
    },
    /// The gap since the previous tick exceeds `max_time_gap`: the plan is stale, call `reset`.
    #[error("{gap} s since the previous tick exceeds max_time_gap = {max} s; reset the planner")]
    StaleTime {
        /// The gap (s).
        gap: f64,
        /// The limit (s).
        max: f64,
    },
    /// A tick before `reset`.
    #[error(
        "the planner must be reset (initialised from the robot's state) before the first tick"
    )]
    NotInitialised,
    /// A terrain with more obstacles than the planner was sized for.
    #[error("terrain holds {len} obstacles, the planner was sized for {max}")]
    TooManyObstacles {
        /// Obstacles in the terrain.
        len: usize,
        /// The planner's `max_obstacles`.
        max: usize,
    },
    /// A slice of the wrong length.
    #[error("`{name}` has {len} entries, expected {expected}")]
    Dimension {
        /// Which argument.
        name: &'static str,
        /// Its length.
        len: usize,
        /// The expected length.
        expected: usize,
    },
    /// Non-finite state given to `reset`.
    #[error("reset state `{0}` is not finite")]
    NonFiniteState(&'static str),
}
