//! `hylo inspect URDF [--config ANGLES.json] [--json]` (issue #2): what a robot model says about
//! itself, for checking a URDF and for comparing with other tools.
//!
//! The model is loaded by the runtime kinematics (any URDF, floating base) and placed with its base
//! at the world origin, identity orientation, every joint at 0 or at the angle given in the
//! `--config` file (a JSON object `{"joint name": angle, ...}`, rad or m; angles outside the joint's
//! limits are used as given, with a warning on standard error; a name that is not a joint is an
//! error). Exit status: 0 on success, 2 for a bad URDF or configuration (the error in one line on
//! standard error).
//!
//! `--json` prints one JSON document instead of the table:
//! `robot`, `base`, `dof`, `nq`, `nv`, `mass` (kg), `joints` (in coordinate order: `name`, `type`,
//! `axis` in the joint frame, `limits` {`lower`, `upper`, `velocity`, `effort`} with `null` for
//! none, `q_index`, `v_index`, `position`), `com` (m, world), `links` (every URDF link: `name`,
//! `body`, world position `p` and rotation matrix `R` as rows, and `dp_dq`: for every joint name the
//! derivative of the link origin's world position with respect to that joint's coordinate) and
//! `dcom_dq` (for every joint name, d CoM / d q_j).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use hylo_robot::{
    neutral_configuration, FrameId, JointId, JointKind, Kinematics, Placements, RobotModel,
};
use nalgebra::{DMatrix, DVector};
use serde_json::{json, Map, Value};

/// Arguments of `hylo inspect`.
#[derive(Debug, clap::Args)]
pub struct InspectArgs {
    /// The URDF file (with `--robot`: a URDF overriding the description's).
    #[arg(required_unless_present = "robot")]
    pub urdf: Option<PathBuf>,
    /// A robot description (TOML): check it against its URDF and print what the controller makes
    /// of it (legs, hubs at the home posture against the nominal stance, CoM height, limits).
    #[arg(long, value_name = "DESCRIPTION.toml")]
    pub robot: Option<PathBuf>,
    /// Joint angles as a JSON object {"joint name": angle} (rad, or m for prismatic joints); joints
    /// not named stay at 0.
    #[arg(long, value_name = "ANGLES.json")]
    pub config: Option<PathBuf>,
    /// Print one JSON document (model, placements, Jacobians) instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Runs `hylo inspect`; returns the exit status (0, or 2 for a bad URDF or configuration).
pub fn run(args: &InspectArgs) -> i32 {
    match inspect(args) {
        Ok(text) => {
            print!("{text}");
            0
        }
        Err(message) => {
            eprintln!("hylo inspect: {message}");
            2
        }
    }
}

/// The report, or a one-line error.
fn inspect(args: &InspectArgs) -> Result<String, String> {
    if let Some(robot) = &args.robot {
        return inspect_description(robot, args.urdf.as_deref());
    }
    let urdf = args.urdf.clone().unwrap_or_default();
    let args = &InspectArgs {
        urdf: Some(urdf.clone()),
        robot: None,
        config: args.config.clone(),
        json: args.json,
    };
    let model =
        RobotModel::from_urdf_file(&urdf).map_err(|e| format!("{}: {e}", urdf.display()))?;
    let mut q = DVector::zeros(model.nq());
    neutral_configuration(&model, q.as_mut_slice());
    if let Some(path) = &args.config {
        for warning in apply_config(&model, path, &mut q)? {
            eprintln!("hylo inspect: warning: {warning}");
        }
    }
    let mut ws = model.new_workspace();
    let fk = model
        .forward_kinematics(&mut ws, q.as_slice())
        .map_err(|e| format!("{}: {e}", urdf.display()))?;
    let nv = model.nv();
    let mut jac = DMatrix::zeros(6, nv);
    let mut jcom = DMatrix::zeros(3, nv);
    fk.com_jacobian(jcom.as_view_mut());
    if args.json {
        let joints: Vec<Value> = model
            .joints()
            .iter()
            .map(|j| {
                json!({
                    "name": j.name,
                    "type": j.kind.urdf_name(),
                    "axis": j.axis.as_slice(),
                    "limits": {
                        "lower": finite(j.limits.lower),
                        "upper": finite(j.limits.upper),
                        "velocity": finite(j.limits.velocity),
                        "effort": finite(j.limits.effort),
                    },
                    "q_index": j.idx_q,
                    "v_index": j.idx_v,
                    "position": q[j.idx_q],
                })
            })
            .collect();
        let column_map = |m: &DMatrix<f64>| -> Map<String, Value> {
            model
                .joints()
                .iter()
                .map(|j| {
                    (
                        j.name.clone(),
                        json!([m[(0, j.idx_v)], m[(1, j.idx_v)], m[(2, j.idx_v)]]),
                    )
                })
                .collect()
        };
        let mut links = Vec::new();
        for (f, frame) in model.frames().iter().enumerate() {
            let id = FrameId::new(f);
            let pose = fk.frame_pose(id);
            let r = pose.rotation.matrix();
            fk.frame_jacobian(id, jac.as_view_mut());
            links.push(json!({
                "name": frame.name,
                "body": model.body(frame.body).name,
                "p": pose.translation.vector.as_slice(),
                "R": (0..3).map(|i| [r[(i, 0)], r[(i, 1)], r[(i, 2)]]).collect::<Vec<_>>(),
                "dp_dq": column_map(&jac),
            }));
        }
        let com = fk.com();
        let doc = json!({
            "robot": model.name(),
            "urdf": urdf.display().to_string(),
            "base": "floating",
            "dof": model.dof(),
            "nq": model.nq(),
            "nv": nv,
            "mass": model.total_mass(),
            "joints": joints,
            "com": com.as_slice(),
            "links": links,
            "dcom_dq": column_map(&jcom),
        });
        let mut text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
        text.push('\n');
        return Ok(text);
    }
    Ok(table(&model, &fk, &q, args))
}

/// `None` (JSON `null`) for an infinite limit.
fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// Reads `{"joint": angle}` into `q`; returns warnings for angles outside their limits.
fn apply_config(
    model: &RobotModel,
    path: &Path,
    q: &mut DVector<f64>,
) -> Result<Vec<String>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let value: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    let Value::Object(map) = value else {
        return Err(format!(
            "{}: expected a JSON object {{\"joint name\": angle}}",
            path.display()
        ));
    };
    let mut warnings = Vec::new();
    for (name, angle) in &map {
        let joint = model.joint_id(name).ok_or_else(|| {
            format!(
                "{}: '{name}' is not a joint of {}",
                path.display(),
                model.name()
            )
        })?;
        let angle = angle
            .as_f64()
            .filter(|a| a.is_finite())
            .ok_or_else(|| format!("{}: the angle of '{name}' is not a number", path.display()))?;
        let j = model.joint(joint);
        if !j.limits.contains(angle) {
            warnings.push(format!(
                "{name} = {angle} is outside its limits [{}, {}]; used as given",
                j.limits.lower, j.limits.upper
            ));
        }
        q[j.idx_q] = angle;
    }
    Ok(warnings)
}

fn limit(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.3}")
    } else {
        "-".to_owned()
    }
}

fn rate(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.1}")
    } else {
        "-".to_owned()
    }
}

/// The human-readable report.
fn table(
    model: &RobotModel,
    fk: &hylo_robot::RuntimePlacements<'_>,
    q: &DVector<f64>,
    args: &InspectArgs,
) -> String {
    let mut s = String::new();
    let pose = if args.config.is_some() {
        "at the given joint angles"
    } else {
        "at the neutral pose (all joints 0)"
    };
    let com = fk.com();
    let urdf = args.urdf.clone().unwrap_or_default();
    let _ = writeln!(s, "{} ({})", model.name(), urdf.display());
    let _ = writeln!(
        s,
        "  floating base; {} actuated joints; nq = {}, nv = {}; {} bodies, {} links",
        model.dof(),
        model.nq(),
        model.nv(),
        model.bodies().len(),
        model.frames().len()
    );
    let _ = writeln!(s, "  total mass {:.3} kg", model.total_mass());
    let _ = writeln!(
        s,
        "  centre of mass ({:+.4}, {:+.4}, {:+.4}) m, {pose}, base at the world origin",
        com.x, com.y, com.z
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "joints (q index; axis in the joint frame; limits in rad or m, rad/s or m/s, N m or N)"
    );
    let name_w = model
        .joints()
        .iter()
        .map(|j| j.name.len())
        .max()
        .unwrap_or(4)
        .max(5);
    let _ = writeln!(
        s,
        "  {:>3}  {:name_w$}  {:10}  {:24}  {:>8} {:>8}  {:>6}  {:>6}  {:>8}",
        "q", "joint", "type", "axis", "lower", "upper", "vel", "effort", "value"
    );
    for j in model.joints() {
        let a = j.axis;
        let _ = writeln!(
            s,
            "  {:>3}  {:name_w$}  {:10}  ({:+.3}, {:+.3}, {:+.3})  {:>8} {:>8}  {:>6}  {:>6}  {:>+8.4}",
            j.idx_q,
            j.name,
            j.kind.urdf_name(),
            a.x,
            a.y,
            a.z,
            limit(j.limits.lower),
            limit(j.limits.upper),
            rate(j.limits.velocity),
            rate(j.limits.effort),
            q[j.idx_q]
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "frames (every link: world position of its origin, its mass, the body it belongs to)"
    );
    let link_w = model
        .frames()
        .iter()
        .map(|f| f.name.len())
        .max()
        .unwrap_or(4)
        .max(4);
    let _ = writeln!(
        s,
        "  {:link_w$}  {:>9} {:>9} {:>9}  {:>8}  body",
        "link", "x", "y", "z", "mass kg"
    );
    for (f, frame) in model.frames().iter().enumerate() {
        let p = fk.frame_pose(FrameId::new(f)).translation.vector;
        let body = &model.body(frame.body).name;
        let body = if frame.is_body_frame {
            String::new()
        } else {
            format!("(fixed to {body})")
        };
        let line = format!(
            "  {:link_w$}  {:>+9.4} {:>+9.4} {:>+9.4}  {:>8.3}  {body}",
            frame.name, p.x, p.y, p.z, frame.link_mass
        );
        let _ = writeln!(s, "{}", line.trim_end());
    }
    let wheels: Vec<&str> = model
        .joints()
        .iter()
        .filter(|j| j.kind == JointKind::Continuous)
        .map(|j| j.name.as_str())
        .collect();
    if !wheels.is_empty() {
        let _ = writeln!(s);
        let _ = writeln!(s, "continuous joints (wheels): world spin axis and centre");
        for name in wheels {
            let id: JointId = model.joint_id(name).unwrap_or(JointId::new(0));
            let a = fk.joint_axis(id);
            let o = fk.joint_origin(id);
            let _ = writeln!(
                s,
                "  {name:name_w$}  axis ({:+.3}, {:+.3}, {:+.3})  centre ({:+.4}, {:+.4}, {:+.4}) m",
                a.x, a.y, a.z, o.x, o.y, o.z
            );
        }
    }
    s
}

/// `hylo inspect --robot FILE.toml [URDF]`: the description checked against its URDF, and what
/// the controller makes of it.
fn inspect_description(path: &Path, urdf: Option<&Path>) -> Result<String, String> {
    use crate::robots::{load, AnyRobot, RobotSpec};
    let spec = RobotSpec {
        description: Some(path.to_path_buf()),
        urdf: urdf.map(Path::to_path_buf),
    };
    let robot = load(&spec).map_err(|e| e.to_string())?;
    match &robot {
        AnyRobot::Generated(r) => describe(r, "generated (Pholus's fast path)"),
        AnyRobot::Runtime(r) => describe(r, "runtime URDF model"),
    }
}

fn describe<K: Kinematics + Clone>(
    r: &crate::robots::Robot<K>,
    kinematics: &str,
) -> Result<String, String> {
    use hylo_locomotion::controller::{Controller, ControllerSettings};
    let d = &r.resolved;
    let mut s = String::new();
    let _ = writeln!(s, "robot {} ({})", r.description.name, r.origin);
    let _ = writeln!(s, "URDF {} ({kinematics})", r.urdf.display());
    let _ = writeln!(
        s,
        "{} joints, mass {:.3} kg, pelvis frame `{}`, IMU frame `{}`",
        r.kin.dof(),
        r.kin.total_mass(),
        r.kin.frame_name(d.pelvis),
        r.kin.frame_name(d.imu)
    );
    let _ = writeln!(
        s,
        "wheels: radius {:.3} m, width {:.3} m",
        d.wheel_radius, d.wheel_width
    );
    let mut ws = r.kin.new_workspace();
    let fk = r
        .kin
        .forward_kinematics(&mut ws, &d.home)
        .map_err(|e| format!("home posture: {e}"))?;
    let hubs: Vec<_> = d
        .legs
        .iter()
        .map(|l| fk.frame_pose(l.hub).translation.vector)
        .collect();
    let n = hubs.len() as f64;
    let centroid = hubs.iter().fold(nalgebra::Vector3::zeros(), |a, h| a + h) / n;
    let ground = centroid.z - d.wheel_radius;
    let _ = writeln!(
        s,
        "home posture: pelvis {:.3} m, CoM {:.3} m above the ground; CoM {:+.3} m ahead of, {:+.3} m left of the wheels' centroid",
        -ground,
        fk.com().z - ground,
        fk.com().x - centroid.x,
        fk.com().y - centroid.y
    );
    let _ = writeln!(
        s,
        "{:<6} {:<16} {:<18} {:<20} {:>26} {:>18} {:>8}",
        "leg", "steering", "wheel", "hub frame", "hub at home (m)", "nominal foot", "off (mm)"
    );
    let mut worst: f64 = 0.0;
    for (i, l) in d.legs.iter().enumerate() {
        // The virtual centre starts at the pelvis (at the origin here).
        let h = hubs[i];
        let off = ((h.x - l.nominal_foot.x).powi(2) + (h.y - l.nominal_foot.y).powi(2)).sqrt();
        worst = worst.max(off);
        let steering = l
            .steering
            .map_or("fixed wheel".to_owned(), |j| r.kin.joint_name(j).to_owned());
        let _ = writeln!(
            s,
            "{:<6} {:<16} {:<18} {:<20} ({:+.3}, {:+.3}, {:+.3}) ({:+.3}, {:+.3}) {:>8.1}",
            l.name,
            steering,
            r.kin.joint_name(l.wheel),
            r.kin.frame_name(l.hub),
            hubs[i].x,
            hubs[i].y,
            hubs[i].z,
            l.nominal_foot.x,
            l.nominal_foot.y,
            1e3 * off
        );
    }
    if worst > 0.01 {
        let _ = writeln!(
            s,
            "warning: the nominal stance is {:.0} mm from the hubs of the home posture (relative to the pelvis)",
            1e3 * worst
        );
    }
    let m = r.planner_model().map_err(|e| e.to_string())?;
    let lim = &r.description.limits;
    for (name, v) in lim.named() {
        let _ = writeln!(s, "{name} = {v}");
    }
    let _ = writeln!(
        s,
        "planner: {} legs, lift sequence {:?}",
        m.n_legs(),
        d.lift_sequence
            .iter()
            .map(|&i| d.legs[i].name.as_str())
            .collect::<Vec<_>>()
    );
    Controller::new(r.kin.clone(), d.clone(), ControllerSettings::default())
        .map_err(|e| format!("the controller refuses the robot: {e}"))?;
    let _ = writeln!(s, "the controller builds for it");
    Ok(s)
}
