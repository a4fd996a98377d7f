//! hylo-solver's integration tests, one binary with a module per behaviour (fixtures in
//! `common`). Its global allocator counts each test thread's allocations (`no_alloc`).
// Test fixtures index several arrays in lockstep.
#![allow(clippy::needless_range_loop)]

mod common;

mod admm;
mod against_clarabel;
mod constraints;
mod dims;
mod kernels;
mod maros_meszaros;
mod no_alloc;
mod update;
mod warm_start;

#[global_allocator]
static ALLOCATOR: hylo_testkit::CountingAllocator = hylo_testkit::CountingAllocator;
