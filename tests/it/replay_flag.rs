//! `hylo run --rerun` through the binary: without the `rerun` feature it refuses, saying which
//! feature to build, before running anything; a bad rate is refused with it.

use std::process::Command;

fn hylo_run(args: &[&str]) -> (i32, String) {
    let out_dir = std::env::temp_dir().join(format!("hylo-replay-flag-{}", std::process::id()));
    let o = Command::new(env!("CARGO_BIN_EXE_hylo"))
        .arg("run")
        .args(args)
        .arg("--out")
        .arg(&out_dir)
        .output()
        .expect("run hylo");
    let _ = std::fs::remove_dir_all(&out_dir);
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
#[cfg(not(feature = "rerun"))]
fn without_the_feature_the_flag_is_refused_before_any_run() {
    let (code, err) = hylo_run(&["walk", "--rerun"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--features rerun"), "{err}");
    assert!(!err.contains("running walk"), "nothing ran: {err}");
}

#[test]
#[cfg(feature = "rerun")]
fn a_rate_that_is_not_positive_is_refused_before_any_run() {
    for rate in ["0", "-5", "NaN"] {
        let (code, err) = hylo_run(&["walk", "--rerun", &format!("--rerun-rate={rate}")]);
        assert_eq!(code, 2, "{rate}: {err}");
        assert!(err.contains("--rerun-rate"), "{rate}: {err}");
        assert!(!err.contains("running walk"), "nothing ran: {err}");
    }
}

#[test]
fn the_rate_needs_the_flag() {
    let (code, err) = hylo_run(&["walk", "--rerun-rate", "10"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--rerun"), "{err}");
}
