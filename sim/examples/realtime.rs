//! Real-time factor of the simulator alone: Pholus driving on flat ground (and, with `--brick`,
//! into a brick), physics at 1 kHz, every observation read at 200 Hz.
//!
//! `cargo run --release -p hylo-sim --example realtime [-- --brick] [-- --seconds 20]`

use hylo_robot::RobotModel;
use hylo_sim::{BoxObstacle, Scene, Sim, SimSettings};
use std::path::PathBuf;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let brick = args.iter().any(|a| a == "--brick");
    let seconds: f64 = args
        .iter()
        .position(|a| a == "--seconds")
        .and_then(|i| args.get(i + 1))
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(10.0);
    let urdf = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robot/urdf/pholus.urdf");
    let model = RobotModel::from_urdf_file(&urdf)?;
    let scene = if brick {
        Scene::with_obstacles(vec![BoxObstacle::on_ground(
            "brick", 1.5, 0.0, 0.0, 0.3, 1.2, 0.1,
        )])
    } else {
        Scene::flat()
    };
    let mut sim = Sim::for_model(&urdf, &model, &scene, &SimSettings::default())?;
    let position: Vec<f64> = sim.ground_truth().q[7..].to_vec();
    let mut velocity = vec![0.0; sim.dof()];
    let steps = (seconds / sim.timestep()).round() as usize;
    let start = Instant::now();
    let mut checksum = 0.0;
    for k in 0..steps {
        if k % 5 == 0 {
            for w in 0..sim.wheel_count() {
                velocity[sim.wheel_joint(w)] = 4.0 * (k as f64 / 1000.0).min(1.0);
            }
            let _ = sim.set_command(&position, &velocity)?;
            checksum += sim.sensors().imu.linear_acceleration.z;
            checksum += sim.ground_truth().com.x;
            checksum += sim.wheels()[0].slip_longitudinal;
        }
        sim.step();
    }
    let wall = start.elapsed().as_secs_f64();
    println!(
        "{} physics steps ({seconds} s simulated) in {wall:.3} s: {:.1} us per step, {:.1}x real time (base x = {:.2} m, checksum {checksum:.3})",
        steps,
        1e6 * wall / steps as f64,
        seconds / wall,
        sim.ground_truth().q[0]
    );
    Ok(())
}
