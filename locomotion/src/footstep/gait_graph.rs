//! The extended gait graph of paper Fig. 2: per leg, its support and swing intervals over time and
//! its forward velocity. Recorded from planner outputs; an offline tool (recording allocates), not
//! part of the tick.

use super::model::PlannerModel;
use super::output::{CrossingPattern, LegPhase, PlannerOutput};

/// One support or swing interval of a leg.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct GaitInterval {
    /// Start (s).
    pub start: f64,
    /// End (s).
    pub end: f64,
    /// Support (dark blue in Fig. 2) or swing (light blue).
    pub phase: LegPhase,
    /// For a support interval: whether the foot stands on an obstacle's top (Fig. 4).
    pub on_obstacle: bool,
}

/// One recorded instant.
#[derive(Clone, Debug, PartialEq)]
pub struct GaitSample {
    /// Time (s).
    pub time: f64,
    /// Each leg's forward velocity: its foot velocity along the virtual centre's heading (m/s),
    /// the yellow line of Fig. 2.
    pub forward_velocity: Vec<f64>,
    /// Forward speed of the virtual centre (m/s).
    pub centre_forward_velocity: f64,
    /// Crossing pattern at that instant.
    pub pattern: CrossingPattern,
}

/// An extended gait graph (paper Fig. 2).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GaitGraph {
    leg_names: Vec<String>,
    intervals: Vec<Vec<GaitInterval>>,
    samples: Vec<GaitSample>,
    ground: f64,
}

impl GaitGraph {
    /// An empty graph for legs named `leg_names`, ground at height `ground` (m) (a support above
    /// it by more than 1 cm counts as standing on an obstacle).
    pub fn new(leg_names: &[String], ground: f64) -> Self {
        Self {
            leg_names: leg_names.to_vec(),
            intervals: vec![Vec::new(); leg_names.len()],
            samples: Vec::new(),
            ground,
        }
    }

    /// An empty graph for the model's legs, ground at z = 0.
    pub fn for_model(model: &PlannerModel) -> Self {
        Self::new(&model.leg_names, 0.0)
    }

    /// Appends the state of one tick. Outputs must come in increasing time.
    ///
    /// # Panics
    /// If the output has another number of legs than the graph.
    pub fn record(&mut self, out: &PlannerOutput) {
        assert_eq!(out.feet.len(), self.leg_names.len(), "leg count");
        let t = out.time;
        let (s, c) = out.centre.yaw.sin_cos();
        for (leg, f) in out.feet.iter().enumerate() {
            let on_obstacle = f.phase == LegPhase::Support && f.position.z > self.ground + 0.01;
            let list = &mut self.intervals[leg];
            match list.last_mut() {
                Some(last) if last.phase == f.phase && last.on_obstacle == on_obstacle => {
                    last.end = t;
                }
                Some(last) => {
                    last.end = t;
                    list.push(GaitInterval {
                        start: t,
                        end: t,
                        phase: f.phase,
                        on_obstacle,
                    });
                }
                None => list.push(GaitInterval {
                    start: t,
                    end: t,
                    phase: f.phase,
                    on_obstacle,
                }),
            }
        }
        self.samples.push(GaitSample {
            time: t,
            forward_velocity: out
                .feet
                .iter()
                .map(|f| c * f.velocity.x + s * f.velocity.y)
                .collect(),
            centre_forward_velocity: out.centre.twist.vx,
            pattern: out.status.pattern,
        });
    }

    /// Leg names, one row each.
    pub fn leg_names(&self) -> &[String] {
        &self.leg_names
    }

    /// The intervals of leg `leg`, in time order.
    pub fn intervals(&self, leg: usize) -> &[GaitInterval] {
        &self.intervals[leg]
    }

    /// All samples.
    pub fn samples(&self) -> &[GaitSample] {
        &self.samples
    }

    /// Time span recorded (start, end) (s).
    pub fn span(&self) -> (f64, f64) {
        match (self.samples.first(), self.samples.last()) {
            (Some(a), Some(b)) => (a.time, b.time),
            _ => (0.0, 0.0),
        }
    }

    /// Largest |forward velocity| of any foot (m/s).
    pub fn max_speed(&self) -> f64 {
        self.samples
            .iter()
            .flat_map(|s| s.forward_velocity.iter())
            .fold(0.0, |m: f64, v| m.max(v.abs()))
    }

    /// Number of swings of leg `leg`.
    pub fn swing_count(&self, leg: usize) -> usize {
        self.intervals[leg]
            .iter()
            .filter(|i| i.phase == LegPhase::Swing)
            .count()
    }

    /// The crossing patterns that occurred, each once, in order of first occurrence.
    pub fn patterns(&self) -> Vec<CrossingPattern> {
        let mut out = Vec::new();
        for s in &self.samples {
            if s.pattern != CrossingPattern::None && !out.contains(&s.pattern) {
                out.push(s.pattern);
            }
        }
        out
    }

    /// Whether leg `leg` ever supported on an obstacle's top.
    pub fn stood_on_obstacle(&self, leg: usize) -> bool {
        self.intervals[leg].iter().any(|i| i.on_obstacle)
    }
}
