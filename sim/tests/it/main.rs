//! hylo-sim's integration tests, one binary with a module per behaviour (fixtures in `common`);
//! they need the `mujoco` feature. The binary's global allocator counts each test thread's
//! allocations (`no_alloc`).

mod common;

mod closed_loop;
mod disturbances;
mod drive;
mod estimator;
mod geometry;
mod ground_truth;
mod no_alloc;
mod obstacle_contact;
mod setup;
mod stand;

#[global_allocator]
static ALLOCATOR: hylo_testkit::CountingAllocator = hylo_testkit::CountingAllocator;
