//! `hylo gait SCENARIO --out FILE` (issue #5).

use std::path::PathBuf;

/// Arguments of `hylo gait`.
#[derive(Debug, clap::Args)]
pub struct GaitArgs {
    /// The scenario.
    pub scenario: String,
    /// Output file (.svg or .png).
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `hylo gait`; returns the exit status.
pub fn run(args: &GaitArgs) -> i32 {
    eprintln!("hylo gait {}: not implemented yet", args.scenario);
    2
}
