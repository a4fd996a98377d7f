//! Generates the analytic Pholus kinematics from `urdf/pholus.urdf` into
//! `$OUT_DIR/pholus_kinematics.rs` (included by `src/generated.rs`). A thin shim over
//! hylo-robot-codegen; re-runs when the URDF or the generator changes.

use std::path::PathBuf;

use sha2::{Digest, Sha256};

/// Frames placed by the generated kinematics (the ones the controller needs).
const FRAMES: &[&str] = &[
    "pelvis",
    "torso",
    "wheel_hub_lf",
    "wheel_hub_rf",
    "wheel_hub_lh",
    "wheel_hub_rh",
    "imu",
];

fn main() {
    let manifest =
        PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let urdf_path = manifest.join("urdf/pholus.urdf");
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=urdf/pholus.urdf");
    println!("cargo:rerun-if-changed=codegen/src");
    println!("cargo:rerun-if-changed=model/src");

    let bytes = std::fs::read(&urdf_path)
        .unwrap_or_else(|e| fail(&format!("cannot read {}: {e}", urdf_path.display())));
    let text =
        String::from_utf8(bytes.clone()).unwrap_or_else(|_| fail("urdf/pholus.urdf is not UTF-8"));
    let model = hylo_robot_model::RobotModel::from_urdf_str(&text)
        .unwrap_or_else(|e| fail(&format!("urdf/pholus.urdf: {e}")));
    let sha: String = Sha256::digest(&bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    let spec = hylo_robot_codegen::CodegenSpec {
        source: "urdf/pholus.urdf",
        source_sha256: &sha,
        frames: FRAMES,
    };
    let code = hylo_robot_codegen::generate(&model, &spec)
        .unwrap_or_else(|e| fail(&format!("generating the Pholus kinematics: {e}")));
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"))
        .join("pholus_kinematics.rs");
    std::fs::write(&out, code)
        .unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", out.display())));
}

fn fail(message: &str) -> ! {
    eprintln!("error: {message}");
    std::process::exit(1);
}
