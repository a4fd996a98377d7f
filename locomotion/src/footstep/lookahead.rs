//! The look-ahead of hybrid obstacle crossing: each foot's path ahead, under the virtual centre's
//! current direction of motion, cut into *level* stretches (the wheel's footprint wholly on the
//! ground or wholly on a level obstacle top, so the foot may support there, paper Eq. 3) and
//! *conflict* stretches (the footprint near or over an obstacle: the foot must be in the air, above
//! the obstacle by the clearance). Eq. 7's lift distance $\mathbf d_i$ and the landing after the
//! obstacle (Eq. 8) are read from these stretches.
//!
//! The path parameter τ is the virtual centre's generalised distance
//! $\int \sqrt{v_x^2 + v_y^2 + (\rho\omega)^2}\,dt$ along a constant direction of motion, so the
//! stretches do not depend on speed. Samples are `preview_step` apart in foot distance; the
//! footprint is inflated by half that spacing, which (the signed distance being 1-Lipschitz) makes
//! the sampled stretches conservative: no conflict between samples is missed.

use super::command::Twist;
use super::geometry::Pose2;
use super::model::PlannerModel;
use super::settings::PlannerSettings;
use hylo_dynamics::terrain::{wheel_footprint_radius, Prism, Terrain};
use nalgebra::Vector2;

/// Most stretches kept per leg; a path with more is cut short there.
pub(crate) const MAX_STRETCHES: usize = 24;

/// Obstacles lower than this above the ground are ignored (m).
pub(crate) const FLAT_TOLERANCE: f64 = 1e-3;

/// What a stretch of a foot's path is.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(crate) enum StretchKind {
    /// The footprint wholly on a level surface at height `z`: the ground (`obstacle == None`) or
    /// an obstacle's top.
    Level { z: f64, obstacle: Option<usize> },
    /// The footprint near or over obstacles whose highest point is `top`.
    Conflict { top: f64, obstacle: usize },
}

/// A stretch `[start, end]` of path parameter τ.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(crate) struct Stretch {
    pub kind: StretchKind,
    pub start: f64,
    pub end: f64,
}

impl Stretch {
    pub fn is_conflict(&self) -> bool {
        matches!(self.kind, StretchKind::Conflict { .. })
    }
}

/// One leg's stretches.
#[derive(Clone, Debug)]
pub(crate) struct LegPath {
    pub stretches: [Stretch; MAX_STRETCHES],
    pub len: usize,
    /// Foot distance per unit τ (the foot's speed at unit generalised speed).
    pub foot_rate: f64,
}

impl LegPath {
    pub fn as_slice(&self) -> &[Stretch] {
        &self.stretches[..self.len]
    }

    /// Index of the stretch containing τ (the last one if beyond).
    pub fn index_at(&self, tau: f64) -> usize {
        let s = self.as_slice();
        for (k, st) in s.iter().enumerate() {
            if tau < st.end {
                return k;
            }
        }
        s.len().saturating_sub(1)
    }

    /// The first conflict stretch that ends after τ.
    pub fn next_conflict(&self, tau: f64) -> Option<(usize, &Stretch)> {
        self.as_slice()
            .iter()
            .enumerate()
            .find(|(_, s)| s.is_conflict() && s.end > tau)
    }
}

/// The look-ahead of all legs, rebuilt when its inputs change.
#[derive(Clone, Debug)]
pub(crate) struct Lookahead {
    pub legs: Vec<LegPath>,
    /// Pose at τ = 0.
    pub origin: Pose2,
    /// Unit direction of motion (generalised speed 1).
    pub dir: Twist,
    /// Odometer value σ at τ = 0.
    pub sigma0: f64,
    /// Terrain revision it was built from.
    pub revision: u64,
    /// Foot offsets it was built with.
    pub offsets: Vec<Vector2<f64>>,
    /// Length of the preview in τ.
    pub horizon: f64,
    /// Sample step in τ: stretch ends are known to within it.
    pub dtau: f64,
    pub valid: bool,
    /// Whether any leg meets any conflict.
    pub any_conflict: bool,
    // Scratch, sized at set-up.
    poses: Vec<(Vector2<f64>, f64, f64)>,
    relevant: Vec<usize>,
}

impl Lookahead {
    pub fn new(model: &PlannerModel, settings: &PlannerSettings, max_obstacles: usize) -> Self {
        let n = model.n_legs();
        let n_samples = (settings.preview_distance / settings.preview_step).ceil() as usize + 1;
        let empty = Stretch {
            kind: StretchKind::Level {
                z: 0.0,
                obstacle: None,
            },
            start: 0.0,
            end: f64::INFINITY,
        };
        Self {
            legs: vec![
                LegPath {
                    stretches: [empty; MAX_STRETCHES],
                    len: 1,
                    foot_rate: 1.0,
                };
                n
            ],
            origin: Pose2::default(),
            dir: Twist::new(1.0, 0.0, 0.0),
            sigma0: 0.0,
            revision: u64::MAX,
            offsets: vec![Vector2::zeros(); n],
            horizon: 0.0,
            dtau: 0.0,
            valid: false,
            any_conflict: false,
            poses: vec![(Vector2::zeros(), 1.0, 0.0); n_samples + 1],
            relevant: Vec::with_capacity(max_obstacles),
        }
    }

    /// Whether it must be rebuilt for these inputs.
    #[allow(clippy::too_many_arguments)]
    pub fn stale(
        &self,
        terrain: &Terrain,
        dir: &Twist,
        sigma: f64,
        offsets: &[Vector2<f64>],
    ) -> bool {
        if !self.valid || terrain.revision() != self.revision {
            return true;
        }
        let dd = (dir.vx - self.dir.vx).abs()
            + (dir.vy - self.dir.vy).abs()
            + (dir.omega - self.dir.omega).abs();
        if dd > 1e-9 {
            return true;
        }
        if sigma - self.sigma0 > 0.25 * self.horizon {
            return true;
        }
        offsets
            .iter()
            .zip(&self.offsets)
            .any(|(a, b)| (a - b).norm_squared() > 4e-6)
    }

    /// Rebuilds from the current pose `origin` (odometer `sigma`) along unit direction `dir`,
    /// the feet at `offsets`: the path's poses, the obstacles near it, then each leg's samples
    /// classified (level ground, a level top it stands on, or a conflict) and merged into
    /// stretches.
    #[allow(clippy::too_many_arguments)]
    pub fn build(
        &mut self,
        model: &PlannerModel,
        settings: &PlannerSettings,
        terrain: &Terrain,
        origin: Pose2,
        dir: Twist,
        sigma: f64,
        offsets: &[Vector2<f64>],
    ) {
        self.origin = origin;
        self.dir = dir;
        self.sigma0 = sigma;
        self.revision = terrain.revision();
        self.offsets.copy_from_slice(offsets);
        self.valid = true;
        self.any_conflict = false;
        let rf = wheel_footprint_radius(model.wheel_radius, model.wheel_width);
        let reach = rf + settings.horizontal_margin;

        // Foot rate per leg: |v_i| at unit twist, and the τ step giving `preview_step` of foot travel.
        let mut max_rate: f64 = 1e-6;
        for (leg, l) in self.legs.iter_mut().zip(offsets) {
            let v = Vector2::new(dir.vx - dir.omega * l.y, dir.vy + dir.omega * l.x);
            leg.foot_rate = v.norm();
            max_rate = max_rate.max(leg.foot_rate);
        }
        let n_samples = self.poses.len() - 1;
        let dtau = settings.preview_step / max_rate;
        self.horizon = dtau * (n_samples - 1) as f64;
        self.dtau = dtau;

        let (lo, hi) = self.sample_poses(origin, dir, dtau);
        // Obstacles that can matter at all: near the swept region of any foot.
        let lmax = offsets.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let pad = lmax + reach + settings.preview_step;
        self.select_relevant(model, terrain, lo, hi, pad);

        let ground = terrain.ground_height();
        let prisms = terrain.prisms();
        for (leg, &l) in self.legs.iter_mut().zip(offsets) {
            let trace = LegTrace {
                poses: &self.poses[..n_samples],
                relevant: &self.relevant,
                prisms,
                ground,
                offset: l,
                reach: reach + 0.5 * leg.foot_rate * dtau,
                dtau,
            };
            trace.run(leg);
            widen_conflicts(leg, dtau);
            demote_short_tops(leg, settings.step_on_min_length);
            if leg.as_slice().iter().any(|s| s.is_conflict()) {
                self.any_conflict = true;
            }
        }
    }

    /// The path's poses at every sample (by rotation recurrences, no trigonometry per sample),
    /// and the corners of their bounding box.
    fn sample_poses(
        &mut self,
        origin: Pose2,
        dir: Twist,
        dtau: f64,
    ) -> (Vector2<f64>, Vector2<f64>) {
        let dth = dir.omega * dtau;
        let step = Pose2::default().moved(&dir, dtau);
        let (sd, cd) = dth.sin_cos();
        let (mut s, mut c) = origin.theta.sin_cos();
        let mut p = origin.p;
        let (mut lo, mut hi) = (p, p);
        for slot in self.poses.iter_mut() {
            *slot = (p, c, s);
            lo = lo.inf(&p);
            hi = hi.sup(&p);
            p += Vector2::new(c * step.p.x - s * step.p.y, s * step.p.x + c * step.p.y);
            let (c2, s2) = (c * cd - s * sd, s * cd + c * sd);
            c = c2;
            s = s2;
        }
        (lo, hi)
    }

    /// The obstacles (prism indices) a foot may meet: above the ground, not floating out of
    /// reach, and within `pad` of the path's bounding box `lo`..`hi`.
    fn select_relevant(
        &mut self,
        model: &PlannerModel,
        terrain: &Terrain,
        lo: Vector2<f64>,
        hi: Vector2<f64>,
        pad: f64,
    ) {
        let ground = terrain.ground_height();
        self.relevant.clear();
        for (j, pr) in terrain.prisms().iter().enumerate() {
            if pr.top <= ground + FLAT_TOLERANCE || pr.bottom > ground + model.max_lift_height * 4.0
            {
                continue;
            }
            let r = pr.half_extents.norm() + pad;
            if pr.centre.x + r < lo.x
                || pr.centre.x - r > hi.x
                || pr.centre.y + r < lo.y
                || pr.centre.y - r > hi.y
            {
                continue;
            }
            if self.relevant.len() < self.relevant.capacity() {
                self.relevant.push(j);
            }
        }
    }
}

/// One leg's walk along the sampled path: what it needs to classify its samples.
struct LegTrace<'a> {
    /// The path's poses (position, cos, sin of the heading) at the samples.
    poses: &'a [(Vector2<f64>, f64, f64)],
    /// The obstacles near the path.
    relevant: &'a [usize],
    prisms: &'a [Prism],
    ground: f64,
    /// The foot's offset from the virtual centre (heading frame).
    offset: Vector2<f64>,
    /// Footprint radius with the margin and half a sample's travel (a sample stands for its
    /// step).
    reach: f64,
    dtau: f64,
}

/// One sample's class, with what the walk needs to skip ahead.
struct Sample {
    kind: StretchKind,
    /// Whether no obstacle is within reach (level ground).
    clear: bool,
    /// The least distance to an obstacle beyond the reach (m).
    slack: f64,
}

impl LegTrace<'_> {
    /// Classifies the samples into `leg`'s stretches. Samples stand for
    /// [τ − dτ/2, τ + dτ/2]; conflicts grow by half a step on each side (conservative), levels
    /// shrink accordingly. Far from every obstacle the signed distance is 1-Lipschitz in foot
    /// travel, so the next ⌊slack / step⌋ − 1 samples are ground too and are not tested.
    fn run(&self, leg: &mut LegPath) {
        let n_samples = self.poses.len();
        let dtau = self.dtau;
        leg.len = 0;
        let mut cur: Option<Stretch> = None;
        let foot_step = leg.foot_rate * dtau;
        let l = self.offset;
        let mut k = 0;
        while k < n_samples {
            let (p, c, s) = self.poses[k];
            let q = p + Vector2::new(c * l.x - s * l.y, s * l.x + c * l.y);
            let tau = k as f64 * dtau;
            let sample = self.classify(&q);
            if !extend(leg, &mut cur, sample.kind, tau) {
                break;
            }
            k += if sample.clear && foot_step > 0.0 && sample.slack.is_finite() {
                ((sample.slack / foot_step).floor() as usize).max(1)
            } else if self.relevant.is_empty() {
                n_samples
            } else {
                1
            };
            if let Some(st) = &mut cur {
                st.end = st.end.max(((k.min(n_samples) - 1) as f64) * dtau);
            }
        }
        if let Some(mut st) = cur.take() {
            st.end = f64::INFINITY;
            push(leg, st);
        }
    }

    /// The class of a foot at `q`: level ground, the level top it stands well inside (the
    /// highest), or a conflict with the highest obstacle within reach.
    fn classify(&self, q: &Vector2<f64>) -> Sample {
        let prisms = self.prisms;
        let mut top_max = f64::NEG_INFINITY;
        let mut top_idx = usize::MAX;
        let mut inside: Option<usize> = None;
        let mut slack = f64::INFINITY;
        for &j in self.relevant {
            let pr = &prisms[j];
            let d = pr.signed_distance(q);
            slack = slack.min(d - self.reach);
            if d < self.reach {
                if pr.top > top_max {
                    top_max = pr.top;
                    top_idx = j;
                }
                if pr.level && d <= -self.reach && inside.is_none_or(|b| prisms[b].top < pr.top) {
                    inside = Some(j);
                }
            }
        }
        let kind = if top_idx == usize::MAX {
            StretchKind::Level {
                z: self.ground,
                obstacle: None,
            }
        } else if inside.is_some_and(|j| prisms[j].top >= top_max - FLAT_TOLERANCE) {
            let j = inside.unwrap_or(top_idx);
            StretchKind::Level {
                z: prisms[j].top,
                obstacle: Some(j),
            }
        } else {
            StretchKind::Conflict {
                top: top_max,
                obstacle: top_idx,
            }
        };
        Sample {
            kind,
            clear: top_idx == usize::MAX,
            slack,
        }
    }
}

/// Extends the stretch in progress `cur` by a sample of `kind` at `tau` (a conflict keeps the
/// highest top it meets), or closes it into `leg` and starts a new one. `false` once `leg` has
/// no room for more stretches.
fn extend(leg: &mut LegPath, cur: &mut Option<Stretch>, kind: StretchKind, tau: f64) -> bool {
    match cur {
        Some(st) if same_kind(&st.kind, &kind) => {
            if let StretchKind::Conflict { top, obstacle } = &mut st.kind {
                if let StretchKind::Conflict {
                    top: t2,
                    obstacle: o2,
                } = kind
                {
                    if t2 > *top {
                        *top = t2;
                        *obstacle = o2;
                    }
                }
            }
            st.end = tau;
        }
        _ => {
            if let Some(st) = cur.take() {
                if !push(leg, st) {
                    return false;
                }
            }
            *cur = Some(Stretch {
                kind,
                start: tau,
                end: tau,
            });
        }
    }
    true
}

fn same_kind(a: &StretchKind, b: &StretchKind) -> bool {
    match (a, b) {
        (StretchKind::Level { z: z1, .. }, StretchKind::Level { z: z2, .. }) => {
            (z1 - z2).abs() < FLAT_TOLERANCE
        }
        (StretchKind::Conflict { .. }, StretchKind::Conflict { .. }) => true,
        _ => false,
    }
}

fn push(leg: &mut LegPath, st: Stretch) -> bool {
    if leg.len >= MAX_STRETCHES {
        return false;
    }
    leg.stretches[leg.len] = st;
    leg.len += 1;
    true
}

/// Makes the stretches contiguous: conflicts extend by a full sample step on each side.
fn widen_conflicts(leg: &mut LegPath, dtau: f64) {
    let n = leg.len;
    for k in 0..n {
        if leg.stretches[k].is_conflict() {
            leg.stretches[k].start -= dtau;
            leg.stretches[k].end += dtau;
        }
    }
    for k in 1..n {
        // Boundaries between neighbours: a conflict's edge wins.
        let prev_conf = leg.stretches[k - 1].is_conflict();
        let cur_conf = leg.stretches[k].is_conflict();
        if prev_conf && !cur_conf {
            leg.stretches[k].start = leg.stretches[k - 1].end;
        } else if cur_conf && !prev_conf {
            leg.stretches[k - 1].end = leg.stretches[k].start;
        } else {
            let m = 0.5 * (leg.stretches[k - 1].end + leg.stretches[k].start);
            leg.stretches[k - 1].end = m;
            leg.stretches[k].start = m;
        }
    }
    if n > 0 {
        leg.stretches[0].start = leg.stretches[0].start.min(0.0);
        if leg.stretches[n - 1].is_conflict() {
            // A conflict at the end of the preview: unknown beyond, keep it open.
            leg.stretches[n - 1].end = f64::INFINITY;
        }
    }
}

/// Obstacle tops too short to stand on become conflicts (stepped over), then neighbours merge.
fn demote_short_tops(leg: &mut LegPath, min_len: f64) {
    let rate = leg.foot_rate.max(1e-9);
    for k in 0..leg.len {
        let st = leg.stretches[k];
        if let StretchKind::Level {
            z,
            obstacle: Some(j),
        } = st.kind
        {
            // Open at either end of the preview (the foot may stand on it now): its length is unknown.
            let open = st.end.is_infinite() || k == 0;
            if !open && (st.end - st.start) * rate < min_len {
                leg.stretches[k].kind = StretchKind::Conflict {
                    top: z,
                    obstacle: j,
                };
            }
        }
    }
    // Merge neighbours of the same kind.
    let mut w = 0;
    for k in 0..leg.len {
        let st = leg.stretches[k];
        if w > 0 && same_kind(&leg.stretches[w - 1].kind, &st.kind) {
            let prev = &mut leg.stretches[w - 1];
            prev.end = st.end;
            if let (
                StretchKind::Conflict { top, obstacle },
                StretchKind::Conflict {
                    top: t2,
                    obstacle: o2,
                },
            ) = (&mut prev.kind, st.kind)
            {
                if t2 > *top {
                    *top = t2;
                    *obstacle = o2;
                }
            }
        } else {
            leg.stretches[w] = st;
            w += 1;
        }
    }
    leg.len = w;
}
