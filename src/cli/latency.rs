//! `hylo latency [--mode drive|walk|crossing|bound] [--ticks N] [--rate HZ] [--stages] [--json]`
//! (issue 6): the controller's tick time on this machine.
//!
//! Runs the controller on Pholus with the generated kinematics open loop (see
//! [`crate::open_loop`]: the measured state is the commanded one; driving straight and turning,
//! walking at 0.1 m/s, crossing one thin plane after another, or one plane across both sides
//! after another, a pair of legs at a time) for `--ticks` ticks (default
//! 100,000) per mode, every mode unless `--mode` names one, at `--rate` Hz (default 200; 1 kHz
//! works), and prints the median, 99th percentile and maximum of the time of
//! `Controller::tick` per mode and over all modes. Every tick counts, the first (which starts the
//! layers from the measured state) included. `--stages` times each tick stage by stage instead
//! (through `Controller::tick_observed`, which adds a few clock reads per tick) and adds each
//! stage's median. `--json` prints one JSON document instead of the table: `rate`, `ticks` (per
//! mode), and `modes`, a list of {`mode`, `ticks`, `faults`, `median_us`, `p99_us`, `max_us`,
//! `mean_us`, and with `--stages` `stages_median_us` {stage name: µs}}, the last entry `all`.
//!
//! Exit status 0; 2 if the controller refuses the settings (e.g. a rate out of range).

use std::fmt::Write as _;
use std::time::Duration;

use hylo_locomotion::controller::TickStage;
use serde_json::{json, Value};

use crate::open_loop::{OpenLoop, OpenLoopMode, StageTimes};

/// Arguments of `hylo latency`.
#[derive(Debug, clap::Args)]
pub struct LatencyArgs {
    /// One mode only (default: drive, walk, crossing and bound in turn).
    #[arg(long, value_enum)]
    pub mode: Option<OpenLoopMode>,
    /// Ticks per mode.
    #[arg(long, default_value_t = 100_000)]
    pub ticks: usize,
    /// Control rate (Hz).
    #[arg(long, default_value_t = 200.0)]
    pub rate: f64,
    /// Also time each stage of the tick (planner, kinematics, MPC, IK build, IK solve, ...).
    #[arg(long)]
    pub stages: bool,
    /// Print one JSON document instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Runs `hylo latency`; returns the exit status.
pub fn run(args: &LatencyArgs) -> i32 {
    match latency(args) {
        Ok(text) => {
            print!("{text}");
            0
        }
        Err(message) => {
            eprintln!("hylo latency: {message}");
            2
        }
    }
}

/// Tick-time statistics of one mode (µs).
struct Stats {
    name: &'static str,
    ticks: usize,
    faults: u64,
    median: f64,
    p99: f64,
    max: f64,
    mean: f64,
    stages: Option<[f64; 7]>,
}

/// The `q`-quantile (nearest rank) of sorted samples.
fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let rank = (q * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

fn stats(name: &'static str, mut us: Vec<f64>, faults: u64, stages: Option<[f64; 7]>) -> Stats {
    us.sort_by(f64::total_cmp);
    Stats {
        name,
        ticks: us.len(),
        faults,
        median: quantile(&us, 0.5),
        p99: quantile(&us, 0.99),
        max: us.last().copied().unwrap_or(f64::NAN),
        mean: us.iter().sum::<f64>() / us.len().max(1) as f64,
        stages,
    }
}

fn micros(d: Duration) -> f64 {
    d.as_secs_f64() * 1e6
}

/// One mode's run: tick times (µs), faults, stage medians (µs, with `--stages`).
type ModeRun = (Vec<f64>, u64, Option<[f64; 7]>);

/// Runs one mode.
fn run_mode(mode: OpenLoopMode, args: &LatencyArgs) -> Result<ModeRun, String> {
    let mut ol = OpenLoop::new(mode, args.rate)?;
    let mut times = Vec::with_capacity(args.ticks);
    if !args.stages {
        for _ in 0..args.ticks {
            times.push(micros(ol.step()));
        }
        return Ok((times, ol.faults(), None));
    }
    let mut per_stage: Vec<Vec<f64>> = (0..7).map(|_| Vec::with_capacity(args.ticks)).collect();
    let mut st: StageTimes = [Duration::ZERO; 7];
    for _ in 0..args.ticks {
        times.push(micros(ol.step_stages(&mut st)));
        for (v, d) in per_stage.iter_mut().zip(&st) {
            v.push(micros(*d));
        }
    }
    let mut medians = [0.0; 7];
    for (m, mut v) in medians.iter_mut().zip(per_stage) {
        v.sort_by(f64::total_cmp);
        *m = quantile(&v, 0.5);
    }
    Ok((times, ol.faults(), Some(medians)))
}

/// The report, or a one-line error.
fn latency(args: &LatencyArgs) -> Result<String, String> {
    if args.ticks == 0 {
        return Err("--ticks must be at least 1".into());
    }
    let modes: Vec<OpenLoopMode> = match args.mode {
        Some(m) => vec![m],
        None => OpenLoopMode::ALL.to_vec(),
    };
    let mut all = Vec::new();
    let mut all_faults = 0;
    let mut rows = Vec::new();
    for &mode in &modes {
        let (times, faults, stages) = run_mode(mode, args)?;
        all.extend_from_slice(&times);
        all_faults += faults;
        rows.push(stats(mode.name(), times, faults, stages));
    }
    if modes.len() > 1 {
        rows.push(stats("all", all, all_faults, None));
    }
    if args.json {
        let modes: Vec<Value> = rows
            .iter()
            .map(|r| {
                let mut v = json!({
                    "mode": r.name,
                    "ticks": r.ticks,
                    "faults": r.faults,
                    "median_us": r.median,
                    "p99_us": r.p99,
                    "max_us": r.max,
                    "mean_us": r.mean,
                });
                if let Some(s) = r.stages {
                    let m: serde_json::Map<String, Value> = TickStage::ALL
                        .iter()
                        .zip(s)
                        .map(|(st, us)| (st.name().to_string(), json!(us)))
                        .collect();
                    v["stages_median_us"] = Value::Object(m);
                }
                v
            })
            .collect();
        let doc = json!({ "rate": args.rate, "ticks": args.ticks, "modes": modes });
        return Ok(format!("{doc:#}\n"));
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "hylo latency: Pholus (generated kinematics), open loop, {} Hz, {} ticks per mode{}",
        args.rate,
        args.ticks,
        if args.stages { ", timed by stage" } else { "" }
    );
    let _ = writeln!(
        out,
        "{:<10} {:>8} {:>7} {:>11} {:>9} {:>9} {:>9}",
        "mode", "ticks", "faults", "median_us", "p99_us", "max_us", "mean_us"
    );
    for r in &rows {
        let _ = writeln!(
            out,
            "{:<10} {:>8} {:>7} {:>11.2} {:>9.2} {:>9.2} {:>9.2}",
            r.name, r.ticks, r.faults, r.median, r.p99, r.max, r.mean
        );
    }
    if args.stages {
        let _ = writeln!(out, "stage medians (us):");
        let _ = write!(out, "{:<10}", "mode");
        for s in TickStage::ALL {
            let _ = write!(out, " {:>10}", s.name());
        }
        let _ = writeln!(out);
        for r in &rows {
            if let Some(s) = r.stages {
                let _ = write!(out, "{:<10}", r.name);
                for us in s {
                    let _ = write!(out, " {us:>10.2}");
                }
                let _ = writeln!(out);
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::quantile;

    #[test]
    fn nearest_rank_quantiles() {
        let v: Vec<f64> = (1..=100).map(f64::from).collect();
        assert_eq!(quantile(&v, 0.5), 50.0);
        assert_eq!(quantile(&v, 0.99), 99.0);
        assert_eq!(quantile(&v, 1.0), 100.0);
        assert_eq!(quantile(&[3.0], 0.99), 3.0);
    }
}
