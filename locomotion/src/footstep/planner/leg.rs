//! The planner's per-leg state: what every leg has, and what swings, what rolls and what walks.

use super::super::geometry::Move;
use nalgebra::{Vector2, Vector3};

/// Most vertical moves queued in one swing.
const MAX_MOVES: usize = 4;

/// One leg's plan state: the foot's $(\mathbf r_i, c_i)$ (paper Eq. 1) with its velocity and wheel
/// heading, and the state of the mode that moves it.
#[derive(Copy, Clone, Debug, Default)]
pub(super) struct Leg {
    /// In the air ($c_i = 0$): a crossing's swing (Eqs. 7-8) or a gait's (Eqs. 5-6, 9).
    pub(super) swinging: bool,
    /// Support: surface under the foot. Swing: surface it left (m).
    pub(super) support_z: f64,
    /// Swing: surface it will land on (m).
    pub(super) land_z: f64,
    /// Foot reference $\mathbf r_i$ (world, m).
    pub(super) pos: Vector3<f64>,
    /// Foot velocity $\dot{\mathbf r}_i$ (world, m/s).
    pub(super) vel: Vector3<f64>,
    /// Wheel heading (world, rad).
    pub(super) heading: f64,
    /// Wheel heading rate (rad/s).
    pub(super) heading_rate: f64,
    /// What swings: the vertical profile of the swing in progress.
    pub(super) swing: SwingProfile,
    /// What rolls (driving, crossing, stop): the foot's offset from the virtual centre.
    pub(super) roll: RollingLeg,
    /// What walks (walk, moonwalk): the step's footholds and the gait clock.
    pub(super) step: GaitStep,
}

/// A swing's vertical profile: a queue of smooth vertical moves from the lift-off height.
#[derive(Copy, Clone, Debug, Default)]
pub(super) struct SwingProfile {
    /// Height at lift-off (m).
    pub(super) z_lo: f64,
    /// The summed `dz` of the finished moves dropped from the queue (m).
    pub(super) z_folded: f64,
    pub(super) moves: [Move; MAX_MOVES],
    pub(super) n_moves: usize,
    /// Planned apex height (m).
    pub(super) apex: f64,
    /// The last move lands the foot.
    pub(super) descending: bool,
    /// Lift-off time (s).
    pub(super) t_lo: f64,
    /// Touch-down time (s).
    pub(super) t_td: f64,
}

/// A rolling leg (paper Eq. 4): its offset $\mathbf l_i$ from the virtual centre, and the
/// conflict its crossing swing is for (Eq. 7).
#[derive(Copy, Clone, Debug, Default)]
pub(super) struct RollingLeg {
    /// Offset $\mathbf l_i$ from the virtual centre (heading frame, m).
    pub(super) l: Vector2<f64>,
    /// Its rate $\dot{\mathbf l}_i$ (m/s).
    pub(super) l_dot: Vector2<f64>,
    /// Swing: the foot has been over the conflict it lifted for.
    pub(super) cleared: bool,
    /// Odometer interval (σ) of the conflict this swing crosses.
    pub(super) task: (f64, f64),
    /// Swing: lifted with a group that leaves a line support (a pair in the air, Fig. 3 c).
    pub(super) on_line: bool,
}

/// A walking or moonwalking leg (paper Eqs. 5-6, 9): the step's lift-off and touch-down places
/// and the gait clock.
#[derive(Copy, Clone, Debug, Default)]
pub(super) struct GaitStep {
    /// Lift-off place (world, m).
    pub(super) xy_lo: Vector2<f64>,
    /// Foothold (world, m).
    pub(super) xy_to: Vector2<f64>,
    /// Time of the next scheduled lift (s).
    pub(super) next_lift: f64,
    /// Moonwalk: rolling back to the lift-off place (Eq. 9).
    pub(super) rolling_back: bool,
    /// Moonwalk: when the roll back started (s).
    pub(super) roll_back_t0: f64,
}

impl SwingProfile {
    /// Swing height and vertical velocity at `t` from the queued moves.
    pub(super) fn z_at(&self, t: f64) -> (f64, f64) {
        let mut z = self.z_lo + self.z_folded;
        let mut vz = 0.0;
        for m in &self.moves[..self.n_moves] {
            let (dz, v) = m.eval(t);
            z += dz;
            vz += v;
        }
        (z, vz)
    }

    /// When the last queued move ends (s); the lift-off time if none.
    pub(super) fn moves_end(&self) -> f64 {
        self.moves[..self.n_moves]
            .iter()
            .map(|m| m.t1())
            .fold(self.t_lo, f64::max)
    }

    /// Height the swing reaches once its queued moves are done.
    pub(super) fn planned_top(&self) -> f64 {
        self.z_lo + self.z_folded + self.moves[..self.n_moves].iter().map(|m| m.dz).sum::<f64>()
    }

    /// Starts a new profile at height `z_lo` at time `t_lo`, with no moves queued.
    pub(super) fn restart(&mut self, t_lo: f64, z_lo: f64) {
        self.t_lo = t_lo;
        self.z_lo = z_lo;
        self.n_moves = 0;
        self.z_folded = 0.0;
    }

    /// Empties the queue (the foot has landed).
    pub(super) fn clear(&mut self) {
        self.n_moves = 0;
        self.z_folded = 0.0;
    }

    /// Queues a vertical move. The moves finished by `t` are folded into `z_folded` first (exactly: a
    /// finished move contributes its whole `dz`); if the queue is still full, `m` is merged into
    /// the last move (one smooth move to the combined height, ending when `m` would), which
    /// shifts the height in progress only by the size of the raise, never by a whole move.
    pub(super) fn push_move(&mut self, t: f64, m: Move) {
        let finished = self.moves[..self.n_moves]
            .iter()
            .take_while(|mv| mv.t1() <= t)
            .count();
        if finished > 0 {
            self.z_folded += self.moves[..finished].iter().map(|mv| mv.dz).sum::<f64>();
            self.moves.copy_within(finished..self.n_moves, 0);
            self.n_moves -= finished;
        }
        if self.n_moves < MAX_MOVES {
            self.moves[self.n_moves] = m;
            self.n_moves += 1;
        } else {
            let last = &mut self.moves[MAX_MOVES - 1];
            let end = last.t1().max(m.t1());
            *last = Move {
                t0: last.t0,
                duration: end - last.t0,
                dz: last.dz + m.dz,
            };
        }
    }
}

impl Leg {
    /// Swing height and vertical velocity at `t` (see [`SwingProfile::z_at`]).
    pub(super) fn swing_z(&self, t: f64) -> (f64, f64) {
        self.swing.z_at(t)
    }

    /// Lands the foot: on the ground at `land_z`, the swing's queue emptied.
    pub(super) fn touch_down(&mut self) {
        self.swinging = false;
        self.support_z = self.land_z;
        self.swing.clear();
    }
}
