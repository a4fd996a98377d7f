//! The `hylo` package's integration tests, one binary with a module per front end: the `inspect`
//! and `latency` commands, the recorded QP sequences, and (with the `sim` feature) the paper's
//! scenarios closed loop in MuJoCo, and runs off their script (refusals, late obstacles, the
//! randomized campaign).

mod input_properties;
mod inspect_cli;
mod latency_cli;
#[cfg(feature = "sim")]
mod off_script;
mod qp_recordings;
#[cfg(feature = "rerun")]
mod replay;
#[cfg(feature = "sim")]
mod replay_flag;
mod robots;
#[cfg(feature = "sim")]
mod scenarios;
mod soak;

#[global_allocator]
static ALLOCATOR: hylo_testkit::CountingAllocator = hylo_testkit::CountingAllocator;
