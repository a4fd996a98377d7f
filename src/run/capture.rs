//! What a 3D replay of a run needs beyond the trace (issue 20): the robot's collision primitives
//! and the scene once; at a fixed rate the measured and the commanded link poses and the plan's
//! ZMP over the horizon; at every tick the plan's ZMP, the support polygon and the measured
//! centre of pressure.
//! Captured during the run when [`RunOptions::replay`](super::RunOptions::replay) asks for it;
//! written to a recording by `hylo::replay` (feature `rerun`).

use hylo_dynamics::terrain::Obstacle;
use hylo_robot::Kinematics;
use hylo_sim::{ClosedLoop, RobotGeom, RobotPoser};
use nalgebra::{Isometry3, Vector2, Vector3};

/// How often to capture the link poses (the support and the trace's time series are captured
/// at every tick).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReplaySettings {
    /// Frames per second of simulated time of the 3D entities (bodies, ZMP, support polygon).
    pub rate: f64,
}

impl Default for ReplaySettings {
    fn default() -> Self {
        Self { rate: 25.0 }
    }
}

/// The fixed part of a replay: the robot's drawable links and their geometry, the scene.
#[derive(Clone, Debug)]
pub struct ReplayScene {
    /// Links that carry collision geometry: (link index, name), in link order.
    pub links: Vec<(usize, String)>,
    /// The root link (the pelvis), as an index into `links`.
    pub root: usize,
    /// The root link's name.
    pub root_name: String,
    /// Every collision primitive of the robot (its `link` is a link index of the simulation).
    pub geoms: Vec<RobotGeom>,
    /// The simulated obstacles and their names.
    pub obstacles: Vec<(String, Obstacle)>,
    /// Height of the ground (m).
    pub ground: f64,
}

/// One captured frame of the 3D entities.
#[derive(Clone, Debug)]
pub struct ReplayFrame {
    /// Simulated time (s).
    pub time: f64,
    /// World pose of every link of [`ReplayScene::links`], measured (ground truth).
    pub measured: Vec<Isometry3<f64>>,
    /// The same links at the configuration the whole-body IK commanded (controller's world).
    pub commanded: Vec<Isometry3<f64>>,
    /// The plan's ZMP over the MPC's horizon, knot 0 the tick's (paper Eq. 11), at the knots'
    /// support heights; empty on ticks without an MPC solution.
    pub zmp_horizon: Vec<Vector3<f64>>,
}

/// The support of one control tick.
#[derive(Clone, Debug)]
pub struct SupportSample {
    /// Simulated time (s).
    pub time: f64,
    /// The plan's ZMP at the tick (knot 0, paper Eq. 11), at its support height; `None` on
    /// ticks without an MPC solution.
    pub zmp: Option<Vector3<f64>>,
    /// The support polygon of the tick's knot (paper Eq. 13) at its support height; empty when
    /// no leg supports or the MPC did not run.
    pub polygon: Vec<Vector3<f64>>,
    /// The measured centre of pressure of the wheels, when a wheel carries load.
    pub centre_of_pressure: Option<Vector3<f64>>,
}

/// A run's replay data (see the module documentation).
pub struct ReplayCapture {
    /// The fixed part.
    pub scene: ReplayScene,
    /// The frames, in time order.
    pub frames: Vec<ReplayFrame>,
    /// The support of every tick, in time order.
    pub support: Vec<SupportSample>,
    poser: RobotPoser,
    every: usize,
}

impl std::fmt::Debug for ReplayCapture {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ReplayCapture")
            .field("scene", &self.scene)
            .field("frames", &self.frames.len())
            .field("every", &self.every)
            .finish_non_exhaustive()
    }
}

impl ReplayCapture {
    /// Sets up the capture of a closed loop about to run `ticks` ticks.
    pub fn new<K: Kinematics>(
        cl: &mut ClosedLoop<K>,
        settings: &ReplaySettings,
        ground: f64,
        ticks: usize,
    ) -> Self {
        let every = (1.0 / (settings.rate.max(1e-3) * cl.control_dt()))
            .round()
            .max(1.0) as usize;
        let obstacles = cl.world().to_vec();
        let sim = cl.sim();
        let geoms = sim.robot_geoms();
        let root_link = sim.root_link();
        let links: Vec<(usize, String)> = (0..sim.link_count())
            .filter(|&l| l == root_link || geoms.iter().any(|g| g.link == l))
            .map(|l| (l, sim.link_name(l).to_owned()))
            .collect();
        let root = links.iter().position(|(l, _)| *l == root_link).unwrap_or(0);
        let scene = ReplayScene {
            root,
            root_name: links[root].1.clone(),
            links,
            geoms,
            obstacles: obstacles
                .into_iter()
                .enumerate()
                .map(|(i, o)| (sim.obstacle_name(i).to_owned(), o))
                .collect(),
            ground,
        };
        Self {
            poser: sim.poser(),
            scene,
            frames: Vec::with_capacity(ticks / every + 1),
            support: Vec::with_capacity(ticks),
            every,
        }
    }

    /// Ticks between two frames.
    pub fn every(&self) -> usize {
        self.every
    }

    /// Captures tick `k`: its support, and on every [`Self::every`]-th tick (the first
    /// included) a frame.
    pub fn observe<K: Kinematics>(&mut self, k: usize, cl: &mut ClosedLoop<K>) {
        let time = cl.time();
        let mpc = cl
            .controller()
            .report()
            .mpc
            .is_some()
            .then(|| cl.controller().mpc());
        let (zmp_horizon, polygon) = mpc.map(plan_zmp_and_support).unwrap_or_default();
        let zmp = zmp_horizon.first().copied();
        let centre_of_pressure = cl.sim().center_of_pressure();
        self.support.push(SupportSample {
            time,
            zmp,
            polygon,
            centre_of_pressure,
        });
        if k % self.every != 0 {
            return;
        }
        let commanded = match self
            .poser
            .set_configuration(cl.controller().commanded_configuration())
        {
            Ok(()) => self.link_poses(|l| self.poser.link_pose(l)),
            Err(_) => Vec::new(),
        };
        let sim = cl.sim();
        let measured = self.link_poses(|l| sim.link_pose(l));
        self.frames.push(ReplayFrame {
            time,
            measured,
            commanded,
            zmp_horizon,
        });
    }

    fn link_poses(&self, pose: impl Fn(usize) -> Isometry3<f64>) -> Vec<Isometry3<f64>> {
        self.scene.links.iter().map(|(l, _)| pose(*l)).collect()
    }
}

/// The MPC's predicted ZMP over its horizon and the tick's support polygon, in 3D.
fn plan_zmp_and_support(
    mpc: &hylo_locomotion::com_mpc::ComMpc,
) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let ws = mpc.workspace();
    let report = ws.report();
    let heights = report.support_height();
    let lift = |p: &Vector2<f64>, z: f64| Vector3::new(p.x, p.y, z);
    let zmp = report
        .predicted_zmp()
        .iter()
        .zip(heights)
        .map(|(p, z)| lift(p, *z))
        .collect();
    let z0 = heights.first().copied().unwrap_or(0.0);
    let polygon = ws
        .support_polygon(0)
        .vertices()
        .iter()
        .map(|p| lift(p, z0))
        .collect();
    (zmp, polygon)
}
