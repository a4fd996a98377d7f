//! The 3D replay of `hylo run --rerun` (issue 20), read back with Rerun's own decoder: every
//! entity of docs/replay.md is in the recording, with one pose or point per captured frame (one
//! per control tick for the time series), and the pelvis path in the recording is the one in
//! `trace.csv`.

use hylo::run::{output, run_scenario, ReplaySettings, RunOptions, ScenarioResult};
use hylo::scenario::Scenario;
use rerun::external::arrow::array::{Array, AsArray, FixedSizeListArray, ListArray};
use rerun::external::arrow::datatypes::{DurationNanosecondType, Float32Type};
use rerun::external::re_log_encoding::Decoder;
use rerun::external::re_log_types::LogMsg;
use rerun::log::Chunk;
use std::collections::BTreeMap;
use std::path::Path;

/// What the recording holds of one entity.
#[derive(Default, Debug)]
struct EntityRows {
    /// Whether some chunk of it is static.
    is_static: bool,
    /// Rows on the simulation timeline.
    rows: usize,
    /// (time s, translation) of its Transform3D rows.
    translations: Vec<(f64, [f32; 3])>,
}

fn read_recording(path: &Path) -> BTreeMap<String, EntityRows> {
    let file = std::fs::File::open(path).expect("recording exists");
    let mut entities: BTreeMap<String, EntityRows> = BTreeMap::new();
    for msg in Decoder::<LogMsg>::decode_lazy(std::io::BufReader::new(file)) {
        let LogMsg::ArrowMsg(_, arrow) = msg.expect("decodes") else {
            continue;
        };
        let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
        let e = entities.entry(chunk.entity_path().to_string()).or_default();
        e.is_static |= chunk.is_static();
        if chunk.timelines().keys().any(|t| t.as_str() == "sim_time") {
            e.rows += chunk.num_rows();
        }
        e.translations.extend(translations(&chunk));
    }
    entities
}

fn translations(chunk: &Chunk) -> Vec<(f64, [f32; 3])> {
    let batch = chunk.to_record_batch().expect("a record batch");
    let (Some(time), Some(value)) = (
        batch.column_by_name("sim_time"),
        batch.column_by_name("Transform3D:translation"),
    ) else {
        return Vec::new();
    };
    let time = time.as_primitive::<DurationNanosecondType>();
    let value = value.as_any().downcast_ref::<ListArray>().expect("a list");
    (0..batch.num_rows())
        .filter(|&r| !value.is_null(r) && value.value(r).len() == 1)
        .map(|r| {
            let row = value.value(r);
            let xyz = row.as_any().downcast_ref::<FixedSizeListArray>().unwrap();
            let v = xyz.value(0);
            let v = v.as_primitive::<Float32Type>();
            (
                1e-9 * time.value(r) as f64,
                [v.value(0), v.value(1), v.value(2)],
            )
        })
        .collect()
}

/// `trace.csv`'s time and base position columns.
fn trace_base(path: &Path) -> Vec<(f64, [f64; 3])> {
    let text = std::fs::read_to_string(path).expect("trace.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let (t, x, y, z) = (col("time"), col("base_x"), col("base_y"), col("base_z"));
    lines
        .map(|l| {
            let f: Vec<f64> = l
                .split(',')
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect();
            (f[t], [f[x], f[y], f[z]])
        })
        .collect()
}

fn run_with_replay(name: &str, rate: f64) -> ScenarioResult {
    let s = Scenario::shipped(name).expect("shipped").expect("parses");
    let options = RunOptions {
        replay: Some(ReplaySettings { rate }),
        ..RunOptions::default()
    };
    run_scenario(&s, &options).expect("runs")
}

#[test]
fn a_replay_holds_every_entity_with_its_frames_and_the_trace_s_pelvis_path() {
    let result = run_with_replay("thin-plane", 50.0);
    assert!(result.passed(), "the scenario passes with a capture");
    let capture = result.replay.as_ref().expect("captured");
    let ticks = result.samples.len();
    let frames = ticks.div_ceil(capture.every());
    assert_eq!(capture.every(), 4, "50 Hz at the 200 Hz control rate");
    assert_eq!(capture.frames.len(), frames);

    let dir = std::env::temp_dir().join(format!("hylo-replay-test-{}", std::process::id()));
    output::write_all(&result, &dir, false).expect("writes");
    let rrd = dir.join("replay.rrd");
    let size = std::fs::metadata(&rrd).expect("replay.rrd").len();
    let entities = read_recording(&rrd);

    let mut expect_static = vec!["/world/ground".to_owned(), "/world/paths/pelvis".to_owned()];
    let mut per_frame = vec![];
    let mut per_tick = vec![
        "/plots/gait/pattern".to_owned(),
        "/plots/base/roll".to_owned(),
        "/plots/base/pitch".to_owned(),
        "/plots/base/height".to_owned(),
        "/plots/tracking/com_error".to_owned(),
    ];
    for kind in ["planned", "ik", "measured"] {
        expect_static.push(format!("/world/paths/com_{kind}"));
        per_frame.push(format!("/world/com/{kind}"));
    }
    for leg in &result.legs {
        for kind in ["planned", "measured"] {
            expect_static.push(format!("/world/paths/hub_{leg}_{kind}"));
            per_frame.push(format!("/world/hubs/{leg}/{kind}"));
            per_tick.push(format!("/plots/contact/{leg}/{kind}"));
        }
        per_tick.push(format!("/plots/gait/{leg}/forward_velocity"));
    }
    for (name, _) in &capture.scene.obstacles {
        expect_static.push(format!("/world/obstacles/{name}"));
    }
    let rows = |e: &str| entities.get(e).map_or(0, |r| r.rows);
    for e in &expect_static {
        assert!(entities.get(e).is_some_and(|r| r.is_static), "{e} static");
    }
    for e in &per_frame {
        assert_eq!(rows(e), frames, "{e}: one point per frame");
    }
    for e in &per_tick {
        assert_eq!(rows(e), ticks, "{e}: one point per tick");
    }
    // On its wheels all along: an MPC solution, a support and a centre of pressure at (nearly)
    // every tick, the ZMP's horizon at every frame.
    let most = |e: &str, n: usize| {
        assert!(
            (n * 9 / 10..=n).contains(&rows(e)),
            "{e}: {} of {n}",
            rows(e)
        );
    };
    most("/world/zmp/horizon", frames);
    for e in [
        "/world/zmp/planned",
        "/world/zmp/measured",
        "/world/support_polygon",
    ] {
        most(e, ticks);
    }
    assert_eq!(capture.support.len(), ticks);
    // Every drawable link, measured and commanded, with its primitives below it.
    for (_, link) in &capture.scene.links {
        for body in ["robot", "commanded"] {
            let e = format!("/world/{body}/{link}");
            assert_eq!(rows(&e), frames, "{e}: one pose per frame");
        }
    }
    for g in &capture.scene.geoms {
        let (link, k) = g.name.rsplit_once('/').expect("<link>/<k>");
        for body in ["robot", "commanded"] {
            let e = format!("/world/{body}/{link}/{k}");
            assert!(entities.get(&e).is_some_and(|r| r.is_static), "{e} static");
        }
    }
    // The pelvis path is trace.csv's base position at the same times (f32 in the recording,
    // 10 µm in the CSV).
    let pelvis = &entities[&format!("/world/robot/{}", capture.scene.root_name)].translations;
    assert_eq!(pelvis.len(), frames);
    let trace = trace_base(&dir.join("trace.csv"));
    assert_eq!(trace.len(), ticks);
    for (i, (t, p)) in pelvis.iter().enumerate() {
        let (tt, b) = trace[i * capture.every()];
        assert!(
            (t - tt).abs() < 1e-4,
            "frame {i} at {t} s, trace row at {tt} s"
        );
        for a in 0..3 {
            assert!(
                (f64::from(p[a]) - b[a]).abs() < 2e-5,
                "frame {i}: pelvis {p:?} vs trace {b:?}"
            );
        }
    }
    eprintln!(
        "replay.rrd: {:.2} MB, {} entities, {frames} frames, {ticks} ticks",
        size as f64 / 1e6,
        entities.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_capture_rate_sets_the_frames_and_a_run_without_it_captures_nothing() {
    let s = Scenario::shipped("walk").expect("shipped").expect("parses");
    let plain = run_scenario(&s, &RunOptions::default()).expect("runs");
    assert!(plain.replay.is_none());
    let dir = std::env::temp_dir().join(format!("hylo-replay-none-{}", std::process::id()));
    let err = hylo::replay::write(&plain, &dir.join("replay.rrd")).expect_err("no capture");
    assert!(err.message.contains("no replay"), "{err}");
    let slow = run_with_replay("walk", 10.0);
    let capture = slow.replay.as_ref().expect("captured");
    assert_eq!(capture.every(), 20, "10 Hz at 200 Hz");
    assert_eq!(capture.frames.len(), slow.samples.len().div_ceil(20));
    // capturing changes nothing of the run
    assert!(output::trace_csv(&plain) == output::trace_csv(&slow));
}
