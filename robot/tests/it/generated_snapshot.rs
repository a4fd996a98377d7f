//! The generated Pholus kinematics are committed as `robot/generated/pholus.rs`, so that a change of
//! the URDF or of the generator shows up in review. This test fails when the build's output and the
//! snapshot differ; `UPDATE_SNAPSHOTS=1 cargo test -p hylo-robot --test it generated_snapshot` refreshes
//! the snapshot.

use std::path::PathBuf;

const GENERATED: &str = include_str!(concat!(env!("OUT_DIR"), "/pholus_kinematics.rs"));

#[test]
fn generated_code_matches_the_committed_snapshot() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("generated/pholus.rs");
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v == "1") {
        std::fs::write(&path, GENERATED).unwrap();
        println!("updated {}", path.display());
        return;
    }
    let snapshot = std::fs::read_to_string(&path).unwrap_or_default();
    if snapshot != GENERATED {
        let line = snapshot
            .lines()
            .zip(GENERATED.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || snapshot.lines().count().min(GENERATED.lines().count()) + 1,
                |l| l + 1,
            );
        panic!(
            "{} differs from the generated code (first difference at line {line}); review the change and run \
             `UPDATE_SNAPSHOTS=1 cargo test -p hylo-robot --test it generated_snapshot`",
            path.display()
        );
    }
}

#[test]
fn header_names_the_source_and_its_hash() {
    let first = GENERATED.lines().next().unwrap();
    assert!(
        first.starts_with("// @generated from urdf/pholus.urdf (sha256 "),
        "{first}"
    );
    assert!(first.ends_with("). Do not edit."));
    let urdf =
        std::fs::read(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("urdf/pholus.urdf")).unwrap();
    use sha2::Digest;
    let sha: String = sha2::Sha256::digest(&urdf)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    assert!(first.contains(&sha), "the header's hash is not the URDF's");
}
