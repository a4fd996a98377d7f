//! A Rust handle on the C API for the tests: the same `extern "C"` functions a C caller uses, with
//! the caller-owned arrays as `Vec`s.

#![allow(dead_code)]

use std::ffi::CString;
use std::os::raw::c_char;
use std::path::{Path, PathBuf};

use hylo_capi::*;

/// Pholus's URDF (the one the generated kinematics come from).
pub fn pholus_urdf() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.urdf")
}

/// Pholus's robot description.
pub fn pholus_description() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.toml")
}

/// A copy of Pholus's URDF that differs by a trailing comment, so that it runs on the runtime
/// kinematics; written to the target's temporary directory.
pub fn pholus_urdf_copy() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join("pholus-runtime.urdf");
    let mut text = std::fs::read_to_string(pholus_urdf()).unwrap();
    text.push_str("<!-- a copy, for the runtime kinematics -->\n");
    std::fs::write(&path, text).unwrap();
    path
}

fn c_path(p: &Path) -> CString {
    CString::new(p.to_str().unwrap()).unwrap()
}

/// A controller made through the C API.
pub struct Capi {
    pub ptr: *mut HyloController,
    pub dims: HyloDimensions,
}

/// The caller-owned output arrays of a tick.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    pub position: Vec<f64>,
    pub velocity: Vec<f64>,
    pub effort: Vec<f64>,
    pub wheel_velocity: Vec<f64>,
    pub safe: bool,
}

impl Capi {
    /// `hylo_controller_new`, or its code and message.
    pub fn new(
        urdf: Option<&Path>,
        description: &Path,
        settings: Option<&Path>,
    ) -> Result<Self, (HyloError, String)> {
        let urdf = urdf.map(c_path);
        let description = c_path(description);
        let settings = settings.map(c_path);
        let mut ptr = std::ptr::null_mut();
        let mut message = [0 as c_char; 512];
        let code = unsafe {
            hylo_controller_new(
                urdf.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
                description.as_ptr(),
                settings.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
                &mut ptr,
                message.as_mut_ptr(),
                message.len(),
            )
        };
        if code != HyloError::Ok {
            assert!(ptr.is_null());
            let text = unsafe { std::ffi::CStr::from_ptr(message.as_ptr()) };
            return Err((code, text.to_string_lossy().into_owned()));
        }
        let mut dims = HyloDimensions::default();
        assert_eq!(
            unsafe { hylo_controller_dimensions(ptr, &mut dims) },
            HyloError::Ok
        );
        Ok(Self { ptr, dims })
    }

    /// Output arrays of the right lengths.
    pub fn outputs(&self) -> Outputs {
        Outputs {
            position: vec![0.0; self.dims.n_joints],
            velocity: vec![0.0; self.dims.n_joints],
            effort: vec![0.0; self.dims.n_joints],
            wheel_velocity: vec![0.0; self.dims.n_wheels],
            safe: false,
        }
    }

    /// The home posture standing on the ground at z = 0.
    pub fn standing(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.dims.nq];
        let code = unsafe {
            hylo_controller_standing_configuration(self.ptr, 0.0, q.as_mut_ptr(), q.len())
        };
        assert_eq!(code, HyloError::Ok);
        q
    }

    /// `hylo_controller_tick`. Allocation: none.
    #[allow(clippy::too_many_arguments)]
    pub fn tick(
        &mut self,
        time: f64,
        q: &[f64],
        v: &[f64],
        command: &HyloCommand,
        obstacles: &[HyloObstacle],
        out: &mut Outputs,
        report: &mut HyloTickReport,
    ) -> HyloError {
        let state = HyloMeasuredState {
            time,
            q: q.as_ptr(),
            nq: q.len(),
            v: v.as_ptr(),
            nv: v.len(),
        };
        let terrain = HyloTerrain {
            ground_height: 0.0,
            obstacles: obstacles.as_ptr(),
            n_obstacles: obstacles.len(),
        };
        let mut joint_command = HyloJointCommand {
            position: out.position.as_mut_ptr(),
            velocity: out.velocity.as_mut_ptr(),
            effort: out.effort.as_mut_ptr(),
            n_joints: out.position.len(),
            wheel_velocity: out.wheel_velocity.as_mut_ptr(),
            n_wheels: out.wheel_velocity.len(),
            safe: false,
        };
        let code = unsafe {
            hylo_controller_tick(
                self.ptr,
                &state,
                command,
                &terrain,
                &mut joint_command,
                report,
            )
        };
        out.safe = joint_command.safe;
        code
    }

    /// The IK's configuration after the last tick into `q`.
    pub fn commanded_configuration(&self, q: &mut [f64]) {
        let code =
            unsafe { hylo_controller_commanded_configuration(self.ptr, q.as_mut_ptr(), q.len()) };
        assert_eq!(code, HyloError::Ok);
    }

    /// Why the last call was refused.
    pub fn last_error(&self) -> String {
        let mut buf = [0 as c_char; 512];
        unsafe { hylo_controller_last_error(self.ptr, buf.as_mut_ptr(), buf.len()) };
        unsafe { std::ffi::CStr::from_ptr(buf.as_ptr()) }
            .to_string_lossy()
            .into_owned()
    }
}

impl Drop for Capi {
    fn drop(&mut self) {
        unsafe { hylo_controller_free(self.ptr) };
    }
}

/// A command.
pub fn command(mode: HyloMode, vx: f64, vy: f64, omega: f64) -> HyloCommand {
    HyloCommand {
        mode: mode as u32,
        vx,
        vy,
        omega,
        length_scale: 1.0,
        width_scale: 1.0,
    }
}

/// A box resting on z = 0 with its footprint centred at (x, y), turned by `yaw`.
pub fn resting_box(x: f64, y: f64, yaw: f64, size: [f64; 3]) -> HyloObstacle {
    let (s, c) = (0.5 * yaw).sin_cos();
    HyloObstacle {
        position: [x, y, 0.5 * size[2]],
        orientation: [0.0, 0.0, s, c],
        size,
    }
}
