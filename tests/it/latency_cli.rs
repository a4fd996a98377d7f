//! `hylo latency` through the binary, with few ticks: the table and the JSON document parse, every
//! mode is there, no tick faulted, and the statistics are ordered (median ≤ p99 ≤ max). No timing
//! is asserted.

use std::process::{Command, Output};

use serde_json::Value;

fn hylo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hylo"))
        .args(args)
        .output()
        .expect("run hylo")
}

fn stdout(o: &Output) -> String {
    assert!(
        o.status.success(),
        "hylo failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}

/// The table's rows: (mode, ticks, faults, median, p99, max, mean).
fn rows(text: &str) -> Vec<(String, usize, u64, [f64; 4])> {
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("hylo latency:"));
    let header: Vec<&str> = lines.next().unwrap().split_whitespace().collect();
    assert_eq!(
        header,
        [
            "mode",
            "ticks",
            "faults",
            "median_us",
            "p99_us",
            "max_us",
            "mean_us"
        ]
    );
    lines
        .take_while(|l| !l.starts_with("stage medians"))
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(f.len(), 7, "row {l:?}");
            let x = |i: usize| f[i].parse::<f64>().unwrap();
            (
                f[0].to_string(),
                f[1].parse().unwrap(),
                f[2].parse().unwrap(),
                [x(3), x(4), x(5), x(6)],
            )
        })
        .collect()
}

#[test]
fn every_mode_in_a_table() {
    let text = stdout(&hylo(&["latency", "--ticks", "2000"]));
    let rows = rows(&text);
    let names: Vec<&str> = rows.iter().map(|r| r.0.as_str()).collect();
    assert_eq!(names, ["drive", "walk", "crossing", "bound", "all"]);
    for (name, ticks, faults, [median, p99, max, mean]) in &rows {
        let expected = if name == "all" { 8000 } else { 2000 };
        assert_eq!(*ticks, expected, "{name}");
        assert_eq!(*faults, 0, "{name}");
        assert!(0.0 < *median && median <= p99 && p99 <= max, "{name}");
        assert!(*mean > 0.0 && mean <= max, "{name}");
    }
}

#[test]
fn one_mode_at_1khz_with_stages_as_json() {
    let text = stdout(&hylo(&[
        "latency", "--mode", "walk", "--rate", "1000", "--ticks", "2000", "--stages", "--json",
    ]));
    let doc: Value = serde_json::from_str(&text).expect("one JSON document");
    assert_eq!(doc["rate"], 1000.0);
    let modes = doc["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 1);
    let m = &modes[0];
    assert_eq!(m["mode"], "walk");
    assert_eq!(m["ticks"], 2000);
    assert_eq!(m["faults"], 0);
    let (median, p99, max) = (
        m["median_us"].as_f64().unwrap(),
        m["p99_us"].as_f64().unwrap(),
        m["max_us"].as_f64().unwrap(),
    );
    assert!(0.0 < median && median <= p99 && p99 <= max);
    let stages = m["stages_median_us"].as_object().unwrap();
    for s in [
        "input",
        "planner",
        "kinematics",
        "mpc",
        "ik_build",
        "ik_solve",
        "output",
    ] {
        assert!(stages[s].as_f64().unwrap() >= 0.0, "{s}");
    }
}

#[test]
fn a_rate_out_of_range_is_refused() {
    let o = hylo(&["latency", "--rate", "5", "--ticks", "10"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).starts_with("hylo latency:"));
}
