//! `hylo inspect`: the readable summary, `--config`, `--json` (checked against finite differences
//! of its own placements), and exit status 2 with a one-line error for bad files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn pholus() -> PathBuf {
    root().join("robot/urdf/pholus.urdf")
}

fn hylo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hylo"))
        .args(args)
        .output()
        .expect("run hylo")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// A scratch file under the target directory.
fn scratch(name: &str, contents: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("inspect_cli");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

fn json(args: &[&str]) -> Value {
    let o = hylo(args);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("one JSON document")
}

fn link<'a>(doc: &'a Value, name: &str) -> &'a Value {
    doc["links"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["name"] == name)
        .unwrap_or_else(|| panic!("no link {name}"))
}

fn vec3(v: &Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [
        a[0].as_f64().unwrap(),
        a[1].as_f64().unwrap(),
        a[2].as_f64().unwrap(),
    ]
}

#[test]
fn readable_summary_of_pholus() {
    let o = hylo(&["inspect", pholus().to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.starts_with("pholus ("), "{text}");
    for needle in [
        "41 actuated joints",
        "nq = 48, nv = 47",
        "total mass 92.000 kg",
        "centre of mass",
        "knee_pitch_lf",
        "continuous",
        "wheel_hub_rh",
        "(fixed to foot_rh)",
        "axis (+0.000, +1.000, +0.000)",
    ] {
        assert!(text.contains(needle), "missing '{needle}' in:\n{text}");
    }
    assert!(stderr(&o).is_empty());
}

#[test]
fn json_document() {
    let doc = json(&["inspect", pholus().to_str().unwrap(), "--json"]);
    assert_eq!(doc["dof"], 41);
    assert_eq!(doc["nv"], 47);
    assert!((doc["mass"].as_f64().unwrap() - 92.0).abs() < 1e-9);
    let joints = doc["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 41);
    assert_eq!(joints[0]["name"], "hip_yaw_lf");
    assert_eq!(joints[5]["type"], "continuous");
    assert!(joints[5]["limits"]["lower"].is_null());
    assert_eq!(vec3(&joints[5]["axis"]), [0.0, 1.0, 0.0]);
    assert_eq!(doc["links"].as_array().unwrap().len(), 50);
    let hub = link(&doc, "wheel_hub_lf");
    let p = vec3(&hub["p"]);
    assert!(
        (p[0] - 0.25).abs() < 1e-9 && (p[1] - 0.222).abs() < 1e-9 && (p[2] + 0.8469).abs() < 1e-3
    );
    let r = hub["R"].as_array().unwrap();
    assert_eq!(r.len(), 3);
    assert_eq!(hub["dp_dq"].as_object().unwrap().len(), 41);
    assert_eq!(doc["dcom_dq"].as_object().unwrap().len(), 41);
    // The wheel spin does not move the hub; the arm does not move it either.
    assert_eq!(vec3(&hub["dp_dq"]["wheel_lf"]), [0.0; 3]);
    assert_eq!(vec3(&hub["dp_dq"]["arm_l_4"]), [0.0; 3]);
}

#[test]
fn json_jacobians_match_finite_differences_of_its_placements() {
    let h = 1e-6;
    let base = [
        ("knee_pitch_lf", 0.7),
        ("hip_yaw_lf", 0.3),
        ("arm_l_2", 0.5),
        ("torso_yaw", -0.4),
    ];
    let write = |name: &str, shift: Option<(&str, f64)>| -> PathBuf {
        let mut map = serde_json::Map::new();
        for (j, a) in base {
            let a = match shift {
                Some((s, d)) if s == j => a + d,
                _ => a,
            };
            map.insert(j.to_owned(), Value::from(a));
        }
        scratch(name, &Value::Object(map).to_string())
    };
    let at = |path: &Path| {
        json(&[
            "inspect",
            pholus().to_str().unwrap(),
            "--json",
            "--config",
            path.to_str().unwrap(),
        ])
    };
    let doc = at(&write("base.json", None));
    for (joint, _) in base {
        let plus = at(&write(&format!("{joint}+.json"), Some((joint, h))));
        let minus = at(&write(&format!("{joint}-.json"), Some((joint, -h))));
        for name in ["wheel_hub_lf", "hand_l", "head_top", "pelvis"] {
            let (pp, pm) = (
                vec3(&link(&plus, name)["p"]),
                vec3(&link(&minus, name)["p"]),
            );
            let j = vec3(&link(&doc, name)["dp_dq"][joint]);
            for i in 0..3 {
                let fd = (pp[i] - pm[i]) / (2.0 * h);
                assert!(
                    (fd - j[i]).abs() < 1e-6,
                    "{name} d/d{joint}: fd {fd} vs {}",
                    j[i]
                );
            }
        }
        let (cp, cm) = (vec3(&plus["com"]), vec3(&minus["com"]));
        let j = vec3(&doc["dcom_dq"][joint]);
        for i in 0..3 {
            assert!(((cp[i] - cm[i]) / (2.0 * h) - j[i]).abs() < 1e-6);
        }
    }
    // The given angles are used.
    let joints = doc["joints"].as_array().unwrap();
    let knee = joints
        .iter()
        .find(|j| j["name"] == "knee_pitch_lf")
        .unwrap();
    assert_eq!(knee["position"], 0.7);
}

#[test]
fn config_outside_limits_warns_and_is_used() {
    let cfg = scratch(
        "outside.json",
        r#"{"knee_pitch_lf": 2.5, "wheel_rf": 100.0}"#,
    );
    let o = hylo(&[
        "inspect",
        pholus().to_str().unwrap(),
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains("warning") && err.contains("knee_pitch_lf = 2.5"),
        "{err}"
    );
    assert!(
        !err.contains("wheel_rf"),
        "a continuous joint has no position limits: {err}"
    );
    assert!(stdout(&o).contains("+2.5000"));
}

#[test]
fn bad_config_exits_with_status_2() {
    for (name, text) in [
        ("unknown.json", r#"{"kne_pitch_lf": 1.0}"#),
        ("array.json", "[1, 2]"),
        ("string.json", r#"{"knee_pitch_lf": "a lot"}"#),
        ("broken.json", "{"),
    ] {
        let cfg = scratch(name, text);
        let o = hylo(&[
            "inspect",
            pholus().to_str().unwrap(),
            "--config",
            cfg.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        assert_eq!(stderr(&o).lines().count(), 1, "{name}: {}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
}

#[test]
fn bad_urdf_exits_with_status_2_and_one_line() {
    let cases = [
        (
            "malformed.urdf",
            "<robot name='x'><link name='a'></robot>",
            "malformed URDF",
        ),
        (
            "unknown_link.urdf",
            r#"<robot name="x"><link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#,
            "unknown link 'b'",
        ),
        (
            "negative_mass.urdf",
            r#"<robot name="x"><link name="a"><inertial><mass value="-2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>"#,
            "negative mass",
        ),
    ];
    for (name, text, needle) in cases {
        let path = scratch(name, text);
        let o = hylo(&["inspect", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.contains(needle) && err.contains(name), "{name}: {err}");
        let o = hylo(&["inspect", path.to_str().unwrap(), "--json"]);
        assert_eq!(o.status.code(), Some(2));
        assert!(stdout(&o).is_empty());
    }
    let o = hylo(&["inspect", "/nonexistent/robot.urdf"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cannot read"));
}

#[test]
fn inspects_the_shared_robots() {
    let dir = root().join("../shared/robots");
    if !dir.is_dir() {
        println!("skipped: {} not found", dir.display());
        return;
    }
    let doc = json(&[
        "inspect",
        dir.join("centauro2019_41dof.urdf").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(doc["dof"], 41);
    assert!((doc["mass"].as_f64().unwrap() - 93.0414).abs() < 1e-3);
    let doc = json(&[
        "inspect",
        dir.join("limx_WF_TRON1A.urdf").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(doc["nv"], 14);
}
