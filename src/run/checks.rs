//! A scenario's `[checks]` table (paper Sec. IV; issue 7): limits with documented defaults.

use serde::{Deserialize, Serialize};

/// The checks of one scenario. Every field has a default; a scenario's `[checks]` table overrides
/// them by name (unknown names are errors).
///
/// ```toml
/// [checks]
/// max_tilt_deg = 10.0          # |roll|, |pitch| of the pelvis (deg)
/// base_height = [0.6, 1.3]     # pelvis height above the ground (m); default: 0.65-1.4 x home
/// end_x_min = 2.2              # the base ends at least this far along x (m), past the obstacle
/// max_displacement = 0.03      # base displacement from start to end (m), for the moonwalk
/// com_rms_max = 0.02           # measured vs planned CoM (m RMS)
/// hub_rms_max = 0.02           # measured vs planned wheel hubs (m RMS, over all legs)
/// max_obstacle_contacts = 0    # ticks with a robot–obstacle contact other than a wheel on a top face
/// max_faults = 0               # controller ticks that ended in a fault
/// min_swings = 2               # at least this many lift-offs in total
/// max_swings = 4               # at most this many
/// ```
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Checks {
    /// Largest |roll| or |pitch| of the pelvis (deg). Default 10.
    pub max_tilt_deg: f64,
    /// Allowed pelvis height above the ground (m). Default `None`: 0.65 to 1.4 times the robot's
    /// pelvis height at its home posture ([`HOME_HEIGHT_BAND`]; Pholus: 0.60 to 1.30 m).
    pub base_height: Option<[f64; 2]>,
    /// The base must end at least this far along x (m). Default none.
    pub end_x_min: Option<f64>,
    /// The base must end within this distance of its start (m). Default none.
    pub max_displacement: Option<f64>,
    /// Largest RMS distance of the measured CoM from the planned one (m). Default 0.02.
    pub com_rms_max: f64,
    /// Largest RMS distance of the measured wheel hubs from the planned ones (m). Default 0.02.
    pub hub_rms_max: f64,
    /// Largest number of ticks with a forbidden robot–obstacle contact. Default 0.
    pub max_obstacle_contacts: usize,
    /// Largest number of faulted controller ticks. Default 0.
    pub max_faults: usize,
    /// Fewest lift-offs over the run (all legs). Default none.
    pub min_swings: Option<usize>,
    /// Most lift-offs over the run (all legs). Default none.
    pub max_swings: Option<usize>,
}

/// The default band of the pelvis height, as fractions of its height at the home posture.
pub const HOME_HEIGHT_BAND: [f64; 2] = [0.65, 1.4];

impl Checks {
    /// The pelvis height band (m) for a robot whose pelvis stands `home_height` above the ground
    /// at its home posture.
    pub fn base_height_band(&self, home_height: f64) -> [f64; 2] {
        self.base_height.unwrap_or([
            HOME_HEIGHT_BAND[0] * home_height,
            HOME_HEIGHT_BAND[1] * home_height,
        ])
    }
}

impl Default for Checks {
    fn default() -> Self {
        Self {
            max_tilt_deg: 10.0,
            base_height: None,
            end_x_min: None,
            max_displacement: None,
            com_rms_max: 0.02,
            hub_rms_max: 0.02,
            max_obstacle_contacts: 0,
            max_faults: 0,
            min_swings: None,
            max_swings: None,
        }
    }
}

/// One check's outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CheckOutcome {
    /// What is checked.
    pub name: String,
    /// The measured value.
    pub value: f64,
    /// The limit, as text (`<= 0.02`, `in [0.6, 1.3]`).
    pub limit: String,
    /// Whether it holds.
    pub passed: bool,
}

impl CheckOutcome {
    pub(crate) fn at_most(name: &str, value: f64, max: f64) -> Self {
        Self {
            name: name.to_owned(),
            value,
            limit: format!("<= {max}"),
            passed: value <= max,
        }
    }

    pub(crate) fn at_least(name: &str, value: f64, min: f64) -> Self {
        Self {
            name: name.to_owned(),
            value,
            limit: format!(">= {min}"),
            passed: value >= min,
        }
    }
}
