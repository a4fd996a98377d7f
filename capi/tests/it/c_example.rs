//! The C example `capi/examples/open_loop.c`, built with the system's C compiler against
//! `libhylo_capi.a`, sends bit for bit the joint commands the Rust controller sends on the same
//! ticks (2,000 ticks: standing, driving, crossing a thin plane with a leg lift), on the generated
//! and on the runtime kinematics.
//!
//! The compiler is `$HYLO_CAPI_CC` (default `cc`); `$HYLO_CAPI_RUNNER`, when set, runs the program
//! (space-separated, e.g. `qemu-aarch64 -L /usr/aarch64-linux-gnu` for the aarch64 build with
//! `HYLO_CAPI_CC=aarch64-linux-gnu-gcc`).

use crate::common;

use std::path::{Path, PathBuf};
use std::process::Command;

use hylo_dynamics::{Obstacle, Terrain};
use hylo_locomotion::controller::{
    ControlCommand, ControlMode, Controller, ControllerSettings, MeasuredState,
};
use hylo_locomotion::description::RobotDescription;
use hylo_robot::{Kinematics, PholusModel, Placements, RobotModel};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

const TICKS: usize = 2000;

/// `libhylo_capi.a` of this build: `$HYLO_CAPI_STATICLIB` if set, otherwise the one cargo built
/// next to this test (`target/[TRIPLE/]DIR/deps/`: the library's crate types are compiled
/// together, so the static library holds the code this test links and compares with).
fn static_library() -> PathBuf {
    if let Some(lib) = std::env::var_os("HYLO_CAPI_STATICLIB") {
        return PathBuf::from(lib);
    }
    let exe = std::env::current_exe().unwrap();
    let lib = exe.parent().unwrap().join("libhylo_capi.a");
    assert!(lib.exists(), "{} not built", lib.display());
    lib
}

/// Builds the example once per test binary.
fn example() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let root = Path::new(env!("CARGO_MANIFEST_DIR"));
            let exe = Path::new(env!("CARGO_TARGET_TMPDIR"))
                .join(format!("open_loop-{}", std::env::consts::ARCH));
            let cc = std::env::var("HYLO_CAPI_CC").unwrap_or_else(|_| "cc".into());
            let status = Command::new(&cc)
                .args([
                    "-std=c11",
                    "-O2",
                    "-ffp-contract=off",
                    "-Wall",
                    "-Wextra",
                    "-Werror",
                ])
                .arg("-I")
                .arg(root.join("include"))
                .arg(root.join("examples/open_loop.c"))
                .arg(static_library())
                .args(["-lm", "-lpthread", "-ldl", "-o"])
                .arg(&exe)
                .status()
                .unwrap_or_else(|e| panic!("{cc}: {e}"));
            assert!(status.success(), "{cc} failed on open_loop.c");
            exe
        })
        .clone()
}

/// The C program's output lines for `urdf`.
fn run_c(urdf: &Path) -> Vec<String> {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
        "open_loop-{}.txt",
        urdf.file_stem().unwrap().to_string_lossy()
    ));
    let runner = std::env::var("HYLO_CAPI_RUNNER").unwrap_or_default();
    let mut words = runner.split_whitespace();
    let mut cmd = match words.next() {
        Some(first) => {
            let mut c = Command::new(first);
            c.args(words).arg(example());
            c
        }
        None => Command::new(example()),
    };
    let status = cmd
        .arg(urdf)
        .arg(common::pholus_description())
        .arg(TICKS.to_string())
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success(), "open_loop failed");
    std::fs::read_to_string(&out)
        .unwrap()
        .lines()
        .map(str::to_owned)
        .collect()
}

/// The same run on the Rust controller, formatted as the C program formats it.
fn run_rust<K: Kinematics>(kin: K) -> Vec<String> {
    let text = std::fs::read_to_string(common::pholus_description()).unwrap();
    let description: RobotDescription = toml::from_str(&text).unwrap();
    let desc = description.resolve(&kin).unwrap();
    // Standing on z = 0: the home posture lowered onto its lowest wheel.
    let mut q = desc.home.clone();
    let mut ws = kin.new_workspace();
    let fk = kin.forward_kinematics(&mut ws, &q).unwrap();
    let lowest = desc
        .legs
        .iter()
        .map(|l| fk.frame_pose(l.hub).translation.vector.z - desc.wheel_radius)
        .fold(f64::INFINITY, f64::min);
    q[2] += 0.0 - lowest;
    let mut v = vec![0.0; kin.nv()];
    let mut ctrl = Controller::new(kin, desc, ControllerSettings::default()).unwrap();
    let mut terrain = Terrain::new(0.0, ctrl.settings().max_obstacles);
    let dt = 1.0 / ctrl.settings().rate;
    let mut t = 0.0;
    let mut lines = Vec::with_capacity(TICKS);
    for _ in 0..TICKS {
        let command = if t >= 3.0 {
            if terrain.is_empty() {
                let plane = Obstacle {
                    world_from_box: Isometry3::from_parts(
                        Translation3::new(q[0] + 1.0, q[1] + 0.3, 0.05),
                        UnitQuaternion::identity(),
                    ),
                    size: Vector3::new(0.05, 0.4, 0.1),
                };
                terrain.set_obstacles(&[plane]).unwrap();
            }
            ControlCommand::new(ControlMode::HybridCrossing, 0.15, 0.0, 0.0)
        } else if t >= 1.0 {
            ControlCommand::new(ControlMode::Drive, 0.3, 0.1, 0.0)
        } else {
            ControlCommand::stop()
        };
        let out = ctrl.tick(
            &MeasuredState {
                time: t,
                q: &q,
                v: &v,
            },
            &command,
            &terrain,
        );
        let n_support = out.report.planner.as_ref().map_or(0, |p| p.n_support);
        let mut line = format!(
            "{} {} {} {}",
            out.report.tick,
            fault_code(&out.report.fault),
            out.command.safe as u8,
            n_support
        );
        let c = out.command;
        for x in c
            .position
            .iter()
            .chain(&c.velocity)
            .chain(&c.effort)
            .chain(&c.wheel_velocity)
        {
            line.push_str(&format!(" {:016x}", x.to_bits()));
        }
        lines.push(line);
        q.copy_from_slice(ctrl.commanded_configuration());
        v.copy_from_slice(ctrl.commanded_velocity());
        t += dt;
    }
    lines
}

/// The C API's fault code of a faultless tick (`HYLO_FAULT_NONE`); the runs have no fault (checked
/// below), so any fault shows as a mismatch.
fn fault_code(f: &Option<hylo_locomotion::controller::ControllerFault>) -> u32 {
    match f {
        None => hylo_capi::HyloFault::None as u32,
        Some(_) => u32::MAX,
    }
}

fn assert_same(c: &[String], rust: &[String], what: &str) {
    assert_eq!(
        c.len(),
        TICKS,
        "{what}: the C program wrote {} lines",
        c.len()
    );
    for (k, (a, b)) in c.iter().zip(rust).enumerate() {
        assert_eq!(a, b, "{what}: tick {} differs (C, then Rust)", k + 1);
    }
    // The run did what it is for: no fault, and the crossing lifted a leg over the plane.
    assert!(
        c.iter().all(|l| l.split(' ').nth(1) == Some("0")),
        "{what}: a tick faulted"
    );
    let lifted = c
        .iter()
        .filter(|l| l.split(' ').nth(3).is_some_and(|n| n != "4"))
        .count();
    assert!(lifted > 50, "{what}: {lifted} ticks with a leg up");
}

#[test]
fn the_c_example_commands_bit_for_bit_what_the_rust_controller_commands_generated_kinematics() {
    let c = run_c(&common::pholus_urdf());
    let rust = run_rust(PholusModel);
    assert_same(&c, &rust, "generated kinematics");
}

#[test]
fn the_c_example_commands_bit_for_bit_what_the_rust_controller_commands_runtime_kinematics() {
    let urdf = common::pholus_urdf_copy();
    let c = run_c(&urdf);
    let rust = run_rust(RobotModel::from_urdf_file(&urdf).unwrap());
    assert_same(&c, &rust, "runtime kinematics");
}
