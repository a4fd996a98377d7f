//! Kinematics latency on Pholus, generated (build-time analytic code) vs runtime (any URDF):
//! the controller's per-tick bundle = forward kinematics + the Jacobians of the six frames
//! (pelvis, torso, four wheel hubs) + the CoM Jacobian. Target for the generated path: ≤ 3 µs.
//!
//! `cargo bench --bench kinematics` (add `-- bundle` for the bundle only). The runtime model is also
//! timed on the 41-DoF Centauro of `../shared/robots` when that folder is present (Pinocchio, C++
//! -O3, takes about 6.5 µs for this bundle on it).

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion};
use hylo::robot::{
    neutral_configuration, FrameId, Kinematics, PholusModel, Placements, RobotModel,
};
use nalgebra::{DMatrix, DVector};

const FRAMES: [&str; 6] = [
    "pelvis",
    "torso",
    "wheel_hub_lf",
    "wheel_hub_rf",
    "wheel_hub_lh",
    "wheel_hub_rh",
];

/// Model, workspace, configuration and output buffers, built outside the timed closures.
struct Fixture<K: Kinematics> {
    model: K,
    ws: K::Workspace,
    q: DVector<f64>,
    frames: Vec<FrameId>,
    jacobians: Vec<DMatrix<f64>>,
    com_jacobian: DMatrix<f64>,
}

impl<K: Kinematics> Fixture<K> {
    fn new(model: K, frames: &[&str]) -> Self {
        let ws = model.new_workspace();
        let mut q = DVector::zeros(model.nq());
        neutral_configuration(&model, q.as_mut_slice());
        // A generic configuration: every joint a little off zero, the base turned.
        for i in 7..model.nq() {
            q[i] = 0.1 + 0.01 * i as f64;
        }
        let quat = nalgebra::Vector4::new(0.05, 0.02, 0.15, 0.98).normalize();
        q.rows_mut(3, 4).copy_from(&quat);
        let frames: Vec<FrameId> = frames
            .iter()
            .map(|f| model.frame_id(f).expect("frame"))
            .collect();
        let nv = model.nv();
        Fixture {
            model,
            ws,
            q,
            jacobians: vec![DMatrix::zeros(6, nv); frames.len()],
            frames,
            com_jacobian: DMatrix::zeros(3, nv),
        }
    }

    fn forward_kinematics(&mut self) {
        let fk = self
            .model
            .forward_kinematics(&mut self.ws, black_box(self.q.as_slice()))
            .unwrap();
        black_box(fk.com());
    }

    fn bundle(&mut self) {
        let fk = self
            .model
            .forward_kinematics(&mut self.ws, black_box(self.q.as_slice()))
            .unwrap();
        for (f, j) in self.frames.iter().zip(self.jacobians.iter_mut()) {
            fk.frame_jacobian(*f, j.as_view_mut());
        }
        fk.com_jacobian(self.com_jacobian.as_view_mut());
        black_box((&self.jacobians, &self.com_jacobian));
    }
}

fn pholus_urdf() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.urdf")
}

fn kinematics(c: &mut Criterion) {
    let mut generated = Fixture::new(PholusModel, &FRAMES);
    let mut runtime = Fixture::new(RobotModel::from_urdf_file(pholus_urdf()).unwrap(), &FRAMES);

    let mut group = c.benchmark_group("pholus");
    group.bench_function("bundle/generated", |b| b.iter(|| generated.bundle()));
    group.bench_function("bundle/runtime", |b| b.iter(|| runtime.bundle()));
    group.bench_function("forward_kinematics/generated", |b| {
        b.iter(|| generated.forward_kinematics())
    });
    group.bench_function("forward_kinematics/runtime", |b| {
        b.iter(|| runtime.forward_kinematics())
    });
    group.finish();

    let centauro = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../shared/robots/centauro2019_41dof.urdf");
    if let Ok(model) = RobotModel::from_urdf_file(&centauro) {
        let frames = [
            "pelvis", "torso_2", "wheel_1", "wheel_2", "wheel_3", "wheel_4",
        ];
        let mut fixture = Fixture::new(model, &frames);
        c.bench_function("centauro/bundle/runtime", |b| b.iter(|| fixture.bundle()));
    } else {
        eprintln!(
            "centauro benchmark skipped: {} not found",
            centauro.display()
        );
    }
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
