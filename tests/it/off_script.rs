//! Off the script, closed loop in MuJoCo as `hylo run` runs it: obstacles the planner refuses, an
//! obstacle perceived late, `stop` in mid-swing, a detected fall, bad `[checks]`, and a fixed set
//! of seeds of the randomized campaign (`hylo campaign`).

use hylo::campaign::{self, Outcome};
use hylo::run::{run_scenario, RunOptions, ScenarioResult};
use hylo::scenario::Scenario;

fn run_text(text: &str, tweak: impl FnOnce(&mut RunOptions)) -> ScenarioResult {
    let s = Scenario::parse(text, "test.toml").expect("parses");
    let mut options = RunOptions::default();
    tweak(&mut options);
    run_scenario(&s, &options).expect("runs")
}

fn report(r: &ScenarioResult) -> String {
    let mut s: String = r
        .checks
        .iter()
        .map(|c| {
            format!(
                "{} {}: {:.4} ({})\n",
                if c.passed { "ok  " } else { "FAIL" },
                c.name,
                c.value,
                c.limit
            )
        })
        .collect();
    let f = &r.figures;
    s += &format!(
        "refusals {:?}, final {:?}, cut short {:?}, first contact {:?}, first fault {:?}",
        f.refusals, f.final_refusal, f.cut_short, f.first_obstacle_contact, f.first_fault
    );
    s
}

/// Stopped before the obstacle, standing on all loaded wheels, upright, with the reason reported,
/// and nothing else failed.
fn assert_refused_safely(r: &ScenarioResult, reason: &str) {
    let f = &r.figures;
    let text = report(r);
    println!("{text}");
    assert!(
        f.final_refusal
            .as_deref()
            .is_some_and(|t| t.contains(reason)),
        "no `{reason}` refusal in force at the end:\n{text}"
    );
    assert!(f.final_speed < 0.02, "still moving:\n{text}");
    for c in &r.checks {
        let progress = c.name.starts_with("final base");
        assert!(c.passed || progress, "{} failed:\n{text}", c.name);
    }
    let (outcome, _, _) = campaign::classify(r);
    assert_eq!(outcome, Outcome::RefusedSafely, "{text}");
}

/// A 40 cm box ahead of the left wheels: too tall to cross. The robot stops before it on all
/// wheels and stays up (before, the contact plan still predicted the lifts, the CoM went back over
/// the hind axle and the robot fell backwards before its stop).
#[test]
fn a_box_too_tall_is_refused_safely() {
    let r = run_text(
        r#"
name = "tall-box"
duration = 20.0
[[terrain.obstacles]]
position = [1.5, 0.25]
size = [0.3, 0.3, 0.4]
[[timeline]]
mode = "hybrid-crossing"
velocity = [0.3, 0.0, 0.0]
duration = 20.0
[checks]
end_x_min = 2.0
"#,
        |_| {},
    );
    assert_refused_safely(&r, "too tall");
}

/// Bricks across the whole width, 8 cm high and 0.9 m long: crossed by the pairs one after the
/// other (paper Fig. 3 c), landing on the bricks and rolling on them (Fig. 4).
#[test]
#[ignore = "open (issue 14): the closed loop falls at 15.6 s, pitching over while a pair steps onto the bricks (the planner alone crosses: footstep::planner::tests)"]
fn bricks_across_both_sides_are_crossed_by_pairs() {
    let r = run_text(
        r#"
name = "bricks-across"
duration = 75.0
[[terrain.obstacles]]
position = [1.8, 0.0]
size = [0.9, 1.2, 0.08]
[[timeline]]
mode = "hybrid-crossing"
velocity = [0.1, 0.0, 0.0]
duration = 71.0
[[timeline]]
mode = "stop"
duration = 4.0
[checks]
end_x_min = 2.9
"#,
        |_| {},
    );
    let text = report(&r);
    println!("{text}");
    assert!(r.passed(), "{text}");
}

/// Bricks across the whole width whose length (0.45 m) puts the front pair's step down where the
/// hind pair's step up is: all four legs would be up at once. Refused safely
/// (`TooManyLegsAtOnce`): stopped before them on all wheels, upright.
#[test]
fn bricks_across_that_would_lift_all_legs_are_refused_safely() {
    let r = run_text(
        r#"
name = "bricks-across-short"
duration = 30.0
[[terrain.obstacles]]
position = [1.6, 0.0]
size = [0.45, 1.2, 0.08]
[[timeline]]
mode = "hybrid-crossing"
velocity = [0.2, 0.0, 0.0]
duration = 30.0
[checks]
end_x_min = 2.5
"#,
        |_| {},
    );
    assert_refused_safely(&r, "too many legs");
}

/// A 5 cm plane across both sides, yawed by 0.1 rad (4 cm of skew between the front legs):
/// crossing it leaves a line support outside its envelope. Refused safely
/// (`LineSupportEnvelope`): stopped before it on all wheels, upright. (The front pair lifted
/// and the robot fell forward at 12.5 s.)
#[test]
fn a_skewed_plane_across_is_refused_safely() {
    let r = run_text(
        r#"
name = "skewed-plane-across"
duration = 30.0
[[terrain.obstacles]]
position = [1.5, 0.0]
size = [0.05, 1.2, 0.05]
yaw = 0.1
[[timeline]]
mode = "hybrid-crossing"
velocity = [0.1, 0.0, 0.0]
duration = 30.0
[checks]
end_x_min = 2.0
"#,
        |_| {},
    );
    assert_refused_safely(&r, "line support");
}

/// A thin plane first perceived about 0.3 m ahead of the front wheel at 0.5 m/s (sensing range
/// 0.55 m from the base): no wheel touches its side, no fall; the robot crosses. (It fell at
/// 5.3 s before the lift notice, `PlannerSettings::lift_notice`: the leg lifted 0.2 s after the
/// obstacle entered the plan, before the MPC had moved the CoM over the other three wheels.)
#[test]
fn a_late_obstacle_is_crossed_without_touching_its_side() {
    let r = run_text(
        r#"
name = "late"
duration = 16.0
sensing_range = 0.55
[[terrain.obstacles]]
position = [2.5, 0.25]
size = [0.03, 0.30, 0.10]
[[timeline]]
mode = "hybrid-crossing"
velocity = [0.5, 0.0, 0.0]
duration = 12.0
[[timeline]]
mode = "stop"
duration = 4.0
[checks]
end_x_min = 3.0
"#,
        |_| {},
    );
    let text = report(&r);
    println!("{text}");
    assert!(r.passed(), "{text}");
}

/// `stop` while the left front leg is in the air over the thin plane: the leg lands (after
/// finishing its crossing), then the robot stands on all four wheels. Before, the wheel stayed
/// 17 cm up for good.
#[test]
fn stop_mid_swing_lands_the_leg() {
    let r = run_text(
        r#"
name = "stop-mid-swing"
duration = 20.0
[[terrain.obstacles]]
position = [1.5, 0.25]
size = [0.03, 0.30, 0.10]
[[timeline]]
mode = "hybrid-crossing"
velocity = [0.1, 0.0, 0.0]
duration = 11.5
[[timeline]]
mode = "stop"
duration = 8.5
"#,
        |_| {},
    );
    let text = report(&r);
    println!("{text}");
    let stopped_with_lf_up = r
        .samples
        .iter()
        .find(|s| s.time >= 11.5)
        .is_some_and(|s| !s.support[0]);
    assert!(stopped_with_lf_up, "LF was not in the air at the stop");
    assert!(r.passed(), "{text}");
}

/// The fall detection reaches `hylo run`: with a threshold below the bound's normal pitch (1.8°)
/// the controller reports a fall, latches the safe command, and the run says it was cut short,
/// when and why (a real fall is the same fault; its thresholds are unit-tested).
#[test]
fn a_detected_fall_cuts_the_run_short_and_says_so() {
    let s = Scenario::shipped("bound")
        .expect("shipped")
        .expect("parses");
    let mut options = RunOptions::default();
    options.controller.fall.max_tilt = 0.5f64.to_radians();
    options.controller.fall.rate_min_tilt = 0.2f64.to_radians();
    let r = run_scenario(&s, &options).expect("runs");
    let f = &r.figures;
    println!("{}", report(&r));
    let cut = f.cut_short.as_deref().expect("cut short");
    assert!(cut.contains("fall detected"), "{cut}");
    assert!(r.samples.last().expect("samples").time < s.duration() - 1.0);
    assert!(f.first_fault.as_deref().is_some_and(|t| t.contains("fall")));
    assert!(!r.passed());
    let check = r
        .checks
        .iter()
        .find(|c| c.name == "run cut short by a fall")
        .expect("the check");
    assert!(!check.passed);
}

/// A bad `[checks]` value is an error naming the file, its line and the field, when the scenario
/// is read (before, it surfaced only when that scenario started, without a line).
#[test]
fn bad_checks_are_reported_with_their_line_when_read() {
    let text = "name = \"x\"\nduration = 5.0\n[[timeline]]\nmode = \"drive\"\nduration = 1.0\n[checks]\nend_x_min = 1.0\ncom_rms_max = -0.1\n";
    let e = Scenario::parse(text, "bad.toml").unwrap_err().to_string();
    assert!(e.starts_with("bad.toml:8:"), "{e}");
    assert!(e.contains("checks.com_rms_max"), "{e}");
    let text = "name = \"x\"\nduration = 5.0\n[[timeline]]\nmode = \"drive\"\nduration = 1.0\n[checks]\nmax_tilt = 5.0\n";
    let e = Scenario::parse(text, "bad.toml").unwrap_err().to_string();
    assert!(
        e.starts_with("bad.toml:7:") && e.contains("max_tilt"),
        "{e}"
    );
}

/// `hylo run walk bad.toml` reads every file before running any: the bad one stops it at once,
/// with exit status 2, before `walk` has run.
#[test]
fn hylo_run_validates_every_file_before_running_any() {
    let dir = std::env::temp_dir().join(format!("hylo-off-script-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "name = \"x\"\nduration = 5.0\n[[timeline]]\nmode = \"drive\"\nduration = 1.0\n[checks]\nhub_rms_max = \"big\"\n",
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hylo"))
        .args(["run", "walk"])
        .arg(&bad)
        .arg("--out")
        .arg(dir.join("results"))
        .output()
        .expect("hylo runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("bad.toml:7"), "{err}");
    assert!(!err.contains("running walk"), "walk ran first: {err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Seeds 1-12 that must cross or be refused safely: all that do today. A ratchet, not the
/// issue's target (every seed): raise the list as the campaign improves, never lower it.
const CAMPAIGN_SEEDS_THAT_PASS: [u64; 12] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12];

/// The CI's fixed set of the campaign's seeds (1-12): those of [`CAMPAIGN_SEEDS_THAT_PASS`], all
/// of them today, cross or are refused safely (a refusal with a fall counts as a fall). Seed 2
/// stood still on a turning path, its legs waiting for each other (now refused); seed 6 fell
/// (now crossed); seeds 3 and 7 fell with a pair in the air (now refused: a line support outside
/// its envelope) (docs/campaign.md).
#[test]
fn campaign_seeds_cross_or_refuse_safely() {
    let seeds: Vec<u64> = (1..=12).collect();
    let options = campaign::CampaignOptions {
        run: RunOptions::default(),
        threads: 0,
    };
    let model = hylo::open_loop::pholus_planner_model(&options.run.controller).unwrap();
    let c = campaign::run_campaign(&seeds, &options, &model, |_, _| {}).expect("runs");
    for r in &c.runs {
        println!(
            "seed {}: {:?} {:?} {}",
            r.seed, r.outcome, r.class, r.detail
        );
    }
    let regressed: Vec<_> = c
        .runs
        .iter()
        .filter(|r| CAMPAIGN_SEEDS_THAT_PASS.contains(&r.seed) && r.outcome == Outcome::Failed)
        .map(|r| (r.seed, r.class, r.detail.clone()))
        .collect();
    assert!(
        regressed.is_empty(),
        "seeds that passed now fail: {regressed:?}"
    );
    let newly: Vec<u64> = c
        .runs
        .iter()
        .filter(|r| !CAMPAIGN_SEEDS_THAT_PASS.contains(&r.seed) && r.outcome != Outcome::Failed)
        .map(|r| r.seed)
        .collect();
    if !newly.is_empty() {
        println!("seeds {newly:?} now pass too: add them to CAMPAIGN_SEEDS_THAT_PASS");
    }
}
