//! Cost of one physics step of Pholus (41 joints, 4 wheels) and of reading every observation.
//!
//! `cargo bench -p hylo-sim --bench physics`. Real-time factor = timestep / step cost.

use criterion::{criterion_group, criterion_main, Criterion};
use hylo_robot::RobotModel;
use hylo_sim::{Scene, Sim, SimSettings};
use std::hint::black_box;
use std::path::PathBuf;

fn pholus(settings: &SimSettings) -> Sim {
    let urdf = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.urdf");
    let model = RobotModel::from_urdf_file(&urdf).expect("Pholus loads");
    Sim::for_model(&urdf, &model, &Scene::flat(), settings).expect("Pholus loads in MuJoCo")
}

/// A simulation driving forward at 0.3 m/s, settled.
fn driving(settings: &SimSettings) -> Sim {
    let mut sim = pholus(settings);
    let hold: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let mut vel = vec![0.0; sim.dof()];
    for w in 0..sim.wheel_count() {
        vel[sim.wheel_joint(w)] = 0.3 / sim.wheel_radius(w);
    }
    let _ = sim.set_command(&hold, &vel).expect("valid command");
    sim.step_n(500);
    sim
}

fn bench(c: &mut Criterion) {
    let settings = SimSettings::default();
    let mut sim = pholus(&settings);
    c.bench_function("physics step, standing", |b| b.iter(|| sim.step()));

    let mut sim = driving(&settings);
    c.bench_function("physics step, driving", |b| b.iter(|| sim.step()));

    let mut sim = driving(&SimSettings {
        noise: hylo_sim::SensorNoise::typical(),
        ..settings.clone()
    });
    c.bench_function("observe (sensors, truth, contacts, wheels)", |b| {
        b.iter(|| {
            sim.step();
            black_box(sim.sensors().imu.linear_acceleration.z);
            black_box(sim.ground_truth().com.z);
            black_box(sim.contacts().len());
            black_box(sim.wheels()[0].slip_lateral);
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
