//! The user's command to the planner: a motion mode and the virtual centre's velocity.

/// Motion modes of paper Sec. II-A.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub enum MotionMode {
    /// Brake to a stand: the virtual centre decelerates at the braking limit, swings that have
    /// started land, no new swing starts; the support shape may still be changed by rolling.
    #[default]
    Stop,
    /// Omnidirectional driving with all wheels on the ground (paper Eq. 4); obstacles are not
    /// crossed: the robot stops before them.
    Drive,
    /// Periodic walking (paper Eqs. 5-6): supporting feet stationary, lift sequence of the model.
    Walk,
    /// Hybrid obstacle crossing (paper Eqs. 7-8): driving, lifting each foot over obstacles or
    /// onto long ones; the crossing pattern (Fig. 3 a-c, bounding included) follows from speed and
    /// obstacle size.
    HybridCrossing,
    /// Moonwalk (paper Eq. 9): each foot swings forward and rolls back; the virtual centre stays.
    Moonwalk,
}

/// Velocity of the virtual centre in its heading frame: $(\dot r_{0,x}, \dot r_{0,y}, \omega)$.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Twist {
    /// Forward speed (m/s).
    pub vx: f64,
    /// Leftward speed (m/s).
    pub vy: f64,
    /// Yaw rate (rad/s).
    pub omega: f64,
}

impl Twist {
    /// A twist.
    pub const fn new(vx: f64, vy: f64, omega: f64) -> Self {
        Self { vx, vy, omega }
    }

    /// Zero velocity.
    pub const ZERO: Twist = Twist::new(0.0, 0.0, 0.0);

    /// Whether all three components are finite.
    pub fn is_finite(&self) -> bool {
        self.vx.is_finite() && self.vy.is_finite() && self.omega.is_finite()
    }

    /// Generalised speed $\sqrt{v_x^2 + v_y^2 + (\rho\omega)^2}$ for a characteristic radius ρ.
    pub fn speed(&self, rho: f64) -> f64 {
        (self.vx * self.vx + self.vy * self.vy + rho * rho * self.omega * self.omega).sqrt()
    }

    /// This twist times `k`.
    pub fn scaled(&self, k: f64) -> Self {
        Self::new(self.vx * k, self.vy * k, self.omega * k)
    }
}

/// The support shape while driving: the nominal feet $\mathbf L_i$ scaled along the heading frame's
/// axes. Changing it on the move gives the leg movement $\dot{\mathbf l}_i$ of paper Eq. 4.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Stance {
    /// Scale of the foot configuration along x (1 = nominal).
    pub length_scale: f64,
    /// Scale of the foot configuration along y (1 = nominal).
    pub width_scale: f64,
}

impl Default for Stance {
    fn default() -> Self {
        Self::NOMINAL
    }
}

impl Stance {
    /// The nominal stance.
    pub const NOMINAL: Stance = Stance {
        length_scale: 1.0,
        width_scale: 1.0,
    };
}

/// One tick's command.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct LocomotionCommand {
    /// The requested mode; a change takes effect without jumps (see
    /// [`HybridPlanner::tick`](super::HybridPlanner::tick)).
    pub mode: MotionMode,
    /// Requested virtual-centre velocity in its heading frame. In `Moonwalk`, (vx, vy) is the
    /// apparent walking speed (the stride is `(vx, vy) · (T_sw + T_st)`) and the virtual centre
    /// stays; ω is ignored there.
    pub twist: Twist,
    /// Requested support shape (Drive, HybridCrossing and Stop; the periodic gaits use it for their
    /// footholds).
    pub stance: Stance,
}

impl LocomotionCommand {
    /// A command in `mode` at `(vx, vy, ω)` with the nominal stance.
    pub fn new(mode: MotionMode, vx: f64, vy: f64, omega: f64) -> Self {
        Self {
            mode,
            twist: Twist::new(vx, vy, omega),
            stance: Stance::NOMINAL,
        }
    }

    /// Brake and stand.
    pub fn stop() -> Self {
        Self::new(MotionMode::Stop, 0.0, 0.0, 0.0)
    }
}
