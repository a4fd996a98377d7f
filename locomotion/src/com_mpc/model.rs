//! The immutable part of the CoM MPC: horizon, weights, prediction matrices and the gains of the
//! CoM height smoother.

use hylo_dynamics::{ContactPlan, JerkModel, Prediction};
use nalgebra::DMatrix;

use super::settings::{ComMpcSettings, SettingsError};

/// The robot facts the CoM MPC is built for. They come from the robot (its description and
/// kinematic model), never from the settings: the controller fills them in.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct ComMpcRobot {
    /// Number of legs $n$ (paper Eq. 1), the largest number of contacts of a support polygon.
    pub n_legs: usize,
    /// Nominal CoM height above the mean height of the supporting contacts (m): the robot's at
    /// its home posture (paper Eq. 10's terrain-decided height is this over the support).
    pub nominal_height: f64,
}

impl ComMpcRobot {
    /// Refuses no legs, or a nominal height that is not a finite positive number.
    ///
    /// # Errors
    /// [`SettingsError`] naming the field.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if self.n_legs == 0 {
            return Err(SettingsError {
                name: "n_legs",
                reason: "must be at least 1",
            });
        }
        if !crate::checks::is_positive(self.nominal_height) {
            return Err(SettingsError {
                name: "nominal_height",
                reason: "must be finite and positive",
            });
        }
        Ok(())
    }
}

/// The CoM MPC's model: built once from the robot's [`ComMpcRobot`] facts and
/// [`ComMpcSettings`], never changed (`Clone + Send + Sync`).
///
/// The horizon has $N$ knot intervals of $dt$ and $N + 1$ knots `0..=N`; knot 0 is the tick's time.
/// The QP has $2N$ variables, the jerks $\dddot C_x^{0..N-1}$ then $\dddot C_y^{0..N-1}$, and, with
/// hard constraints, $N \cdot \max(n, 3)$ constraint rows ($n$ = number of legs), for the knots
/// `1..=N`.
#[derive(Clone, Debug)]
pub struct ComMpcModel {
    pub(crate) robot: ComMpcRobot,
    pub(crate) settings: ComMpcSettings,
    pub(crate) n: usize,
    pub(crate) rows_per_knot: usize,
    pub(crate) prediction: Prediction,
    /// Height smoother: $\mathbf U_z = \mathbf G (\mathbf r - \mathbf P_{ps}\mathbf X_z^0)$.
    pub(crate) height_gain: DMatrix<f64>,
}

impl ComMpcModel {
    /// Builds the model for `robot` with `settings`.
    ///
    /// # Errors
    /// [`SettingsError`] if the robot's facts or the settings do not validate.
    ///
    /// # Examples
    /// ```
    /// use hylo_locomotion::com_mpc::{ComMpcModel, ComMpcRobot, ComMpcSettings};
    /// let robot = ComMpcRobot { n_legs: 4, nominal_height: 0.9 };
    /// let model = ComMpcModel::new(robot, ComMpcSettings::default()).unwrap();
    /// assert_eq!(model.n_knots(), 17);
    /// let plan = model.contact_plan_template();
    /// assert_eq!((plan.n_legs(), plan.n_knots()), (4, 17));
    /// ```
    pub fn new(robot: ComMpcRobot, settings: ComMpcSettings) -> Result<Self, SettingsError> {
        robot.validate()?;
        settings.validate()?;
        let n = settings.n_intervals();
        let jerk = JerkModel::new(settings.dt).map_err(|_| SettingsError {
            name: "dt",
            reason: "must be finite and positive",
        })?;
        let prediction = Prediction::new(&jerk, n);
        // Height smoother (unconstrained jerk MPC on z):
        // min α_z‖U_z‖² + β_z‖P_ps X⁰ + P_pu U_z − r‖²  ⇒  U_z = (α_z I + β_z P_puᵀP_pu)⁻¹ β_z P_puᵀ (r − P_ps X⁰)
        let ppu = prediction.pos_from_jerk();
        let mut m = ppu.transpose() * ppu * settings.height_weight;
        for i in 0..n {
            m[(i, i)] += settings.height_jerk_weight;
        }
        let height_gain = match m.cholesky() {
            Some(ch) => ch.solve(&(ppu.transpose() * settings.height_weight)),
            None => {
                return Err(SettingsError {
                    name: "height_jerk_weight",
                    reason: "makes the height smoother singular",
                })
            }
        };
        Ok(Self {
            // a segment's two rows plus its capture-point row fit in max(n, 3)
            rows_per_knot: robot.n_legs.max(3),
            robot,
            settings,
            n,
            prediction,
            height_gain,
        })
    }

    /// The robot facts the model was built for.
    pub fn robot(&self) -> &ComMpcRobot {
        &self.robot
    }

    /// The settings the model was built from.
    pub fn settings(&self) -> &ComMpcSettings {
        &self.settings
    }

    /// Number of knot intervals $N$.
    pub fn n_intervals(&self) -> usize {
        self.n
    }

    /// Number of knots $N + 1$ (knot 0 = the tick's time): the knot count of the [`ContactPlan`].
    pub fn n_knots(&self) -> usize {
        self.n + 1
    }

    /// Knot interval $dt$ (s).
    pub fn dt(&self) -> f64 {
        self.settings.dt
    }

    /// Number of legs $n$.
    pub fn n_legs(&self) -> usize {
        self.robot.n_legs
    }

    /// Number of QP variables $2N$.
    pub fn n_variables(&self) -> usize {
        2 * self.n
    }

    /// Number of hard-constraint rows $N \max(n, 3)$ (0 with hard constraints off).
    pub fn n_constraints(&self) -> usize {
        if self.settings.hard_constraints {
            self.n * self.rows_per_knot
        } else {
            0
        }
    }

    /// Constraint rows reserved per knot, $\max(n, 3)$.
    pub fn rows_per_knot(&self) -> usize {
        self.rows_per_knot
    }

    /// The condensed prediction matrices of one axis over the horizon.
    pub fn prediction(&self) -> &Prediction {
        &self.prediction
    }

    /// A [`ContactPlan`] of the size this MPC expects: `n_legs()` legs, `n_knots()` = $N + 1$ knots,
    /// spaced `dt()`. The planner allocates it once and refills it every tick.
    pub fn contact_plan_template(&self) -> ContactPlan {
        ContactPlan::new(self.n_legs(), self.n_knots(), self.dt())
    }

    /// Whether `plan` has this model's leg count, knot count and knot interval.
    pub fn fits(&self, plan: &ContactPlan) -> bool {
        plan.n_legs() == self.n_legs()
            && plan.n_knots() == self.n_knots()
            && (plan.dt() - self.dt()).abs() <= 1e-9 * self.dt()
    }
}
