//! hylo-robot's integration tests, one binary with a module per behaviour (fixtures in `common`).
//! Its global allocator counts each test thread's allocations (`no_alloc`).

mod common;

mod configuration;
mod generated_equivalence;
mod generated_snapshot;
mod jacobians_fd;
mod no_alloc;
mod pholus_facts;
mod shared_robots;

#[global_allocator]
static ALLOCATOR: hylo_testkit::CountingAllocator = hylo_testkit::CountingAllocator;
