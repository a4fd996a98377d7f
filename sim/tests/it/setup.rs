//! The MuJoCo library is fetched, linked and found at run time.

#[test]
fn mujoco_library_loads_with_the_bound_version() {
    assert_eq!(hylo_sim::mujoco_rs::mujoco_version(), "3.17.0");
}
