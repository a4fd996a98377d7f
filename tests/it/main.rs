//! The `hylo` package's integration tests, one binary with a module per front end: the `inspect`
//! and `latency` commands, the recorded QP sequences, and (with the `sim` feature) the paper's
//! scenarios closed loop in MuJoCo.

mod inspect_cli;
mod latency_cli;
mod qp_recordings;
#[cfg(feature = "sim")]
mod scenarios;
