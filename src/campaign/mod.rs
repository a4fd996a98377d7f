//! The randomized scenario campaign (`hylo campaign`): scenarios nobody tuned for, drawn from the
//! documented distributions of [`generator`], each run closed loop as `hylo run` runs it, in
//! parallel (one simulation per core), and classified by [`Outcome`].
//!
//! - **crossed**: every check of `hylo run` passes (past the obstacles, or in place for the
//!   moonwalk);
//! - **refused safely**: the robot did not get past, but stopped before an obstacle with a typed
//!   reason in force ([`ObstacleIssue`](hylo_locomotion::footstep::ObstacleIssue)), standing on
//!   all its wheels, and nothing else failed (no fall, no contact but a wheel on a top face, no
//!   fault, tracking within its limits);
//! - **failed**, with the first [`FailureClass`] that applies.
//!
//! `campaign.json` holds one [`RunRecord`] per seed; `--shard K/N` runs the seeds whose index in
//! the range is K modulo N, and [`merge`] joins the shards' files.

pub mod generator;

use crate::run::{run_scenario, Figures, RunOptions, ScenarioResult};
use generator::{generate, Generated, RobotFacts};
use hylo_locomotion::footstep::PlannerModel;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// How a seed's run ended.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Outcome {
    /// Every check passed.
    #[serde(rename = "crossed")]
    Crossed,
    /// Stopped before an obstacle, standing, with a typed reason.
    #[serde(rename = "refused safely")]
    RefusedSafely,
    /// Anything else.
    #[serde(rename = "failed")]
    Failed,
}

/// Why a run failed, in the order the classes are tested.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FailureClass {
    /// The robot fell (the controller's fall detection, a tilt or pelvis height past the checks).
    Fall,
    /// The robot touched an obstacle other than with a wheel on its top face.
    ObstacleContact,
    /// A controller tick faulted.
    Fault,
    /// A leg was left in the air, or a wheel carries no load, at the end.
    StuckLeg,
    /// The measured CoM or hubs strayed over the tracking limit from the plan.
    Tracking,
    /// Stopped short of the obstacles without a refusal (or still on its way at the end).
    Stalled,
    /// The set-up was refused (a generator or front-end bug).
    SetupError,
}

/// One seed's result, as `campaign.json` lists it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunRecord {
    /// The seed.
    pub seed: u64,
    /// The outcome.
    pub outcome: Outcome,
    /// The failure's class, for a failure.
    pub class: Option<FailureClass>,
    /// What failed, in words (the failed checks, the first fault or contact).
    pub detail: String,
    /// The scenario file that re-runs it (`hylo run FILE`), relative to the campaign folder.
    pub scenario_file: String,
    /// The commanded speed (m/s).
    pub commanded_speed: f64,
    /// Path length from the start to beyond the last obstacle (m).
    pub path_length: f64,
    /// The figures of `summary.json` (empty for a set-up error).
    pub figures: serde_json::Value,
}

/// A campaign's file.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Campaign {
    /// One record per seed, by seed.
    pub runs: Vec<RunRecord>,
    /// Runs per outcome.
    pub outcomes: BTreeMap<String, usize>,
    /// Failures per class.
    pub failures: BTreeMap<String, usize>,
}

impl Campaign {
    /// Builds the campaign of `runs` (sorted by seed) with its counts.
    pub fn of(mut runs: Vec<RunRecord>) -> Self {
        runs.sort_by_key(|r| r.seed);
        let mut outcomes = BTreeMap::new();
        let mut failures = BTreeMap::new();
        for r in &runs {
            *outcomes
                .entry(outcome_name(r.outcome).to_owned())
                .or_insert(0) += 1;
            if let Some(c) = r.class {
                *failures.entry(class_name(c).to_owned()).or_insert(0) += 1;
            }
        }
        Self {
            runs,
            outcomes,
            failures,
        }
    }

    /// Share of the runs crossed or refused safely (0 for no runs).
    pub fn success_rate(&self) -> f64 {
        if self.runs.is_empty() {
            return 0.0;
        }
        let ok = self
            .runs
            .iter()
            .filter(|r| r.outcome != Outcome::Failed)
            .count();
        ok as f64 / self.runs.len() as f64
    }
}

/// The name of an outcome as `campaign.json` spells it.
pub fn outcome_name(o: Outcome) -> &'static str {
    match o {
        Outcome::Crossed => "crossed",
        Outcome::RefusedSafely => "refused safely",
        Outcome::Failed => "failed",
    }
}

/// The name of a failure class as `campaign.json` spells it.
pub fn class_name(c: FailureClass) -> &'static str {
    match c {
        FailureClass::Fall => "fall",
        FailureClass::ObstacleContact => "obstacle-contact",
        FailureClass::Fault => "fault",
        FailureClass::StuckLeg => "stuck-leg",
        FailureClass::Tracking => "tracking",
        FailureClass::Stalled => "stalled",
        FailureClass::SetupError => "setup-error",
    }
}

/// A deterministic share of a seed range: the seeds whose index in the range is `index` modulo
/// `count` (`--shard index/count`, index from 0).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Shard {
    /// This shard, `0..count`.
    pub index: u64,
    /// How many shards.
    pub count: u64,
}

impl Shard {
    /// The whole range.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `K/N` (0 ≤ K < N).
    ///
    /// # Errors
    /// A message naming what is wrong.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| format!("shard `{text}`: expected K/N"))?;
        let index: u64 = k
            .trim()
            .parse()
            .map_err(|_| format!("shard `{text}`: K is not a number"))?;
        let count: u64 = n
            .trim()
            .parse()
            .map_err(|_| format!("shard `{text}`: N is not a number"))?;
        if count == 0 || index >= count {
            return Err(format!("shard `{text}`: need 0 <= K < N"));
        }
        Ok(Self { index, count })
    }

    /// The seeds of `first..first + n` in this shard.
    pub fn seeds(self, first: u64, n: u64) -> Vec<u64> {
        (0..n)
            .filter(|k| k % self.count == self.index)
            .map(|k| first + k)
            .collect()
    }
}

/// Classifies a finished run.
pub fn classify(result: &ScenarioResult) -> (Outcome, Option<FailureClass>, String) {
    let f = &result.figures;
    let failed: Vec<&str> = result
        .checks
        .iter()
        .filter(|c| !c.passed)
        .map(|c| c.name.as_str())
        .collect();
    if failed.is_empty() {
        return (Outcome::Crossed, None, String::new());
    }
    let is = |prefix: &str| failed.iter().any(|n| n.starts_with(prefix));
    let detail = failed.join("; ");
    let class = if f.cut_short.is_some() || is("no fall") || is("highest pelvis") {
        Some(FailureClass::Fall)
    } else if f.obstacle_contact_ticks > 0 {
        Some(FailureClass::ObstacleContact)
    } else if f.fault_ticks > 0 {
        Some(FailureClass::Fault)
    } else if is("wheels down") {
        Some(FailureClass::StuckLeg)
    } else if is("CoM measured") || is("hubs measured") {
        Some(FailureClass::Tracking)
    } else {
        None
    };
    if let Some(c) = class {
        let detail = match c {
            FailureClass::Fall => f.cut_short.clone().unwrap_or(detail),
            FailureClass::ObstacleContact => f.first_obstacle_contact.clone().unwrap_or(detail),
            FailureClass::Fault => f.first_fault.clone().unwrap_or(detail),
            _ => detail,
        };
        return (Outcome::Failed, Some(c), detail);
    }
    // Only the progress checks failed: a safe refusal if it stopped for a typed reason.
    match (&f.final_refusal, f.final_speed < 0.02) {
        (Some(reason), true) => (Outcome::RefusedSafely, None, reason.clone()),
        _ => (
            Outcome::Failed,
            Some(FailureClass::Stalled),
            format!(
                "{detail} (final speed {:.3} m/s, no refusal in force)",
                f.final_speed
            ),
        ),
    }
}

/// What a campaign runs with.
#[derive(Clone, Debug)]
pub struct CampaignOptions {
    /// The run options of every seed (controller and closed-loop settings).
    pub run: RunOptions,
    /// Worker threads (0: one per core).
    pub threads: usize,
}

/// Runs one seed: generates its scenario, runs it, classifies the result. Returns the record and
/// the scenario file's text.
pub fn run_seed(
    seed: u64,
    facts: &RobotFacts,
    model: &PlannerModel,
    options: &RunOptions,
) -> (RunRecord, Option<String>) {
    let file = format!("seeds/seed-{seed}.toml");
    let generated: Generated = match generate(seed, facts, model) {
        Ok(g) => g,
        Err(e) => return (setup_failure(seed, &file, e), None),
    };
    match run_scenario(&generated.scenario, options) {
        Ok(result) => {
            let (outcome, class, detail) = classify(&result);
            let record = RunRecord {
                seed,
                outcome,
                class,
                detail,
                scenario_file: file,
                commanded_speed: generated.commanded_speed,
                path_length: generated.path_length,
                figures: figures_json(&result.figures),
            };
            (record, Some(generated.text))
        }
        Err(e) => (
            setup_failure(seed, &file, e.to_string()),
            Some(generated.text),
        ),
    }
}

fn setup_failure(seed: u64, file: &str, detail: String) -> RunRecord {
    RunRecord {
        seed,
        outcome: Outcome::Failed,
        class: Some(FailureClass::SetupError),
        detail,
        scenario_file: file.to_owned(),
        commanded_speed: 0.0,
        path_length: 0.0,
        figures: serde_json::Value::Null,
    }
}

fn figures_json(f: &Figures) -> serde_json::Value {
    serde_json::to_value(f).unwrap_or(serde_json::Value::Null)
}

/// Runs `seeds` in parallel; `each` sees every finished record and its scenario text (in the
/// order they finish, from the worker threads).
///
/// # Errors
/// A message if the worker pool cannot be made.
pub fn run_campaign(
    seeds: &[u64],
    options: &CampaignOptions,
    model: &PlannerModel,
    each: impl Fn(&RunRecord, Option<&str>) + Sync,
) -> Result<Campaign, String> {
    let facts = RobotFacts::of(model);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.threads)
        .build()
        .map_err(|e| e.to_string())?;
    let runs: Vec<RunRecord> = pool.install(|| {
        seeds
            .par_iter()
            .map(|&seed| {
                let mut run = options.run.clone();
                run.progress = None;
                let (record, text) = run_seed(seed, &facts, model, &run);
                each(&record, text.as_deref());
                record
            })
            .collect()
    });
    Ok(Campaign::of(runs))
}

/// Joins the runs of several campaign files (shards of one campaign).
///
/// # Errors
/// A message when a seed appears twice.
pub fn merge(parts: Vec<Campaign>) -> Result<Campaign, String> {
    let mut runs: Vec<RunRecord> = parts.into_iter().flat_map(|c| c.runs).collect();
    runs.sort_by_key(|r| r.seed);
    if let Some(w) = runs.windows(2).find(|w| w[0].seed == w[1].seed) {
        return Err(format!("seed {} appears in two shards", w[0].seed));
    }
    Ok(Campaign::of(runs))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_split_the_range_exactly() {
        let all: Vec<u64> = (0..4)
            .flat_map(|k| Shard { index: k, count: 4 }.seeds(10, 23))
            .collect();
        let mut sorted = all.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (10..33).collect::<Vec<_>>());
        assert_eq!(Shard::ALL.seeds(5, 3), vec![5, 6, 7]);
        assert!(Shard::parse("3/4").is_ok());
        assert!(Shard::parse("4/4").is_err());
        assert!(Shard::parse("x/4").is_err());
        assert!(Shard::parse("1").is_err());
    }

    #[test]
    fn merge_refuses_a_seed_twice() {
        let rec = |seed| setup_failure(seed, "f", String::new());
        let a = Campaign::of(vec![rec(1), rec(3)]);
        let b = Campaign::of(vec![rec(2)]);
        let m = merge(vec![a.clone(), b]).unwrap();
        assert_eq!(m.runs.iter().map(|r| r.seed).collect::<Vec<_>>(), [1, 2, 3]);
        assert_eq!(m.failures.get("setup-error"), Some(&3));
        assert!(merge(vec![a.clone(), a]).is_err());
    }

    #[test]
    fn generated_scenarios_parse_and_are_deterministic() {
        let model = crate::open_loop::pholus_planner_model(&Default::default()).unwrap();
        let facts = RobotFacts::of(&model);
        for seed in 0..40 {
            let a = generate(seed, &facts, &model).unwrap();
            let b = generate(seed, &facts, &model).unwrap();
            assert_eq!(a.text, b.text, "seed {seed}");
            assert!(a.scenario.duration() <= 90.0 + 1e-9);
        }
    }
}
