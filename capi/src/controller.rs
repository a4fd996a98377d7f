//! The controller behind an opaque pointer, and the `extern "C"` functions on it.

use std::os::raw::c_char;
use std::path::{Path, PathBuf};

use hylo_dynamics::{Obstacle, Terrain};
use hylo_locomotion::controller::{ControlCommand, Controller, ControllerSettings, MeasuredState};
use hylo_locomotion::description::RobotDescription;
use hylo_locomotion::footstep::{Stance, Twist};
use hylo_robot::{Kinematics, PholusModel, Placements, RobotModel};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};

use crate::boundary::{guarded, input, output, string};
use crate::message::{copy_message, MessageBuffer};
use crate::report::HyloTickReport;
use crate::types::{
    HyloCommand, HyloDimensions, HyloError, HyloJointCommand, HyloKinematics, HyloMeasuredState,
    HyloMode, HyloObstacle, HyloTerrain,
};

/// The URDF the generated Pholus kinematics were generated from (`robot/build.rs` reads the same
/// file): a URDF equal to it byte for byte runs on the generated kinematics.
const PHOLUS_URDF: &[u8] = include_bytes!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../robot/urdf/pholus.urdf"
));

/// Largest distance of an obstacle quaternion's norm from 1 (the terrain's own tolerance).
const QUATERNION_TOLERANCE: f64 = 1e-6;

/// A controller as C sees it: opaque, made by [`hylo_controller_new`], destroyed by
/// [`hylo_controller_free`].
pub struct HyloController {
    inner: Inner,
    /// The terrain the ticks see (replaced when a tick's differs).
    terrain: Terrain,
    /// Scratch for a tick's obstacles, capacity `max_obstacles`.
    obstacles: Vec<Obstacle>,
    /// Why the last refused call was refused.
    error: MessageBuffer,
    /// Set when a panic was caught: the state may be half-updated, so every call is refused.
    poisoned: bool,
}

/// The controller on either kinematics (boxed: a controller is about 20 kB).
enum Inner {
    Generated(Box<Controller<PholusModel>>),
    Runtime(Box<Controller<RobotModel>>),
}

/// Calls `$body` with `$c` bound to the `Controller<K>` of either kind.
macro_rules! with_controller {
    ($inner:expr, $c:ident => $body:expr) => {
        match $inner {
            Inner::Generated($c) => $body,
            Inner::Runtime($c) => $body,
        }
    };
}

/// A refused set-up: the code and the message.
type SetupFailure = (HyloError, String);

impl HyloController {
    /// Reads the files, picks the kinematics, builds the controller (everything is allocated here).
    fn build(
        urdf_path: Option<&str>,
        description_path: &str,
        settings_path: Option<&str>,
    ) -> Result<Self, SetupFailure> {
        let description_text = read_text(Path::new(description_path))?;
        let description: RobotDescription = toml::from_str(&description_text)
            .map_err(|e| (HyloError::Description, format!("{description_path}: {e}")))?;
        let urdf_path = match urdf_path {
            Some(p) => PathBuf::from(p),
            None if description.urdf.is_empty() => {
                return Err((
                    HyloError::Description,
                    format!("{description_path}: no URDF given, and the description names none"),
                ))
            }
            None => Path::new(description_path)
                .parent()
                .unwrap_or(Path::new(""))
                .join(&description.urdf),
        };
        let urdf = std::fs::read(&urdf_path)
            .map_err(|e| (HyloError::Io, format!("{}: {e}", urdf_path.display())))?;
        let settings = match settings_path {
            None => ControllerSettings::default(),
            Some(p) => toml::from_str(&read_text(Path::new(p))?)
                .map_err(|e| (HyloError::Settings, format!("{p}: {e}")))?,
        };
        let inner = if urdf == PHOLUS_URDF {
            Inner::Generated(Box::new(controller(
                PholusModel,
                &description,
                settings,
                description_path,
            )?))
        } else {
            let text = String::from_utf8(urdf).map_err(|_| {
                (
                    HyloError::Urdf,
                    format!("{}: not UTF-8", urdf_path.display()),
                )
            })?;
            let model = RobotModel::from_urdf_str(&text)
                .map_err(|e| (HyloError::Urdf, format!("{}: {e}", urdf_path.display())))?;
            Inner::Runtime(Box::new(controller(
                model,
                &description,
                settings,
                description_path,
            )?))
        };
        let capacity = with_controller!(&inner, c => c.settings().max_obstacles);
        Ok(Self {
            inner,
            terrain: Terrain::new(0.0, capacity),
            obstacles: Vec::with_capacity(capacity),
            error: MessageBuffer::new(),
            poisoned: false,
        })
    }

    fn dimensions(&self) -> HyloDimensions {
        let (kinematics, rate) = match &self.inner {
            Inner::Generated(c) => (HyloKinematics::GeneratedPholus, c.settings().rate),
            Inner::Runtime(c) => (HyloKinematics::Runtime, c.settings().rate),
        };
        with_controller!(&self.inner, c => HyloDimensions {
            nq: c.kinematics().nq(),
            nv: c.kinematics().nv(),
            n_joints: c.kinematics().dof(),
            n_wheels: c.description().n_legs(),
            max_obstacles: self.terrain.capacity(),
            rate,
            kinematics: kinematics as u32,
        })
    }

    /// Records why a call is refused and returns its code. Allocation: none.
    fn refuse(&mut self, code: HyloError, args: std::fmt::Arguments<'_>) -> HyloError {
        self.error.set(args);
        code
    }

    /// Takes a tick's terrain: replaces the controller's copy if it differs. Allocation: none.
    fn update_terrain(&mut self, t: &HyloTerrain) -> HyloError {
        // SAFETY: the caller's contract on `HyloTerrain`.
        let given = match unsafe { input(t.obstacles, t.n_obstacles) } {
            Ok(s) => s,
            Err(e) => return self.refuse(e, format_args!("terrain.obstacles is null")),
        };
        if given.len() > self.obstacles.capacity() {
            return self.refuse(
                HyloError::Terrain,
                format_args!(
                    "terrain holds {} obstacles, more than max_obstacles = {}",
                    given.len(),
                    self.obstacles.capacity()
                ),
            );
        }
        self.obstacles.clear();
        for (i, o) in given.iter().enumerate() {
            match obstacle(o) {
                Some(o) => self.obstacles.push(o),
                None => {
                    return self.refuse(
                        HyloError::Terrain,
                        format_args!(
                            "obstacle {i}: position must be finite, orientation a unit quaternion \
                             (x, y, z, w), size finite and positive"
                        ),
                    )
                }
            }
        }
        if t.ground_height != self.terrain.ground_height() {
            if let Err(e) = self.terrain.set_ground_height(t.ground_height) {
                return self.refuse(HyloError::Terrain, format_args!("{e}"));
            }
        }
        if self.obstacles.as_slice() != self.terrain.obstacles() {
            if let Err(e) = self.terrain.set_obstacles(&self.obstacles) {
                return self.refuse(HyloError::Terrain, format_args!("{e}"));
            }
        }
        HyloError::Ok
    }

    /// One tick with checked arguments. Allocation: none.
    fn tick(
        &mut self,
        state: &HyloMeasuredState,
        command: &HyloCommand,
        terrain: &HyloTerrain,
        out: &mut HyloJointCommand,
        report: &mut HyloTickReport,
    ) -> HyloError {
        let dims = self.dimensions();
        // SAFETY (all four): the caller's contract on the structs' arrays.
        let q = unsafe { input(state.q, state.nq) };
        let v = unsafe { input(state.v, state.nv) };
        let (q, v) = match (q, v) {
            (Ok(q), Ok(v)) => (q, v),
            _ => {
                return self.refuse(
                    HyloError::NullPointer,
                    format_args!("state.q or state.v is null"),
                )
            }
        };
        if q.len() != dims.nq || v.len() != dims.nv {
            return self.refuse(
                HyloError::Length,
                format_args!(
                    "state has nq = {} and nv = {}; the controller's are {} and {}",
                    q.len(),
                    v.len(),
                    dims.nq,
                    dims.nv
                ),
            );
        }
        if out.n_joints != dims.n_joints || out.n_wheels != dims.n_wheels {
            return self.refuse(
                HyloError::Length,
                format_args!(
                    "joint command has n_joints = {} and n_wheels = {}; the controller's are {} and {}",
                    out.n_joints, out.n_wheels, dims.n_joints, dims.n_wheels
                ),
            );
        }
        let arrays = unsafe {
            (
                output(out.position, out.n_joints),
                output(out.velocity, out.n_joints),
                output(out.effort, out.n_joints),
                output(out.wheel_velocity, out.n_wheels),
            )
        };
        let (Ok(position), Ok(velocity), Ok(effort), Ok(wheel_velocity)) = arrays else {
            return self.refuse(
                HyloError::NullPointer,
                format_args!("a joint command array is null"),
            );
        };
        let Some(mode) = HyloMode::control_mode(command.mode) else {
            return self.refuse(
                HyloError::InvalidArgument,
                format_args!("command.mode = {} is no HyloMode", command.mode),
            );
        };
        let code = self.update_terrain(terrain);
        if code != HyloError::Ok {
            return code;
        }
        let command = ControlCommand {
            mode,
            velocity: Twist::new(command.vx, command.vy, command.omega),
            stance: Stance {
                length_scale: command.length_scale,
                width_scale: command.width_scale,
            },
        };
        let measured = MeasuredState {
            time: state.time,
            q,
            v,
        };
        let terrain = &self.terrain;
        with_controller!(&mut self.inner, c => {
            let result = c.tick(&measured, &command, terrain);
            position.copy_from_slice(&result.command.position);
            velocity.copy_from_slice(&result.command.velocity);
            effort.copy_from_slice(&result.command.effort);
            wheel_velocity.copy_from_slice(&result.command.wheel_velocity);
            out.safe = result.command.safe;
            *report = HyloTickReport::of(result.report);
        });
        HyloError::Ok
    }
}

/// The controller on `kin`, or why not.
fn controller<K: Kinematics>(
    kin: K,
    description: &RobotDescription,
    settings: ControllerSettings,
    description_path: &str,
) -> Result<Controller<K>, SetupFailure> {
    let resolved = description
        .resolve(&kin)
        .map_err(|e| (HyloError::Description, format!("{description_path}: {e}")))?;
    Controller::new(kin, resolved, settings).map_err(|e| (HyloError::Setup, e.to_string()))
}

fn read_text(path: &Path) -> Result<String, SetupFailure> {
    std::fs::read_to_string(path).map_err(|e| (HyloError::Io, format!("{}: {e}", path.display())))
}

/// The terrain's obstacle of a C one, `None` when it is refused.
fn obstacle(o: &HyloObstacle) -> Option<Obstacle> {
    let [x, y, z, w] = o.orientation;
    let q = Quaternion::new(w, x, y, z);
    let finite = o
        .position
        .iter()
        .chain(&o.orientation)
        .all(|v| v.is_finite());
    if !finite || (q.norm() - 1.0).abs() > QUATERNION_TOLERANCE {
        return None;
    }
    let obstacle = Obstacle {
        world_from_box: Isometry3::from_parts(
            Translation3::from(Vector3::from(o.position)),
            UnitQuaternion::new_normalize(q),
        ),
        size: Vector3::from(o.size),
    };
    obstacle.validate().ok().map(|()| obstacle)
}

/// The controller behind a C pointer, or the code to return: `NULL_POINTER`, `POISONED`.
///
/// # Safety
/// `c`, when not null, must come from [`hylo_controller_new`] and not have been freed, and no
/// other call may use it at the same time.
unsafe fn controller_mut<'a>(c: *mut HyloController) -> Result<&'a mut HyloController, HyloError> {
    // SAFETY: the caller's contract.
    match unsafe { c.as_mut() } {
        None => Err(HyloError::NullPointer),
        Some(c) if c.poisoned => Err(HyloError::Poisoned),
        Some(c) => Ok(c),
    }
}

/// Runs `body` on the controller behind `c` under [`guarded`]; a panic poisons it.
///
/// # Safety
/// As [`controller_mut`].
unsafe fn on_controller(
    c: *mut HyloController,
    body: impl FnOnce(&mut HyloController) -> HyloError,
) -> HyloError {
    // SAFETY: the caller's contract.
    let ctrl = match unsafe { controller_mut(c) } {
        Ok(ctrl) => ctrl,
        Err(e) => return e,
    };
    let code = guarded(|| body(ctrl));
    if code == HyloError::Panic {
        // SAFETY: as above; the borrow inside the closure has ended.
        if let Some(ctrl) = unsafe { c.as_mut() } {
            ctrl.poisoned = true;
            ctrl.error.set(format_args!(
                "a panic was caught; the controller is poisoned"
            ));
        }
    }
    code
}

/// Makes a controller: reads the URDF, the robot description (TOML, as `robot/urdf/pholus.toml`)
/// and optionally a settings file (TOML of `ControllerSettings`, as `hylo run --settings` takes),
/// and allocates everything the ticks use.
///
/// * `urdf_path`: the robot's URDF; NULL: the `urdf` the description names, relative to the
///   description file. A URDF equal byte for byte to the one the generated Pholus kinematics were
///   built from runs on them (faster, no heap); any other on the runtime kinematics of that URDF
///   (`hylo_controller_dimensions` says which).
/// * `description_path`: the robot description.
/// * `settings_path`: NULL for the default settings (200 Hz, paper Table I's weights, ...).
/// * `controller`: receives the new controller (NULL on an error).
/// * `message`, `message_capacity`: receives why it failed (NUL-terminated, cut to fit; may be
///   NULL); on success an empty string.
///
/// # Errors
/// `HYLO_ERROR_NULL_POINTER`, `INVALID_UTF8`, `IO`, `URDF`, `DESCRIPTION`, `SETTINGS`, `SETUP`,
/// `PANIC`.
///
/// # Safety
/// The paths are NUL-terminated strings (or NULL where allowed); `controller` is valid for one
/// write; `message` is valid for `message_capacity` bytes.
///
/// # Allocation
/// Allocates everything (the only function that does, with `hylo_controller_free` releasing it).
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_new(
    urdf_path: *const c_char,
    description_path: *const c_char,
    settings_path: *const c_char,
    controller: *mut *mut HyloController,
    message: *mut c_char,
    message_capacity: usize,
) -> HyloError {
    let mut failure = String::new();
    let code = guarded(|| {
        if controller.is_null() {
            failure = "controller (the output pointer) is null".into();
            return HyloError::NullPointer;
        }
        // SAFETY: checked non-null; the caller's contract.
        unsafe { *controller = std::ptr::null_mut() };
        let strings = (|| {
            // SAFETY: the caller's contract on the strings.
            let urdf = if urdf_path.is_null() {
                None
            } else {
                Some(unsafe { string(urdf_path) }?)
            };
            let description = unsafe { string(description_path) }?;
            let settings = if settings_path.is_null() {
                None
            } else {
                Some(unsafe { string(settings_path) }?)
            };
            Ok((urdf, description, settings))
        })();
        let (urdf, description, settings) = match strings {
            Ok(s) => s,
            Err(e) => {
                failure = match e {
                    HyloError::NullPointer => "description_path is null".into(),
                    _ => "a path is not UTF-8".into(),
                };
                return e;
            }
        };
        match HyloController::build(urdf, description, settings) {
            Ok(c) => {
                // SAFETY: checked non-null above.
                unsafe { *controller = Box::into_raw(Box::new(c)) };
                HyloError::Ok
            }
            Err((code, text)) => {
                failure = text;
                code
            }
        }
    });
    if code == HyloError::Panic {
        failure = "a panic was caught during set-up".into();
    }
    // SAFETY: the caller's contract on `message`.
    unsafe { copy_message(&failure, message, message_capacity) };
    code
}

/// Destroys a controller made by [`hylo_controller_new`] (NULL: nothing happens), poisoned or not.
///
/// # Safety
/// `controller` comes from `hylo_controller_new` and is not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_free(controller: *mut HyloController) {
    if !controller.is_null() {
        // SAFETY: made by Box::into_raw in hylo_controller_new, freed once by the contract. A panic
        // in a drop is caught (and the memory then leaks rather than unwinding).
        let _ = guarded(|| {
            drop(unsafe { Box::from_raw(controller) });
            HyloError::Ok
        });
    }
}

/// The controller's dimensions (nq, nv, joints, wheels, obstacles, rate, kinematics).
///
/// # Errors
/// `HYLO_ERROR_NULL_POINTER`, `POISONED`.
///
/// # Safety
/// `controller` from `hylo_controller_new`; `dimensions` valid for one write.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_dimensions(
    controller: *const HyloController,
    dimensions: *mut HyloDimensions,
) -> HyloError {
    // SAFETY: the caller's contract; the body only reads.
    unsafe {
        on_controller(controller.cast_mut(), |c| match dimensions.as_mut() {
            None => c.refuse(HyloError::NullPointer, format_args!("dimensions is null")),
            Some(d) => {
                *d = c.dimensions();
                HyloError::Ok
            }
        })
    }
}

/// The name of joint `index` (the controller's joint order: the order of the joint command and of
/// `q[7..]`), copied into `name` as `hylo_controller_fault_message` copies. `length`, when not
/// NULL, receives the name's full length.
///
/// # Errors
/// `HYLO_ERROR_NULL_POINTER`, `INVALID_ARGUMENT` (index beyond the last joint), `POISONED`.
///
/// # Safety
/// `controller` from `hylo_controller_new`; `name` valid for `capacity` bytes; `length` valid
/// for one write or NULL.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_joint_name(
    controller: *const HyloController,
    index: usize,
    name: *mut c_char,
    capacity: usize,
    length: *mut usize,
) -> HyloError {
    // SAFETY: the caller's contract.
    unsafe {
        on_controller(controller.cast_mut(), |c| {
            let found = with_controller!(&c.inner, k => k.kinematics().joint_names().nth(index)
                .map(|n| copy_message(n, name, capacity)));
            match found {
                None => c.refuse(
                    HyloError::InvalidArgument,
                    format_args!("joint index {index} is beyond the last joint"),
                ),
                Some(n) => {
                    if let Some(l) = length.as_mut() {
                        *l = n;
                    }
                    HyloError::Ok
                }
            }
        })
    }
}

/// The description's home posture standing on flat ground at `ground_height` (m): its joints, the
/// base level at the origin, lowered so that the lowest wheel touches the ground. A start
/// configuration for simulation and tests (a robot measures its own).
///
/// # Errors
/// `HYLO_ERROR_NULL_POINTER`, `LENGTH` (`nq` is not the controller's), `INVALID_ARGUMENT`
/// (a non-finite height), `POISONED`.
///
/// # Safety
/// `controller` from `hylo_controller_new`; `q` valid for `nq` writes.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_standing_configuration(
    controller: *const HyloController,
    ground_height: f64,
    q: *mut f64,
    nq: usize,
) -> HyloError {
    // SAFETY: the caller's contract.
    unsafe {
        on_controller(controller.cast_mut(), |c| {
            let want = c.dimensions().nq;
            if nq != want {
                return c.refuse(
                    HyloError::Length,
                    format_args!("nq = {nq}; the controller's is {want}"),
                );
            }
            if !ground_height.is_finite() {
                return c.refuse(
                    HyloError::InvalidArgument,
                    format_args!("ground_height is not finite"),
                );
            }
            let Ok(q) = output(q, nq) else {
                return c.refuse(HyloError::NullPointer, format_args!("q is null"));
            };
            let lowest = with_controller!(&c.inner, k => standing_height(&**k));
            match lowest {
                Some((home, lowest)) => {
                    q.copy_from_slice(&home);
                    q[2] += ground_height - lowest;
                    HyloError::Ok
                }
                None => c.refuse(
                    HyloError::Setup,
                    format_args!("the home configuration is refused by the kinematics"),
                ),
            }
        })
    }
}

/// The home configuration and the height of its lowest wheel's bottom.
fn standing_height<K: Kinematics>(c: &Controller<K>) -> Option<(Vec<f64>, f64)> {
    let d = c.description();
    let kin = c.kinematics();
    let mut ws = kin.new_workspace();
    let fk = kin.forward_kinematics(&mut ws, &d.home).ok()?;
    let lowest = d
        .legs
        .iter()
        .map(|l| fk.frame_pose(l.hub).translation.vector.z - d.wheel_radius)
        .fold(f64::INFINITY, f64::min);
    Some((d.home.clone(), lowest))
}

/// One control tick (paper Fig. 1: planner → CoM MPC → whole-body IK) with the measured `state`,
/// the user's `command` and the perceived `terrain`; writes the joint command into `joint_command`'s
/// arrays and the report into `report`.
///
/// Returns `HYLO_ERROR_OK` whenever it ticked: the planned command, or on a fault (a NaN in the measured
/// state, a stale time stamp, an infeasible IK, ...) the safe command, with `joint_command->safe`
/// set and the fault in `report->fault` (`hylo_controller_fault_message` says more). The command
/// is never NaN. The first tick, and the first after a fault, start every layer from the measured
/// state; the controller's clock then advances by 1/rate per tick.
///
/// # Errors
/// The call is refused, and nothing written or changed, on a NULL pointer (`NULL_POINTER`), a
/// state or command array of the wrong length (`LENGTH`), an unknown mode (`INVALID_ARGUMENT`), a
/// refused terrain (`TERRAIN`), or a poisoned controller (`POISONED`);
/// `hylo_controller_last_error` says why. A real-time loop then sends its own safe command.
///
/// # Safety
/// `controller` from `hylo_controller_new`; the structs valid for reads (`joint_command` and
/// `report` for writes) and their arrays for their stated lengths.
///
/// # Allocation
/// None, and no system call.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_tick(
    controller: *mut HyloController,
    state: *const HyloMeasuredState,
    command: *const HyloCommand,
    terrain: *const HyloTerrain,
    joint_command: *mut HyloJointCommand,
    report: *mut HyloTickReport,
) -> HyloError {
    // SAFETY: the caller's contract.
    unsafe {
        on_controller(controller, |c| {
            match (
                state.as_ref(),
                command.as_ref(),
                terrain.as_ref(),
                joint_command.as_mut(),
                report.as_mut(),
            ) {
                (Some(s), Some(cmd), Some(t), Some(out), Some(r)) => c.tick(s, cmd, t, out, r),
                _ => c.refuse(
                    HyloError::NullPointer,
                    format_args!("state, command, terrain, joint_command or report is null"),
                ),
            }
        })
    }
}

/// The IK's configuration after the last tick (the commanded robot, base included; before the
/// first tick the description's home posture), `nq` numbers. For simulation, logging, and for
/// open-loop tests that feed it back as the next measured state.
///
/// # Errors
/// `HYLO_ERROR_NULL_POINTER`, `LENGTH`, `POISONED`.
///
/// # Safety
/// `controller` from `hylo_controller_new`; `q` valid for `nq` writes.
///
/// # Allocation
/// None.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_commanded_configuration(
    controller: *const HyloController,
    q: *mut f64,
    nq: usize,
) -> HyloError {
    // SAFETY: the caller's contract.
    unsafe {
        on_controller(controller.cast_mut(), |c| {
            let from = with_controller!(&c.inner, k => k.commanded_configuration());
            copy_out(from, q, nq, "q", &mut c.error)
        })
    }
}

/// The IK's generalised velocity of the last tick, `nv` numbers (zero before the first tick).
///
/// # Errors
/// `HYLO_ERROR_NULL_POINTER`, `LENGTH`, `POISONED`.
///
/// # Safety
/// `controller` from `hylo_controller_new`; `v` valid for `nv` writes.
///
/// # Allocation
/// None.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_commanded_velocity(
    controller: *const HyloController,
    v: *mut f64,
    nv: usize,
) -> HyloError {
    // SAFETY: the caller's contract.
    unsafe {
        on_controller(controller.cast_mut(), |c| {
            let from = with_controller!(&c.inner, k => k.commanded_velocity());
            copy_out(from, v, nv, "v", &mut c.error)
        })
    }
}

/// Copies `from` into the caller's array `to` of `len` numbers, or refuses.
///
/// # Safety
/// `to` valid for `len` writes.
unsafe fn copy_out(
    from: &[f64],
    to: *mut f64,
    len: usize,
    name: &str,
    error: &mut MessageBuffer,
) -> HyloError {
    if len != from.len() {
        error.set(format_args!(
            "{name} has length {len}; the controller's is {}",
            from.len()
        ));
        return HyloError::Length;
    }
    // SAFETY: the caller's contract.
    match unsafe { output(to, len) } {
        Ok(to) => {
            to.copy_from_slice(from);
            HyloError::Ok
        }
        Err(e) => {
            error.set(format_args!("{name} is null"));
            e
        }
    }
}

/// Forgets the running state: the next tick starts every layer again from the measured state.
///
/// # Errors
/// `HYLO_ERROR_NULL_POINTER`, `POISONED`.
///
/// # Safety
/// `controller` from `hylo_controller_new`.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_reset(controller: *mut HyloController) -> HyloError {
    // SAFETY: the caller's contract.
    unsafe {
        on_controller(controller, |c| {
            with_controller!(&mut c.inner, k => k.reset());
            HyloError::Ok
        })
    }
}

/// The last tick's fault as a sentence (empty when it sent the planned command), copied into
/// `message` (NUL-terminated, cut to `capacity`); returns the sentence's full length in bytes
/// (0 for a NULL or poisoned controller).
///
/// # Safety
/// `controller` from `hylo_controller_new` or NULL; `message` valid for `capacity` bytes or NULL.
///
/// # Allocation
/// None.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_fault_message(
    controller: *const HyloController,
    message: *mut c_char,
    capacity: usize,
) -> usize {
    let mut length = 0;
    // SAFETY: the caller's contract.
    let _ = unsafe {
        on_controller(controller.cast_mut(), |c| {
            let mut text = MessageBuffer::new();
            with_controller!(&c.inner, k => if let Some(f) = &k.report().fault {
                text.set(format_args!("{f}"));
            });
            length = copy_message(text.as_str(), message, capacity);
            HyloError::Ok
        })
    };
    length
}

/// Why the last refused call on this controller was refused, copied into `message` as
/// `hylo_controller_fault_message` copies; returns the full length (0 for NULL).
///
/// # Safety
/// As `hylo_controller_fault_message`.
///
/// # Allocation
/// None.
#[no_mangle]
pub unsafe extern "C" fn hylo_controller_last_error(
    controller: *const HyloController,
    message: *mut c_char,
    capacity: usize,
) -> usize {
    // SAFETY: the caller's contract (poisoned controllers still say why).
    match unsafe { controller.as_ref() } {
        None => 0,
        Some(c) => unsafe { copy_message(c.error.as_str(), message, capacity) },
    }
}

/// The name of an error code (`"HYLO_ERROR_LENGTH"`, ...), a static NUL-terminated string;
/// `"HYLO_ERROR_UNKNOWN"` for a value that is no `HyloError`.
#[no_mangle]
pub extern "C" fn hylo_error_name(error: u32) -> *const c_char {
    let name: &'static [u8] = match error {
        0 => b"HYLO_ERROR_OK\0",
        1 => b"HYLO_ERROR_NULL_POINTER\0",
        2 => b"HYLO_ERROR_LENGTH\0",
        3 => b"HYLO_ERROR_INVALID_UTF8\0",
        4 => b"HYLO_ERROR_IO\0",
        5 => b"HYLO_ERROR_URDF\0",
        6 => b"HYLO_ERROR_DESCRIPTION\0",
        7 => b"HYLO_ERROR_SETTINGS\0",
        8 => b"HYLO_ERROR_SETUP\0",
        9 => b"HYLO_ERROR_INVALID_ARGUMENT\0",
        10 => b"HYLO_ERROR_TERRAIN\0",
        11 => b"HYLO_ERROR_PANIC\0",
        12 => b"HYLO_ERROR_POISONED\0",
        _ => b"HYLO_ERROR_UNKNOWN\0",
    };
    name.as_ptr().cast()
}

/// The library's version (`"0.1.0"`), a static NUL-terminated string.
#[no_mangle]
pub extern "C" fn hylo_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}
