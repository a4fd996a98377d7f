//! The simulator: a MuJoCo model of the robot in its scene, stepped with joint commands.

use crate::error::{InputError, SimError};
use crate::model::{self, GeomOwner, Layout, UrdfSource};
use crate::noise::Gaussian;
use crate::observation::{
    Contact, ContactPartner, GroundTruth, ImuReading, ObstacleFace, SensorReading, WheelContact,
};
use crate::scene::Scene;
use crate::settings::SimSettings;
use hylo_robot::Kinematics;
use mujoco_rs::prelude::*;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use std::path::Path;

/// What [`Sim::set_command`] did with a command.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
#[must_use]
pub struct CommandStatus {
    /// Joint position targets that were outside the joint range and were clamped to it.
    pub clamped_positions: usize,
    /// Wheel velocity targets beyond the URDF velocity limit, clamped to it.
    pub clamped_wheel_velocities: usize,
}

/// A MuJoCo simulation of a wheeled-legged robot on flat ground with box obstacles.
///
/// * Joints are driven like a real robot's: every non-wheel joint by a position servo with velocity
///   feed-forward and the URDF effort limit, every wheel by a velocity servo
///   ([`set_command`](Self::set_command)).
/// * [`sensors`](Self::sensors) is what the robot's computer reads (IMU, encoders); the
///   [`ground_truth`](Self::ground_truth), [`contacts`](Self::contacts) and
///   [`wheels`](Self::wheels) are for scoring.
/// * All observations describe the state at the *start* of the last [`step`](Self::step) (MuJoCo
///   computes sensors, contacts and forces before it integrates), at time
///   [`observation_time`](Self::observation_time) = `time() - timestep` after a step; each carries
///   its time. After [`reset`](Self::reset) they describe the reset state.
///
/// Set-up allocates; `set_command`, `step` and the observation calls do not.
///
/// ```
/// use hylo_robot::RobotModel;
/// use hylo_sim::{BoxObstacle, Scene, Sim, SimSettings};
/// let urdf = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../robot/urdf/pholus.urdf"));
/// let model = RobotModel::from_urdf_file(urdf)?; // the controller's joint order
/// let scene = Scene::with_obstacles(vec![BoxObstacle::on_ground("brick", 2.0, 0.2, 0.0, 1.2, 0.3, 0.15)]);
/// let mut sim = Sim::for_model(urdf, &model, &scene, &SimSettings::default())?;
/// // Hold the neutral pose and roll forward at 2 rad/s: position targets and velocity targets,
/// // both in the joint order (wheels read the velocity).
/// let position: Vec<f64> = sim.ground_truth().q[7..].to_vec();
/// let mut velocity = vec![0.0; sim.dof()];
/// for w in 0..sim.wheel_count() {
///     velocity[sim.wheel_joint(w)] = 2.0;
/// }
/// let _ = sim.set_command(&position, &velocity)?;
/// sim.step_n(1000); // 1 s at 1 kHz
/// let imu = &sim.sensors().imu; // what the robot's computer sees
/// assert!((imu.linear_acceleration.z - 9.81).abs() < 0.5);
/// let truth = sim.ground_truth(); // for scoring only
/// assert!(truth.q[0] > 0.05);
/// assert!(sim.wheels().iter().all(|w| w.in_contact));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Sim {
    data: MjData<Box<MjModel>>,
    layout: Layout,
    settings: SimSettings,
    ground_height: f64,
    mjcf: String,
    /// qpos/qvel of the observed state (before the last step's integration).
    obs_qpos: Vec<f64>,
    obs_qvel: Vec<f64>,
    obs_time: f64,
    /// Position targets and velocity feed-forwards of the last accepted command, joint order.
    cmd_position: Vec<f64>,
    cmd_velocity: Vec<f64>,
    /// Simulated time of the command in force (the wheels' angle targets advance from it).
    cmd_time: f64,
    noise: Gaussian,
    sensors: SensorReading,
    truth: GroundTruth,
    contacts: Vec<Contact>,
    contact_overflow: usize,
    wheels: Vec<WheelContact>,
    sensors_fresh: bool,
    truth_fresh: bool,
    contacts_fresh: bool,
    /// Sum of the accelerometer's specific force over the steps since the sensors were last
    /// read, and their count (the reading is their mean: see [`Sim::sensors`]), and the value of
    /// the last step (its state is the observed one: it counts toward the next reading).
    imu_acc_sum: Vector3<f64>,
    imu_steps: usize,
    imu_acc_last: Option<Vector3<f64>>,
    /// Whether the sensors were read since the sums last grew.
    imu_read: bool,
}

impl Sim {
    /// Builds the simulation of the robot in `urdf_path` in `scene`.
    ///
    /// `joint_order` names the URDF's movable joints in the order hylo-robot's model uses; every
    /// joint-indexed quantity (commands, encoders, ground-truth `q` and `v`) follows it. The robot
    /// starts at the neutral pose (all joints 0), standing on the floor at the origin
    /// ([`standing_height`](Self::standing_height)), at rest, holding that pose.
    ///
    /// # Errors
    /// [`SimError`]: unreadable or malformed URDF, a joint order that is not a permutation of the
    /// URDF's movable joints, bad settings or scene, or MuJoCo refusing the model.
    pub fn new(
        urdf_path: &Path,
        joint_order: &[&str],
        scene: &Scene,
        settings: &SimSettings,
    ) -> Result<Self, SimError> {
        Self::build(UrdfSource::File(urdf_path), joint_order, scene, settings)
    }

    /// As [`new`](Self::new), with the joint order of a hylo-robot model of the same URDF.
    ///
    /// # Errors
    /// As [`new`](Self::new).
    pub fn for_model<K: Kinematics>(
        urdf_path: &Path,
        model: &K,
        scene: &Scene,
        settings: &SimSettings,
    ) -> Result<Self, SimError> {
        let order: Vec<&str> = model.joint_names().collect();
        Self::new(urdf_path, &order, scene, settings)
    }

    /// As [`new`](Self::new), from URDF text (mesh files, if any, cannot be found).
    ///
    /// # Errors
    /// As [`new`](Self::new).
    pub fn from_urdf_str(
        urdf: &str,
        joint_order: &[&str],
        scene: &Scene,
        settings: &SimSettings,
    ) -> Result<Self, SimError> {
        Self::build(UrdfSource::Text(urdf), joint_order, scene, settings)
    }

    fn build(
        source: UrdfSource<'_>,
        joint_order: &[&str],
        scene: &Scene,
        settings: &SimSettings,
    ) -> Result<Self, SimError> {
        let (model, layout, mjcf) = model::build(source, joint_order, scene, settings)?;
        let nq = model.ffi().nq as usize;
        let nv = model.ffi().nv as usize;
        let dof = layout.joints.len();
        let nwheel = layout.wheels.len();
        let data = MjData::new(Box::new(model));
        let mut sim = Self {
            data,
            settings: settings.clone(),
            ground_height: scene.ground_height,
            mjcf,
            obs_qpos: vec![0.0; nq],
            obs_qvel: vec![0.0; nv],
            obs_time: 0.0,
            cmd_position: vec![0.0; dof],
            cmd_velocity: vec![0.0; dof],
            cmd_time: 0.0,
            noise: Gaussian::new(settings.seed),
            sensors: SensorReading {
                joint_position: vec![0.0; dof],
                joint_velocity: vec![0.0; dof],
                ..Default::default()
            },
            truth: GroundTruth {
                q: vec![0.0; 7 + dof],
                v: vec![0.0; 6 + dof],
                wheel_centers: vec![Vector3::zeros(); nwheel],
                ..Default::default()
            },
            contacts: Vec::with_capacity(settings.max_contacts),
            contact_overflow: 0,
            wheels: vec![WheelContact::default(); nwheel],
            sensors_fresh: false,
            truth_fresh: false,
            contacts_fresh: false,
            imu_acc_sum: Vector3::zeros(),
            imu_steps: 0,
            imu_acc_last: None,
            imu_read: false,
            layout,
        };
        let mut q = vec![0.0; 7 + dof];
        q[6] = 1.0;
        q[2] = sim
            .standing_height(&q)
            .expect("neutral configuration is valid");
        sim.reset(&q).expect("neutral configuration is valid");
        Ok(sim)
    }

    // ---------------------------------------------------------------------------------------
    // Dimensions and names
    // ---------------------------------------------------------------------------------------

    /// Number of actuated joints (wheels included).
    pub fn dof(&self) -> usize {
        self.layout.joints.len()
    }

    /// Joint names, in the joint order.
    pub fn joint_names(&self) -> impl ExactSizeIterator<Item = &str> {
        self.layout.joints.iter().map(|j| j.name.as_str())
    }

    /// Number of wheels.
    pub fn wheel_count(&self) -> usize {
        self.layout.wheels.len()
    }

    /// Index in the joint order of wheel `wheel`'s spin joint.
    pub fn wheel_joint(&self, wheel: usize) -> usize {
        self.layout.wheels[wheel].joint
    }

    /// Radius of wheel `wheel`, from its collision geometry, m.
    pub fn wheel_radius(&self, wheel: usize) -> f64 {
        self.layout.wheels[wheel].radius
    }

    /// Joint position range (lower, upper), rad; infinite for continuous joints.
    pub fn joint_range(&self, joint: usize) -> (f64, f64) {
        self.layout.joints[joint].range
    }

    /// Joint velocity limit of the URDF, rad/s (MuJoCo does not enforce it).
    pub fn joint_velocity_limit(&self, joint: usize) -> f64 {
        self.layout.joints[joint].velocity_limit
    }

    /// Joint effort (torque) limit of the URDF, N m; the servo saturates there.
    pub fn joint_effort_limit(&self, joint: usize) -> f64 {
        self.layout.joints[joint].effort_limit
    }

    /// Servo gains of joint `joint`: (stiffness N m/rad, damping N m s/rad); for a wheel (0, kv).
    pub fn servo_gains(&self, joint: usize) -> (f64, f64) {
        let j = &self.layout.joints[joint];
        (j.kp, j.kv)
    }

    /// Name of a MuJoCo geom: `<link>/<k>` (k-th collision element of the link), `floor`, or the
    /// obstacle's name.
    pub fn geom_name(&self, geom: usize) -> &str {
        &self.layout.geom_names[geom]
    }

    /// Name of a robot link by its index (as in [`Contact::link`]).
    pub fn link_name(&self, link: usize) -> &str {
        &self.layout.link_names[link]
    }

    /// Name of obstacle `index` of the scene.
    pub fn obstacle_name(&self, index: usize) -> &str {
        &self.layout.obstacle_names[index]
    }

    /// The URDF link whose frame the IMU reports (`SimSettings::imu_link`, or the root link when
    /// the URDF has no such link).
    pub fn imu_link(&self) -> &str {
        &self.layout.imu_link
    }

    /// The settings the simulation was built with.
    pub fn settings(&self) -> &SimSettings {
        &self.settings
    }

    /// The generated model as MJCF text: save it and open it in MuJoCo's viewer (`simulate`) to
    /// look at the robot, its collision geometry and the scene.
    pub fn mjcf(&self) -> &str {
        &self.mjcf
    }

    /// The compiled MuJoCo model (read-only), for anything this API does not cover.
    pub fn mj_model(&self) -> &MjModel {
        self.data.model()
    }

    /// The MuJoCo data (read-only).
    pub fn mj_data(&self) -> &MjData<Box<MjModel>> {
        &self.data
    }

    // ---------------------------------------------------------------------------------------
    // State
    // ---------------------------------------------------------------------------------------

    /// Simulation time, s.
    pub fn time(&self) -> f64 {
        self.data.time()
    }

    /// Time of the state the observations describe, s.
    pub fn observation_time(&self) -> f64 {
        self.obs_time
    }

    /// Physics time step, s.
    pub fn timestep(&self) -> f64 {
        self.data.model().opt().timestep
    }

    /// Base height that puts the lowest wheel rim point of configuration `q` (hylo convention) on
    /// the floor (at the scene's ground height), just touching; `q[2]` is ignored.
    ///
    /// # Errors
    /// [`InputError`] for a `q` of the wrong length, non-finite or with a non-unit quaternion.
    pub fn standing_height(&self, q: &[f64]) -> Result<f64, InputError> {
        self.check_q(q)?;
        // Kinematics in a scratch copy of the data, so the simulation state is untouched.
        let model = self.data.model();
        let mut scratch = MjData::new(model);
        let l = &self.layout;
        write_q(l, scratch.qpos_mut(), q);
        scratch.qpos_mut()[l.root_qpos + 2] = 0.0;
        scratch.kinematics();
        let mut lowest = f64::INFINITY;
        for w in &l.wheels {
            let c = scratch.xanchor()[w.mj_joint];
            let a = scratch.xaxis()[w.mj_joint];
            // Lowest rim point of a disc of radius r about the unit axis a: z_c - r sqrt(1 - a_z^2).
            lowest = lowest.min(c[2] - w.radius * (1.0 - a[2] * a[2]).max(0.0).sqrt());
        }
        Ok(if lowest.is_finite() {
            self.ground_height - lowest
        } else {
            q[2]
        })
    }

    /// Puts the robot at configuration `q` (hylo convention), at rest, holding it (position targets
    /// = `q`'s joints, wheel velocities 0), at time 0.
    ///
    /// # Errors
    /// [`InputError`] for a `q` of the wrong length, non-finite or with a non-unit quaternion.
    pub fn reset(&mut self, q: &[f64]) -> Result<(), InputError> {
        let v = vec![0.0; 6 + self.dof()];
        self.set_state(q, &v)?;
        self.data.set_time(0.0);
        self.obs_time = 0.0;
        let hold: Vec<f64> = q[7..].to_vec();
        let zero = vec![0.0; self.dof()];
        let _ = self.set_command(&hold, &zero)?;
        Ok(())
    }

    /// Sets position and velocity (hylo convention), keeping time and command.
    ///
    /// # Errors
    /// [`InputError`] for bad lengths, non-finite entries or a non-unit quaternion; nothing changes.
    pub fn set_state(&mut self, q: &[f64], v: &[f64]) -> Result<(), InputError> {
        self.check_q(q)?;
        check_finite("v", v, 6 + self.dof())?;
        self.write_q(q);
        let l = &self.layout;
        let qvel = self.data.qvel_mut();
        qvel.fill(0.0);
        // MuJoCo's free joint: linear velocity in the world frame, angular in the body frame.
        let rot = UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]));
        let w_body = rot.inverse() * Vector3::new(v[3], v[4], v[5]);
        qvel[l.root_dof..l.root_dof + 3].copy_from_slice(&v[0..3]);
        qvel[l.root_dof + 3..l.root_dof + 6].copy_from_slice(w_body.as_slice());
        for (i, j) in l.joints.iter().enumerate() {
            qvel[j.dof_adr] = v[6 + i];
        }
        self.data.forward();
        self.snapshot();
        self.obs_time = self.data.time();
        Ok(())
    }

    fn check_q(&self, q: &[f64]) -> Result<(), InputError> {
        check_q(q, self.dof())
    }

    fn write_q(&mut self, q: &[f64]) {
        write_q(&self.layout, self.data.qpos_mut(), q);
    }

    fn snapshot(&mut self) {
        self.obs_qpos.copy_from_slice(self.data.qpos());
        self.obs_qvel.copy_from_slice(self.data.qvel());
        // a state set from outside: no steps to average yet
        self.imu_acc_sum = Vector3::zeros();
        self.imu_steps = 0;
        self.imu_acc_last = None;
        self.imu_read = false;
        self.sensors_fresh = false;
        self.truth_fresh = false;
        self.contacts_fresh = false;
    }

    // ---------------------------------------------------------------------------------------
    // Command and step
    // ---------------------------------------------------------------------------------------

    /// Sets the joint command held until the next call: for every non-wheel joint a position
    /// target `position[i]` (rad) with velocity feed-forward `velocity[i]` (rad/s); for every wheel
    /// a spin-rate target `velocity[i]` (`position[i]` is ignored). Both slices are in the joint
    /// order, of length [`dof`](Self::dof).
    ///
    /// A joint servo applies $\tau = \mathrm{clamp}(k_p(q_{ref} - q) + k_d(\dot q_{ref} - \dot q),
    /// \pm\tau_{max})$ (written to MuJoCo's position actuator as the control
    /// $q_{ref} + (k_d/k_p)\dot q_{ref}$, which keeps the servo implicit in the integrator); a wheel
    /// servo tracks its rate $\omega_{ref}$ and the angle $\theta_{ref}$ = commanded position
    /// advanced at $\omega_{ref}$ (see [`WheelServo`](crate::WheelServo)).
    ///
    /// Targets outside the joint range are clamped to it and wheel rates beyond the URDF velocity
    /// limit to that limit, as a drive would; the status counts them.
    ///
    /// # Errors
    /// [`InputError`] for a wrong length or a non-finite entry; the previous command stays.
    ///
    /// # Allocation
    /// None.
    pub fn set_command(
        &mut self,
        position: &[f64],
        velocity: &[f64],
    ) -> Result<CommandStatus, InputError> {
        self.command_servos(position, velocity, None)
    }

    /// [`set_command`](Self::set_command) with a torque feed-forward `effort[i]` (N m, joint order)
    /// on every non-wheel joint's servo: $\tau = \mathrm{clamp}(k_p(q_{ref} - q) + k_d(\dot q_{ref} -
    /// \dot q) + \tau_{ff}, \pm\tau_{max})$, the joint-impedance command of a legged robot's
    /// drives (written to MuJoCo's position actuator as the control $q_{ref} + (k_d \dot q_{ref} +
    /// \tau_{ff})/k_p$). Wheels ignore it.
    ///
    /// # Errors
    /// [`InputError`] for a wrong length or a non-finite entry; the previous command stays.
    ///
    /// # Allocation
    /// None.
    pub fn set_command_with_effort(
        &mut self,
        position: &[f64],
        velocity: &[f64],
        effort: &[f64],
    ) -> Result<CommandStatus, InputError> {
        self.command_servos(position, velocity, Some(effort))
    }

    fn command_servos(
        &mut self,
        position: &[f64],
        velocity: &[f64],
        effort: Option<&[f64]>,
    ) -> Result<CommandStatus, InputError> {
        let dof = self.dof();
        check_finite("position", position, dof)?;
        check_finite("velocity", velocity, dof)?;
        if let Some(e) = effort {
            check_finite("effort", e, dof)?;
        }
        let mut status = CommandStatus::default();
        let ctrl = self.data.ctrl_mut();
        for (i, j) in self.layout.joints.iter().enumerate() {
            if j.wheel.is_some() {
                let lim = j.velocity_limit;
                let w = velocity[i].clamp(-lim, lim);
                if w != velocity[i] {
                    status.clamped_wheel_velocities += 1;
                }
                self.cmd_position[i] = position[i];
                self.cmd_velocity[i] = w;
                ctrl[j.actuator] = w;
            } else {
                let p = position[i].clamp(j.range.0, j.range.1);
                if p != position[i] {
                    status.clamped_positions += 1;
                }
                self.cmd_position[i] = p;
                self.cmd_velocity[i] = velocity[i];
                let tau = effort.map_or(0.0, |e| e[i]);
                ctrl[j.actuator] = p + (j.kv * velocity[i] + tau) / j.kp;
            }
        }
        self.cmd_time = self.data.time();
        self.update_wheel_servos();
        Ok(status)
    }

    /// The wheels' controls for this instant: rate target plus the angle term of [`WheelServo`].
    fn update_wheel_servos(&mut self) {
        let ws = &self.settings.wheel_servo;
        if ws.kp == 0.0 {
            return;
        }
        let (gain, emax) = (ws.kp / ws.kv, ws.max_angle_error);
        let elapsed = self.data.time() - self.cmd_time;
        let n = self.layout.joints.len();
        for i in 0..n {
            let j = &self.layout.joints[i];
            if j.wheel.is_none() {
                continue;
            }
            let target = self.cmd_position[i] + self.cmd_velocity[i] * elapsed;
            let err = (target - self.data.qpos()[j.qpos_adr]).clamp(-emax, emax);
            let act = j.actuator;
            let w = self.cmd_velocity[i];
            self.data.ctrl_mut()[act] = w + gain * err;
        }
    }

    /// The command in force: (position targets, velocity targets), joint order, after clamping.
    pub fn command(&self) -> (&[f64], &[f64]) {
        (&self.cmd_position, &self.cmd_velocity)
    }

    /// Advances the physics by one time step with the command in force.
    ///
    /// # Allocation
    /// None.
    pub fn step(&mut self) {
        // mj_step computes sensors, contacts and forces at the state it starts from, then
        // integrates; that state is the observed one.
        self.obs_time = self.data.time();
        self.obs_qpos.copy_from_slice(self.data.qpos());
        self.obs_qvel.copy_from_slice(self.data.qvel());
        self.update_wheel_servos();
        self.data.step();
        // The sensors of the state the step started from, the observed one. The reading at
        // observation k averages the steps that integrated the velocity from the previous
        // reading's state to k: those that started at k_prev..k-1.
        if self.imu_read {
            self.imu_acc_sum = Vector3::zeros();
            self.imu_steps = 0;
            self.imu_read = false;
        }
        if let Some(a) = self.imu_acc_last {
            self.imu_acc_sum += a;
            self.imu_steps += 1;
        }
        let adr = self.layout.imu_acc_adr;
        let a = &self.data.sensordata()[adr..adr + 3];
        self.imu_acc_last = Some(Vector3::new(a[0], a[1], a[2]));
        self.sensors_fresh = false;
        self.truth_fresh = false;
        self.contacts_fresh = false;
    }

    /// Applies `force` (world frame, N) at the robot's root body's centre of mass from the next
    /// step on, until changed (zero releases it): a push, unseen by the controller but for its
    /// effect on the sensors.
    ///
    /// # Errors
    /// [`InputError::NonFinite`] for a force with NaN or infinity; nothing is changed then.
    pub fn set_base_force(&mut self, force: Vector3<f64>) -> Result<(), InputError> {
        if let Some(index) = force.iter().position(|v| !v.is_finite()) {
            return Err(InputError::NonFinite {
                what: "base force",
                index,
            });
        }
        let b = self.layout.root_body;
        let w = &mut self.data.xfrc_applied_mut()[b];
        w[..3].copy_from_slice(force.as_slice());
        w[3..].fill(0.0);
        Ok(())
    }

    /// Advances by `n` time steps.
    pub fn step_n(&mut self, n: usize) {
        for _ in 0..n {
            self.step();
        }
    }

    // ---------------------------------------------------------------------------------------
    // Observations
    // ---------------------------------------------------------------------------------------

    /// The robot's sensor reading at [`observation_time`](Self::observation_time): IMU and joint
    /// encoders, with the configured noise (drawn once per step, so repeated calls agree).
    ///
    /// The accelerometer reports the mean specific force over the physics steps from the previous
    /// reading's state to this one (the velocity increment over the interval, as an IMU's
    /// anti-aliasing filter and a delta-velocity output give): sampled once per control tick, the stiff contacts of four
    /// wheels on the ground make its instantaneous value ring, and the samples aliased into biases
    /// of 1-4 m/s² for seconds (the estimator's velocity then lagged by 0.2 m/s, enough to topple
    /// the bound on its front axle). Orientation and gyro are the instantaneous values.
    ///
    /// # Allocation
    /// None.
    pub fn sensors(&mut self) -> &SensorReading {
        if !self.sensors_fresh {
            self.update_sensors();
            self.sensors_fresh = true;
        }
        &self.sensors
    }

    fn update_sensors(&mut self) {
        let l = &self.layout;
        let n = &self.settings.noise;
        let sd = self.data.sensordata();
        let q = &sd[l.imu_quat_adr..l.imu_quat_adr + 4];
        let mut orientation =
            UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]));
        let g = &sd[l.imu_gyro_adr..l.imu_gyro_adr + 3];
        let a = &sd[l.imu_acc_adr..l.imu_acc_adr + 3];
        let mut gyro = Vector3::new(g[0], g[1], g[2]);
        // the accelerometer's mean over the steps since the last reading (see `Sim::sensors`)
        let mut acc = if self.imu_steps > 0 {
            self.imu_acc_sum / self.imu_steps as f64
        } else {
            Vector3::new(a[0], a[1], a[2])
        };
        self.imu_read = true;
        if n.orientation > 0.0 {
            let e = Vector3::new(
                self.noise.sample(),
                self.noise.sample(),
                self.noise.sample(),
            ) * n.orientation;
            orientation = UnitQuaternion::from_scaled_axis(e) * orientation;
        }
        for k in 0..3 {
            gyro[k] += n.angular_velocity * self.noise.sample();
            acc[k] += n.linear_acceleration * self.noise.sample();
        }
        self.sensors.imu = ImuReading {
            orientation,
            angular_velocity: gyro,
            linear_acceleration: acc,
        };
        // An encoder of b bits per turn reports multiples of 2π / 2^b.
        let step = self
            .settings
            .encoder_bits
            .map(|b| std::f64::consts::TAU / f64::from(1u32 << b.min(31)));
        for (i, j) in l.joints.iter().enumerate() {
            let q = self.obs_qpos[j.qpos_adr] + n.joint_position * self.noise.sample();
            self.sensors.joint_position[i] = step.map_or(q, |s| (q / s).round() * s);
            self.sensors.joint_velocity[i] =
                self.obs_qvel[j.dof_adr] + n.joint_velocity * self.noise.sample();
        }
        self.sensors.time = self.obs_time;
    }

    /// The true state at [`observation_time`](Self::observation_time), in hylo's conventions. For
    /// scoring only.
    ///
    /// # Allocation
    /// None.
    pub fn ground_truth(&mut self) -> &GroundTruth {
        if !self.truth_fresh {
            self.update_truth();
            self.truth_fresh = true;
        }
        &self.truth
    }

    fn update_truth(&mut self) {
        self.data.subtree_vel();
        let l = &self.layout;
        let (qp, qv) = (&self.obs_qpos, &self.obs_qvel);
        let t = &mut self.truth;
        let r = l.root_qpos;
        let rot = UnitQuaternion::from_quaternion(Quaternion::new(
            qp[r + 3],
            qp[r + 4],
            qp[r + 5],
            qp[r + 6],
        ));
        t.q[0..3].copy_from_slice(&qp[r..r + 3]);
        t.q[3] = rot.i;
        t.q[4] = rot.j;
        t.q[5] = rot.k;
        t.q[6] = rot.w;
        let d = l.root_dof;
        t.v[0..3].copy_from_slice(&qv[d..d + 3]);
        let w_world = rot * Vector3::new(qv[d + 3], qv[d + 4], qv[d + 5]);
        t.v[3..6].copy_from_slice(w_world.as_slice());
        for (i, j) in l.joints.iter().enumerate() {
            t.q[7 + i] = qp[j.qpos_adr];
            t.v[6 + i] = qv[j.dof_adr];
        }
        t.base = Isometry3::from_parts(Translation3::new(qp[r], qp[r + 1], qp[r + 2]), rot);
        let c = self.data.subtree_com()[l.root_body];
        t.com = Vector3::new(c[0], c[1], c[2]);
        let cv = self.data.subtree_linvel()[l.root_body];
        t.com_velocity = Vector3::new(cv[0], cv[1], cv[2]);
        for (k, w) in l.wheels.iter().enumerate() {
            let a = self.data.xanchor()[w.mj_joint];
            t.wheel_centers[k] = Vector3::new(a[0], a[1], a[2]);
        }
        t.time = self.obs_time;
    }

    /// Every contact between a robot geom and anything else at
    /// [`observation_time`](Self::observation_time).
    ///
    /// # Allocation
    /// None (at most `SimSettings::max_contacts`; see [`contact_overflow`](Self::contact_overflow)).
    pub fn contacts(&mut self) -> &[Contact] {
        self.update_contacts();
        &self.contacts
    }

    /// Contacts left out of [`contacts`](Self::contacts) because the buffer was full.
    pub fn contact_overflow(&mut self) -> usize {
        self.update_contacts();
        self.contact_overflow
    }

    /// Per-wheel contact and slip at [`observation_time`](Self::observation_time), in wheel order.
    ///
    /// # Allocation
    /// None.
    pub fn wheels(&mut self) -> &[WheelContact] {
        self.update_contacts();
        &self.wheels
    }

    fn update_contacts(&mut self) {
        if self.contacts_fresh {
            return;
        }
        self.contacts_fresh = true;
        self.contacts.clear();
        self.contact_overflow = 0;
        let ncon = self.data.ncon() as usize;
        for i in 0..ncon {
            let c = &self.data.contact()[i];
            if c.exclude != 0 {
                continue;
            }
            let (g1, g2) = (c.geom1 as usize, c.geom2 as usize);
            let (o1, o2) = (self.layout.geom_owner[g1], self.layout.geom_owner[g2]);
            // Robot geom and its partner; the MuJoCo normal points from geom1 to geom2.
            let (robot, partner_geom, sign) = match (o1, o2) {
                (_, GeomOwner::Robot { .. }) => (g2, g1, 1.0),
                (GeomOwner::Robot { .. }, _) => (g1, g2, -1.0),
                _ => continue,
            };
            let GeomOwner::Robot { link, wheel } = self.layout.geom_owner[robot] else {
                continue;
            };
            let normal = sign * Vector3::new(c.frame[0], c.frame[1], c.frame[2]);
            let position = Vector3::new(c.pos[0], c.pos[1], c.pos[2]);
            let partner = match self.layout.geom_owner[partner_geom] {
                GeomOwner::Floor => ContactPartner::Floor,
                GeomOwner::Obstacle(index) => {
                    let m = self.data.geom_xmat()[partner_geom];
                    // Box z axis in the world: third column of the row-major rotation.
                    let z = Vector3::new(m[2], m[5], m[8]);
                    let cos = normal.dot(&z);
                    let face = if cos > std::f64::consts::FRAC_1_SQRT_2 {
                        ObstacleFace::Top
                    } else if cos < -std::f64::consts::FRAC_1_SQRT_2 {
                        ObstacleFace::Bottom
                    } else {
                        ObstacleFace::Side
                    };
                    ContactPartner::Obstacle { index, face }
                }
                GeomOwner::Robot { .. } => ContactPartner::Robot { geom: partner_geom },
            };
            let normal_force = self.data.contact_force(i)[0];
            let contact = Contact {
                geom: robot,
                link,
                wheel,
                partner,
                position,
                normal,
                depth: -c.dist,
                normal_force,
            };
            if self.contacts.len() < self.contacts.capacity() {
                self.contacts.push(contact);
            } else {
                self.contact_overflow += 1;
            }
        }
        self.update_wheels();
    }

    fn update_wheels(&mut self) {
        for (k, slot) in self.layout.wheels.iter().enumerate() {
            let mut w = WheelContact::default();
            let mut force_sum = 0.0;
            let mut best_force = f64::NEG_INFINITY;
            let mut p_mean = Vector3::zeros();
            let mut n_mean = Vector3::zeros();
            let mut p_weighted = Vector3::zeros();
            let mut n_weighted = Vector3::zeros();
            for c in self.contacts.iter().filter(|c| c.wheel == Some(k)) {
                w.points += 1;
                p_mean += c.position;
                n_mean += c.normal;
                let f = c.normal_force.max(0.0);
                force_sum += f;
                p_weighted += f * c.position;
                n_weighted += f * c.normal;
                if c.normal_force > best_force {
                    best_force = c.normal_force;
                    w.partner = Some(c.partner);
                }
            }
            let spin = self.obs_qvel[self.layout.joints[slot.joint].dof_adr];
            w.rolling_speed = spin * slot.radius;
            if w.points > 0 {
                w.in_contact = true;
                w.normal_force = force_sum;
                let (p, n) = if force_sum > 0.0 {
                    (p_weighted / force_sum, n_weighted)
                } else {
                    (p_mean / w.points as f64, n_mean)
                };
                let n = n.try_normalize(1e-12).unwrap_or_else(Vector3::z);
                w.position = p;
                w.normal = n;
                // Velocity of the wheel's material point at p: v_o + omega x (p - o), with the
                // body frame origin o (MuJoCo's object velocity, world orientation, [rot; lin]).
                let vel = self
                    .data
                    .object_velocity(MjtObjBase::mjOBJ_XBODY, slot.body, false);
                let omega = Vector3::new(vel[0], vel[1], vel[2]);
                let v_o = Vector3::new(vel[3], vel[4], vel[5]);
                let o = self.data.xpos()[slot.body];
                let v_p = v_o + omega.cross(&(p - Vector3::new(o[0], o[1], o[2])));
                let a = self.data.xaxis()[slot.mj_joint];
                let axis = Vector3::new(a[0], a[1], a[2]);
                if let Some(forward) = axis.cross(&n).try_normalize(1e-9) {
                    let lateral = n.cross(&forward);
                    w.slip_longitudinal = v_p.dot(&forward);
                    w.slip_lateral = v_p.dot(&lateral);
                }
            }
            self.wheels[k] = w;
        }
    }

    /// The measured centre of pressure of the wheels' ground contacts (the ZMP the robot realises):
    /// $\sum_i f_i p_i / \sum_i f_i$ over the wheel contact points $p_i$ with normal forces
    /// $f_i$, world frame, m; `None` when no wheel carries load.
    ///
    /// # Allocation
    /// None.
    pub fn center_of_pressure(&mut self) -> Option<Vector3<f64>> {
        self.update_contacts();
        let (mut sum_f, mut sum_fp) = (0.0, Vector3::zeros());
        for w in self
            .wheels
            .iter()
            .filter(|w| w.in_contact && w.normal_force > 0.0)
        {
            sum_f += w.normal_force;
            sum_fp += w.normal_force * w.position;
        }
        (sum_f > 0.0).then(|| sum_fp / sum_f)
    }

    /// Number of robot links (MuJoCo bodies, index 0 the world).
    pub fn link_count(&self) -> usize {
        self.layout.link_names.len()
    }

    /// The root link (the floating base, the pelvis), as a link index.
    pub fn root_link(&self) -> usize {
        self.layout.root_body
    }

    /// The robot's collision primitives, as simulated (the description's wheel size, the
    /// skeleton of a mesh-free URDF included).
    pub fn robot_geoms(&self) -> Vec<crate::RobotGeom> {
        crate::geometry::robot_geoms(self.data.model(), &self.layout)
    }

    /// The robot's links at configurations other than the simulated one (a copy of the model).
    pub fn poser(&self) -> crate::RobotPoser {
        crate::RobotPoser::new(self.data.model(), &self.layout)
    }

    /// Index of a robot link (a MuJoCo body) by URDF link name.
    pub fn link_id(&self, name: &str) -> Option<usize> {
        self.layout.link_names.iter().position(|n| n == name)
    }

    /// World pose of link `link` (`world_from_link`) at the observation time.
    ///
    /// # Panics
    /// If `link` is not a link index.
    pub fn link_pose(&self, link: usize) -> Isometry3<f64> {
        crate::geometry::body_pose(&self.data, link)
    }

    /// World-frame velocity of link `link` at its origin: (linear, angular), at the observation
    /// time.
    ///
    /// # Panics
    /// If `link` is not a link index.
    pub fn link_velocity(&self, link: usize) -> (Vector3<f64>, Vector3<f64>) {
        // MuJoCo's object velocity: [angular; linear], world orientation, at the body frame origin.
        let v = self
            .data
            .object_velocity(MjtObjBase::mjOBJ_XBODY, link, false);
        (
            Vector3::new(v[3], v[4], v[5]),
            Vector3::new(v[0], v[1], v[2]),
        )
    }

    /// A one-line description of a contact for reports, e.g.
    /// `wheel_link_lf/0 (wheel 0) on the top of obstacle brick`.
    pub fn describe(&self, c: &Contact) -> String {
        let robot = match c.wheel {
            Some(w) => format!("{} (wheel {w})", self.geom_name(c.geom)),
            None => self.geom_name(c.geom).to_owned(),
        };
        let partner = match c.partner {
            ContactPartner::Floor => "the floor".to_owned(),
            ContactPartner::Obstacle { index, face } => {
                let face = match face {
                    ObstacleFace::Top => "top",
                    ObstacleFace::Side => "side",
                    ObstacleFace::Bottom => "bottom",
                };
                format!(
                    "the {face} of obstacle {index} ({})",
                    self.obstacle_name(index)
                )
            }
            ContactPartner::Robot { geom } => self.geom_name(geom).to_owned(),
        };
        format!("{robot} on {partner}")
    }
}

/// Writes a hylo configuration into MuJoCo's qpos.
/// Checks a configuration (hylo convention) of a robot of `dof` joints.
pub(crate) fn check_q(q: &[f64], dof: usize) -> Result<(), InputError> {
    check_finite("q", q, 7 + dof)?;
    let n = (q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]).sqrt();
    if (n - 1.0).abs() > 1e-6 {
        return Err(InputError::NotUnitQuaternion);
    }
    Ok(())
}

/// Writes a configuration (hylo convention) into MuJoCo's `qpos`.
pub(crate) fn write_q(l: &Layout, qpos: &mut [f64], q: &[f64]) {
    qpos[l.root_qpos..l.root_qpos + 3].copy_from_slice(&q[0..3]);
    // hylo (x, y, z, w) -> MuJoCo (w, x, y, z).
    qpos[l.root_qpos + 3] = q[6];
    qpos[l.root_qpos + 4] = q[3];
    qpos[l.root_qpos + 5] = q[4];
    qpos[l.root_qpos + 6] = q[5];
    for (i, j) in l.joints.iter().enumerate() {
        qpos[j.qpos_adr] = q[7 + i];
    }
}

fn check_finite(what: &'static str, x: &[f64], expected: usize) -> Result<(), InputError> {
    if x.len() != expected {
        return Err(InputError::Length {
            what,
            expected,
            given: x.len(),
        });
    }
    if let Some(index) = x.iter().position(|v| !v.is_finite()) {
        return Err(InputError::NonFinite { what, index });
    }
    Ok(())
}
