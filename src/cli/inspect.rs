//! `hylo inspect URDF [--config ANGLES.json] [--json]` (issue #2).

use std::path::PathBuf;

/// Arguments of `hylo inspect`.
#[derive(Debug, clap::Args)]
pub struct InspectArgs {
    /// The URDF file.
    pub urdf: PathBuf,
}

/// Runs `hylo inspect`; returns the exit status.
pub fn run(args: &InspectArgs) -> i32 {
    eprintln!("hylo inspect {}: not implemented yet", args.urdf.display());
    2
}
