//! Misuse of the C API gets an error code and a message, and changes nothing: null pointers, wrong
//! lengths, unknown modes, bad obstacles, unreadable or malformed files. A fault inside the
//! controller is a status, not an error.

use crate::common;

use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::path::Path;

use crate::common::{command, resting_box, Capi};
use hylo_capi::*;

fn pholus() -> Capi {
    Capi::new(
        Some(&common::pholus_urdf()),
        &common::pholus_description(),
        None,
    )
    .unwrap()
}

fn tmp_file(name: &str, text: &str) -> std::path::PathBuf {
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn set_up_reports_each_bad_file_by_code_and_message() {
    let desc = common::pholus_description();
    let missing = Path::new("/nonexistent/robot.urdf");
    let (code, message) = Capi::new(Some(missing), &desc, None).err().unwrap();
    assert_eq!(code, HyloError::Io);
    assert!(message.contains("/nonexistent/robot.urdf"), "{message}");

    let bad_urdf = tmp_file("bad.urdf", "<robot name=\"x\"><link name=\"a\"/><joint");
    let (code, message) = Capi::new(Some(&bad_urdf), &desc, None).err().unwrap();
    assert_eq!(code, HyloError::Urdf, "{message}");
    assert!(message.contains("bad.urdf"), "{message}");

    let bad_desc = tmp_file("bad.toml", "name = \"pholus\"\nwheel = 3\n");
    let (code, message) = Capi::new(Some(&common::pholus_urdf()), &bad_desc, None)
        .err()
        .unwrap();
    assert_eq!(code, HyloError::Description);
    assert!(message.contains("bad.toml"), "{message}");

    // A description without one of its `[limits]` (no robot's figures stand in for it): the
    // file, the line of the table and the field.
    let text = std::fs::read_to_string(&desc).unwrap();
    let no_lift = text
        .lines()
        .filter(|l| !l.starts_with("max_lift_height"))
        .collect::<Vec<_>>()
        .join("\n");
    let limits_line = 1 + text.lines().position(|l| l == "[limits]").unwrap();
    let no_lift = tmp_file("no-lift.toml", &no_lift);
    let (code, message) = Capi::new(Some(&common::pholus_urdf()), &no_lift, None)
        .err()
        .unwrap();
    assert_eq!(code, HyloError::Description);
    assert!(
        message.contains("no-lift.toml")
            && message.contains(&format!("line {limits_line}"))
            && message.contains("max_lift_height"),
        "{message}"
    );

    let bad_settings = tmp_file("settings.toml", "rate = -5.0\n");
    let (code, message) = Capi::new(Some(&common::pholus_urdf()), &desc, Some(&bad_settings))
        .err()
        .unwrap();
    assert_eq!(code, HyloError::Setup, "{message}");

    let unknown_field = tmp_file("settings-typo.toml", "rat = 100.0\n");
    let (code, message) = Capi::new(Some(&common::pholus_urdf()), &desc, Some(&unknown_field))
        .err()
        .unwrap();
    assert_eq!(code, HyloError::Settings);
    assert!(message.contains("rat"), "{message}");

    let fast = tmp_file("settings-fast.toml", "rate = 500.0\n");
    let c = Capi::new(Some(&common::pholus_urdf()), &desc, Some(&fast)).unwrap();
    assert_eq!(c.dims.rate, 500.0);
}

#[test]
fn a_null_urdf_path_takes_the_urdf_the_description_names() {
    let c = Capi::new(None, &common::pholus_description(), None).unwrap();
    assert_eq!(c.dims.kinematics, HyloKinematics::GeneratedPholus as u32);
    assert_eq!(
        (c.dims.nq, c.dims.nv, c.dims.n_joints, c.dims.n_wheels),
        (48, 47, 41, 4)
    );
}

#[test]
fn set_up_refuses_null_pointers_and_writes_a_message() {
    let desc = CString::new(common::pholus_description().to_str().unwrap()).unwrap();
    let mut message = [0x7f as c_char; 128];
    let code = unsafe {
        hylo_controller_new(
            std::ptr::null(),
            desc.as_ptr(),
            std::ptr::null(),
            std::ptr::null_mut(),
            message.as_mut_ptr(),
            message.len(),
        )
    };
    assert_eq!(code, HyloError::NullPointer);
    let text = unsafe { CStr::from_ptr(message.as_ptr()) }
        .to_str()
        .unwrap();
    assert!(text.contains("null"), "{text}");
    let mut c = std::ptr::null_mut();
    let code = unsafe {
        hylo_controller_new(
            std::ptr::null(),
            std::ptr::null(),
            std::ptr::null(),
            &mut c,
            std::ptr::null_mut(),
            0,
        )
    };
    assert_eq!(code, HyloError::NullPointer);
    assert!(c.is_null());
}

#[test]
fn every_call_refuses_a_null_controller() {
    let null = std::ptr::null_mut();
    let mut d = HyloDimensions::default();
    let mut q = [0.0; 48];
    unsafe {
        assert_eq!(
            hylo_controller_dimensions(null, &mut d),
            HyloError::NullPointer
        );
        assert_eq!(hylo_controller_reset(null), HyloError::NullPointer);
        assert_eq!(
            hylo_controller_commanded_configuration(null, q.as_mut_ptr(), 48),
            HyloError::NullPointer
        );
        assert_eq!(
            hylo_controller_standing_configuration(null, 0.0, q.as_mut_ptr(), 48),
            HyloError::NullPointer
        );
        assert_eq!(
            hylo_controller_fault_message(null, std::ptr::null_mut(), 0),
            0
        );
        assert_eq!(hylo_controller_last_error(null, std::ptr::null_mut(), 0), 0);
        hylo_controller_free(null);
    }
}

#[test]
fn a_refused_tick_writes_nothing_and_says_why() {
    let mut c = pholus();
    let q = c.standing();
    let v = vec![0.0; c.dims.nv];
    let cmd = command(HyloMode::Stop, 0.0, 0.0, 0.0);
    let mut out = c.outputs();
    out.position.fill(-7.0);
    let mut report = HyloTickReport::default();
    let untouched = out.clone();

    // Wrong lengths.
    assert_eq!(
        c.tick(0.0, &q[..47], &v, &cmd, &[], &mut out, &mut report),
        HyloError::Length
    );
    assert!(c.last_error().contains("nq = 47"), "{}", c.last_error());
    let mut short = c.outputs();
    short.wheel_velocity.pop();
    assert_eq!(
        c.tick(0.0, &q, &v, &cmd, &[], &mut short, &mut report),
        HyloError::Length
    );
    assert!(
        c.last_error().contains("n_wheels = 3"),
        "{}",
        c.last_error()
    );
    // An unknown mode.
    let mut unknown = cmd;
    unknown.mode = 6;
    assert_eq!(
        c.tick(0.0, &q, &v, &unknown, &[], &mut out, &mut report),
        HyloError::InvalidArgument
    );
    // Bad obstacles: a non-unit quaternion, a zero size, too many.
    let mut tilted = resting_box(1.0, 0.0, 0.0, [0.1, 0.1, 0.1]);
    tilted.orientation = [0.0, 0.0, 0.0, 2.0];
    let flat = resting_box(1.0, 0.0, 0.0, [0.1, 0.0, 0.1]);
    let many = vec![resting_box(1.0, 0.0, 0.0, [0.1, 0.1, 0.1]); c.dims.max_obstacles + 1];
    for obstacles in [&[tilted][..], &[flat][..], &many[..]] {
        assert_eq!(
            c.tick(0.0, &q, &v, &cmd, obstacles, &mut out, &mut report),
            HyloError::Terrain
        );
    }
    assert!(
        c.last_error().contains("max_obstacles"),
        "{}",
        c.last_error()
    );
    assert_eq!(out, untouched);
    assert_eq!(report, HyloTickReport::default());

    // Null pointers inside the structs and as arguments.
    let state = HyloMeasuredState {
        time: 0.0,
        q: std::ptr::null(),
        nq: 48,
        v: v.as_ptr(),
        nv: 47,
    };
    let terrain = HyloTerrain {
        ground_height: 0.0,
        obstacles: std::ptr::null(),
        n_obstacles: 0,
    };
    let mut jc = HyloJointCommand {
        position: out.position.as_mut_ptr(),
        velocity: out.velocity.as_mut_ptr(),
        effort: std::ptr::null_mut(),
        n_joints: 41,
        wheel_velocity: out.wheel_velocity.as_mut_ptr(),
        n_wheels: 4,
        safe: false,
    };
    unsafe {
        assert_eq!(
            hylo_controller_tick(c.ptr, &state, &cmd, &terrain, &mut jc, &mut report),
            HyloError::NullPointer
        );
        let state = HyloMeasuredState {
            q: q.as_ptr(),
            ..state
        };
        assert_eq!(
            hylo_controller_tick(c.ptr, &state, &cmd, &terrain, &mut jc, &mut report),
            HyloError::NullPointer
        );
        assert!(
            c.last_error().contains("joint command"),
            "{}",
            c.last_error()
        );
        assert_eq!(
            hylo_controller_tick(c.ptr, &state, &cmd, &terrain, &mut jc, std::ptr::null_mut()),
            HyloError::NullPointer
        );
    }
    assert_eq!(out, untouched);

    // The controller did not tick: the first good tick is tick 1 and initialises.
    assert_eq!(
        c.tick(0.0, &q, &v, &cmd, &[], &mut out, &mut report),
        HyloError::Ok
    );
    assert_eq!((report.tick, report.initialised), (1, true));
    assert_eq!(report.fault, HyloFault::None as u32);
}

#[test]
fn a_fault_is_a_status_with_the_safe_command_and_its_message() {
    let mut c = pholus();
    let mut q = c.standing();
    let v = vec![0.0; c.dims.nv];
    let cmd = command(HyloMode::Drive, 0.2, 0.0, 0.0);
    let mut out = c.outputs();
    let mut report = HyloTickReport::default();
    assert_eq!(
        c.tick(0.0, &q, &v, &cmd, &[], &mut out, &mut report),
        HyloError::Ok
    );
    assert!(!out.safe);
    q[3] = f64::NAN;
    assert_eq!(
        c.tick(0.005, &q, &v, &cmd, &[], &mut out, &mut report),
        HyloError::Ok
    );
    assert!(out.safe);
    assert_eq!(report.fault, HyloFault::State as u32);
    assert!(out.position.iter().all(|x| x.is_finite()));
    let mut buf = [0 as c_char; 256];
    let n = unsafe { hylo_controller_fault_message(c.ptr, buf.as_mut_ptr(), buf.len()) };
    let text = unsafe { CStr::from_ptr(buf.as_ptr()) }.to_str().unwrap();
    assert_eq!(n, text.len());
    assert!(text.starts_with("measured state refused"), "{text}");
}

#[test]
fn joint_names_follow_the_joint_order_and_refuse_an_index_beyond_the_last() {
    let c = pholus();
    let mut buf = [0 as c_char; 64];
    let mut len = 0usize;
    let mut names = Vec::new();
    for i in 0..c.dims.n_joints {
        let code =
            unsafe { hylo_controller_joint_name(c.ptr, i, buf.as_mut_ptr(), buf.len(), &mut len) };
        assert_eq!(code, HyloError::Ok);
        let name = unsafe { CStr::from_ptr(buf.as_ptr()) }
            .to_str()
            .unwrap()
            .to_owned();
        assert_eq!(name.len(), len);
        names.push(name);
    }
    assert!(names.iter().any(|n| n == "wheel_lf"), "{names:?}");
    let code = unsafe {
        hylo_controller_joint_name(
            c.ptr,
            c.dims.n_joints,
            buf.as_mut_ptr(),
            buf.len(),
            &mut len,
        )
    };
    assert_eq!(code, HyloError::InvalidArgument);
}

#[test]
fn error_names_are_the_header_constants() {
    let name = |e: u32| {
        unsafe { CStr::from_ptr(hylo_error_name(e)) }
            .to_str()
            .unwrap()
    };
    assert_eq!(name(HyloError::Ok as u32), "HYLO_ERROR_OK");
    assert_eq!(name(HyloError::Length as u32), "HYLO_ERROR_LENGTH");
    assert_eq!(name(HyloError::Poisoned as u32), "HYLO_ERROR_POISONED");
    assert_eq!(name(1000), "HYLO_ERROR_UNKNOWN");
    let header =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("include/hylo.h"))
            .unwrap();
    for e in 0..=12 {
        assert!(header.contains(name(e)), "{} is not in hylo.h", name(e));
    }
    let version = unsafe { CStr::from_ptr(hylo_version()) }.to_str().unwrap();
    assert_eq!(version, env!("CARGO_PKG_VERSION"));
}
