//! Build script of the root package `hylo`.
//!
//! With the `sim` feature, the `hylo` binary, tests, examples and benchmarks link MuJoCo's shared
//! library; hylo-sim's build script fetched it and reports its directory as
//! `DEP_HYLO_MUJOCO_LIBDIR` (hylo-sim has `links = "hylo_mujoco"`). A build script's link arguments
//! apply only to its own package, so the rpath for this package's binaries is given here.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    if let Ok(dir) = std::env::var("DEP_HYLO_MUJOCO_LIBDIR") {
        println!("cargo::rustc-link-arg=-Wl,-rpath,{dir}");
    }
}
