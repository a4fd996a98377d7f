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

/// One update of hylo-locomotion's state estimator on Pholus (runtime kinematics, four legs).
fn bench_estimator(c: &mut Criterion) {
    use hylo_locomotion::estimator as est;
    let urdf = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.urdf");
    let model = RobotModel::from_urdf_file(&urdf).expect("Pholus loads");
    let description = hylo_testkit::pholus::description().resolve(&model).unwrap();
    let em = est::StateEstimatorModel::for_robot(
        &model,
        &description,
        est::EstimatorSettings::default(),
    )
    .expect("valid estimator model");
    let mut estimator = est::StateEstimator::new(&model, em);
    let mut sim = driving(&SimSettings {
        noise: hylo_sim::SensorNoise::typical(),
        ..Default::default()
    });
    let s = sim.sensors().clone();
    let imu = est::ImuMeasurement {
        orientation: s.imu.orientation,
        angular_velocity: s.imu.angular_velocity,
        linear_acceleration: s.imu.linear_acceleration,
    };
    let input = est::EstimatorInput {
        dt: 0.005,
        imu: &imu,
        joint_position: &s.joint_position,
        joint_velocity: &s.joint_velocity,
        support: &[true; 4],
        ground_height: &[0.0; 4],
    };
    c.bench_function("state estimator update (4 supporting legs)", |b| {
        b.iter(|| black_box(estimator.update(&model, &input).expect("valid input").q[0]))
    });
}

criterion_group!(benches, bench, bench_estimator);
criterion_main!(benches);
