//! `hylo run [SCENARIO ...] [--out DIR]`: the paper's scenarios closed loop in MuJoCo (issue 7).

use clap::Args;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

/// Arguments of `hylo run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Scenarios: shipped names (`thin-plane`, `long-bricks`, `moonwalk`, `bound`, `drive`, `walk`)
    /// or TOML files. None: every shipped scenario.
    pub scenarios: Vec<String>,
    /// Folder for the results (one sub-folder per scenario).
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Controller settings (TOML; fields of `ControllerSettings`, documented defaults otherwise).
    #[arg(long)]
    pub settings: Option<PathBuf>,
    /// Feed the controller the simulator's ground truth instead of the state estimator.
    #[arg(long)]
    pub ground_truth: bool,
    /// Standard deviation of the perceived obstacle positions (m).
    #[arg(long, default_value_t = 0.0)]
    pub perception_noise: f64,
    /// Time constant of the perception's obstacle tracker (s; 0: the raw detections). With
    /// `--perception-noise`, 0.25 is a good value.
    #[arg(long, default_value_t = 0.0)]
    pub perception_smoothing: f64,
    /// Sensing range of the perception (m); default the scenario's `sensing_range`, else 2.5.
    #[arg(long)]
    pub sensing_range: Option<f64>,
    /// The robot (default Pholus, or a scenario's `robot`).
    #[command(flatten)]
    pub robot: super::RobotArgs,
    /// Disturbances over the scenarios' own: a TOML file with a `[disturbances]` table, as in a
    /// scenario file (pushes, model errors, delay, dropped ticks, sensing; docs/reliability.md).
    #[arg(long, value_name = "FILE.toml")]
    pub disturbances: Option<PathBuf>,
    /// No plots (CSV and summary only).
    #[arg(long)]
    pub no_plots: bool,
    /// Also write `replay.rrd` per scenario: a 3D replay of the run (the robot's bodies measured
    /// and commanded, obstacles, CoM, hub and ZMP paths, support polygons, contact states and the
    /// gait graph) for the Rerun viewer (`pip install rerun-sdk==0.36.3`, then `rerun FILE`;
    /// docs/replay.md). Needs the `rerun` cargo feature.
    #[arg(long)]
    pub rerun: bool,
    /// Frames per second of simulated time of the replay's 3D entities (the time series have every
    /// control tick).
    #[arg(long, default_value_t = 25.0, requires = "rerun")]
    pub rerun_rate: f64,
}

/// Runs `hylo run`; returns the exit status (1 when a check fails, 2 on an error).
pub fn run(args: &RunArgs) -> i32 {
    match run_inner(args) {
        Ok(true) => 0,
        Ok(false) => 1,
        Err(e) => {
            eprintln!("hylo run: {e}");
            2
        }
    }
}

fn progress(name: &str, fraction: f64) {
    let mut err = std::io::stderr();
    if err.is_terminal() {
        let width = 30;
        let done = (fraction * width as f64).round() as usize;
        let _ = write!(
            err,
            "\r  {name:<14} [{}{}] {:>3.0} %",
            "#".repeat(done),
            "-".repeat(width - done.min(width)),
            100.0 * fraction
        );
        if fraction >= 1.0 {
            let _ = writeln!(err);
        }
        let _ = err.flush();
    }
}

fn run_inner(args: &RunArgs) -> Result<bool, String> {
    use crate::run::{self, RunOptions};
    use crate::scenario::{Scenario, SHIPPED};
    let names: Vec<String> = if args.scenarios.is_empty() {
        SHIPPED.iter().map(|(n, _)| (*n).to_owned()).collect()
    } else {
        args.scenarios.clone()
    };
    let scenarios = names
        .iter()
        .map(|n| Scenario::resolve(n).map_err(|e| e.to_string()))
        .collect::<Result<Vec<_>, _>>()?;
    let mut options = RunOptions::default();
    if let Some(path) = &args.settings {
        options.controller = run::load_controller_settings(path).map_err(|e| e.to_string())?;
    }
    if args.ground_truth {
        options.closed_loop.state_source = hylo_sim::StateSource::GroundTruth;
    }
    options.closed_loop.perception.position_noise = args.perception_noise;
    options.closed_loop.perception.smoothing = args.perception_smoothing;
    options.sensing_range = args.sensing_range;
    if let Some(path) = &args.disturbances {
        options.disturbances =
            Some(crate::scenario::disturbances::load(path).map_err(|e| e.to_string())?);
    }
    options.robot = args.robot.choice()?;
    options.progress = Some(progress);
    if args.rerun {
        if !cfg!(feature = "rerun") {
            return Err("--rerun needs the `rerun` feature: cargo run --release --features rerun -- run --rerun".into());
        }
        if !(args.rerun_rate.is_finite() && args.rerun_rate > 0.0) {
            return Err(format!(
                "--rerun-rate {}: must be a positive rate (Hz)",
                args.rerun_rate
            ));
        }
        options.replay = Some(crate::run::ReplaySettings {
            rate: args.rerun_rate,
        });
    }
    let mut rows = Vec::new();
    let mut all_passed = true;
    for s in &scenarios {
        eprintln!("running {} ({} s simulated)", s.name, s.duration());
        let result = run::run_scenario(s, &options).map_err(|e| e.to_string())?;
        let dir = args.out.join(&s.name);
        run::output::write_all(&result, &dir, !args.no_plots)?;
        for c in result.checks.iter().filter(|c| !c.passed) {
            eprintln!("  FAILED {}: {:.4} (limit {})", c.name, c.value, c.limit);
        }
        all_passed &= result.passed();
        rows.push(result);
    }
    println!(
        "\n{:<14} {:>6} {:>10} {:>10} {:>10} {:>8} {:>9} {:>8} {:>7}  checks",
        "scenario", "sim s", "CoM rms", "hub rms", "CoM(IK)", "tilt", "est drift", "slip", "RTF"
    );
    for r in &rows {
        let f = &r.figures;
        let failed = r.checks.iter().filter(|c| !c.passed).count();
        println!(
            "{:<14} {:>6.1} {:>8.1}mm {:>8.1}mm {:>8.1}mm {:>6.2}° {:>7.1}mm {:>5.3}m/s {:>6.1}x  {}",
            r.scenario.name,
            f.sim_time,
            1e3 * f.com.measured_vs_planned,
            1e3 * f.hubs.measured_vs_planned,
            1e3 * f.com.ik_vs_planned,
            f.max_tilt_deg,
            1e3 * f.estimator_drift_max,
            f.slip.longitudinal_rms.max(f.slip.lateral_rms),
            f.real_time_factor,
            if failed == 0 {
                format!("all {} passed", r.checks.len())
            } else {
                format!("{failed} of {} FAILED", r.checks.len())
            }
        );
    }
    println!("\nresults in {}", args.out.display());
    Ok(all_passed)
}
