//! The runtime model loads every real wheeled-legged robot of `<workspace>/../shared/robots` and
//! reports the DoF, nv and total mass that the folder's README gives (Pinocchio 4.1's figures with a
//! free-flyer base). Skips, saying so, where the folder is absent.

use crate::common;

use hylo_robot::{Kinematics, RobotModel};

struct Expected {
    file: String,
    dof: usize,
    nv: usize,
    mass: f64,
}

/// Rows `| file.urdf | source | movable joints | nv | total mass (kg) |` of the README's table.
fn readme_table(readme: &str) -> Vec<Expected> {
    readme
        .lines()
        .filter_map(|line| {
            let cells: Vec<&str> = line
                .trim()
                .trim_matches('|')
                .split('|')
                .map(str::trim)
                .collect();
            if cells.len() != 5 || !cells[0].ends_with(".urdf") {
                return None;
            }
            Some(Expected {
                file: cells[0].to_owned(),
                dof: cells[2].parse().ok()?,
                nv: cells[3].parse().ok()?,
                mass: cells[4].parse().ok()?,
            })
        })
        .collect()
}

#[test]
fn loads_every_shared_robot_with_its_published_dof_and_mass() {
    let Some(dir) = common::shared_robots() else {
        println!(
            "skipped: {} not found (CI clones the repository beside ../shared)",
            common::workspace_root().join("../shared/robots").display()
        );
        return;
    };
    let readme =
        std::fs::read_to_string(dir.join("README.md")).expect("README.md in shared/robots");
    let table = readme_table(&readme);
    assert!(table.len() >= 6, "README table has {} rows", table.len());
    for e in &table {
        let model = RobotModel::from_urdf_file(dir.join(&e.file))
            .unwrap_or_else(|err| panic!("{}: {err}", e.file));
        println!(
            "{:28} dof {:2} nv {:2} mass {:9.4} kg (README: {} / {} / {})",
            e.file,
            model.dof(),
            model.nv(),
            model.total_mass(),
            e.dof,
            e.nv,
            e.mass
        );
        assert_eq!(model.dof(), e.dof, "{}", e.file);
        assert_eq!(Kinematics::nv(&model), e.nv, "{}", e.file);
        // The README gives 4 decimals.
        assert!(
            (model.total_mass() - e.mass).abs() < 6e-5,
            "{}: mass {}",
            e.file,
            model.total_mass()
        );
    }
}

#[test]
fn centauro_wheel_centres_match_the_readme() {
    let Some(dir) = common::shared_robots() else {
        println!("skipped: ../shared/robots not found");
        return;
    };
    use hylo_robot::Placements;
    let model = RobotModel::from_urdf_file(dir.join("centauro2019_41dof.urdf")).unwrap();
    let mut ws = model.new_workspace();
    let mut q = vec![0.0; model.nq()];
    hylo_robot::neutral_configuration(&model, &mut q);
    let fk = model.forward_kinematics(&mut ws, &q).unwrap();
    for (i, (sx, sy)) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
        .into_iter()
        .enumerate()
    {
        let wheel = model.joint_id(&format!("j_wheel_{}", i + 1)).unwrap();
        let c = fk.joint_origin(wheel);
        assert!(
            (c.x - 0.25 * sx).abs() < 1e-3
                && (c.y - 0.222 * sy).abs() < 1e-3
                && (c.z + 0.857).abs() < 1e-3,
            "{c}"
        );
    }
}
