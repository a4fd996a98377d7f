//! Fetches, verifies and links the MuJoCo shared library, so that a fresh clone builds and runs
//! with plain `cargo build` / `cargo test` / `cargo run`.
//!
//! How the pieces fit (see also the README's "MuJoCo" section):
//!
//! 1. `.cargo/config.toml` sets `MUJOCO_DYNAMIC_LINK_DIR` (absolute, through `relative = true`) to
//!    `sim/mujoco/`, which holds a committed *linker script* named `libmujoco.so`. mujoco-rs's
//!    build script only checks that this file exists and emits `-L sim/mujoco -lmujoco`; it may run
//!    before this one, so the real library must not be needed yet.
//! 2. This build script (which runs before hylo-sim, and so before anything that links MuJoCo, is
//!    compiled) downloads the PyPI wheel `mujoco==3.17.0` with pip (pinned platform, so the same
//!    file on every machine), checks the wheel's SHA-256, extracts `libmujoco.so.3.17.0` into
//!    `<workspace>/.deps/mujoco-3.17.0/`, checks its SHA-256, adds a `libmujoco.so` symlink, and adds
//!    that directory to the link search path. At link time the linker script points `-lmujoco` at
//!    the real file.
//! 3. Binaries get an rpath to that directory: hylo-sim's own tests/examples/benches through
//!    `cargo::rustc-link-arg`, and dependents (the root package `hylo`) through
//!    `DEP_HYLO_MUJOCO_LIBDIR` (this package has `links = "hylo_mujoco"`), read by their build script.
//!
//! Nothing is downloaded when the verified library is already there, nor when the user points
//! `MUJOCO_DYNAMIC_LINK_DIR` (or `MUJOCO_STATIC_LINK_DIR`) at a MuJoCo 3.17.0 of their own.

use sha2::{Digest, Sha256};
use std::env;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

/// MuJoCo version bound by `mujoco-rs = "=7.0.0"`.
const MUJOCO_VERSION: &str = "3.17.0";
/// The file inside the wheel and in `.deps/`.
const LIB_FILE: &str = "libmujoco.so.3.17.0";
/// SHA-256 of `mujoco/libmujoco.so.3.17.0` in the wheel below.
const LIB_SHA256: &str = "23496b023ee80fb61ab71167e94bc649f9941710fde96b18bb8204fb332523ad";
/// The exact wheel: the C library is the same in every CPython wheel of a release, but pinning one
/// wheel makes the download identical whatever Python the machine has.
const WHEEL_FILE: &str =
    "mujoco-3.17.0-cp311-cp311-manylinux_2_27_x86_64.manylinux_2_28_x86_64.whl";
/// SHA-256 of [`WHEEL_FILE`] as served by PyPI.
const WHEEL_SHA256: &str = "d66928d86a2d1b601bbaa4dc11db50214d17d5301bb8afd84721313b67ff0874";

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    println!("cargo::rerun-if-env-changed=MUJOCO_STATIC_LINK_DIR");
    println!("cargo::rerun-if-env-changed=HYLO_PYTHON");
    if env::var_os("CARGO_FEATURE_MUJOCO").is_none() || env::var_os("DOCS_RS").is_some() {
        return;
    }
    let manifest_dir = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let shim_dir = manifest_dir.join("mujoco");

    if env::var_os("MUJOCO_STATIC_LINK_DIR").is_some() {
        // Statically linked MuJoCo of the user's own: nothing to fetch, no rpath needed.
        return;
    }
    if let Some(dir) = env::var_os("MUJOCO_DYNAMIC_LINK_DIR") {
        let dir = PathBuf::from(dir);
        if !same_dir(&dir, &shim_dir) {
            // The user's own MuJoCo 3.17.0 (mujoco-rs links it); give binaries an rpath to it.
            emit_link_dir(&dir, false);
            return;
        }
    } else {
        fail(
            "MUJOCO_DYNAMIC_LINK_DIR is not set. The workspace's .cargo/config.toml sets it; \
             run cargo from inside the hylo workspace (cargo reads .cargo/config.toml from the \
             current directory, not from --manifest-path), or set it to a directory holding \
             MuJoCo 3.17.0's libmujoco.so",
        );
    }

    let target_os = env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let target_arch = env::var("CARGO_CFG_TARGET_ARCH").unwrap_or_default();
    if target_os != "linux" || target_arch != "x86_64" {
        fail(&format!(
            "the automatic MuJoCo set-up supports x86_64 Linux only (target is {target_arch}-{target_os}); \
             set MUJOCO_DYNAMIC_LINK_DIR to a directory holding MuJoCo {MUJOCO_VERSION}'s shared library, \
             or build without the simulator (--no-default-features)"
        ));
    }

    // The workspace root is the parent of this crate's directory.
    let workspace = manifest_dir
        .parent()
        .expect("sim/ has a parent")
        .to_path_buf();
    let lib_dir = workspace
        .join(".deps")
        .join(format!("mujoco-{MUJOCO_VERSION}"));
    let lib_path = lib_dir.join(LIB_FILE);
    println!("cargo::rerun-if-changed={}", lib_path.display());

    let present = match sha256_file(&lib_path) {
        Ok(h) if h == LIB_SHA256 => true,
        Ok(h) => {
            println!(
                "cargo::warning=hylo-sim: {} has SHA-256 {h}, expected {LIB_SHA256}; fetching it again",
                lib_path.display()
            );
            false
        }
        Err(_) => false,
    };
    if !present {
        fetch(&lib_dir);
    }
    ensure_symlink(&lib_dir);
    emit_link_dir(&lib_dir, true);
}

/// Link search path, rpath for this package's binaries, and the directory for dependents.
fn emit_link_dir(dir: &Path, search: bool) {
    let dir = dir.display();
    if search {
        println!("cargo::rustc-link-search=native={dir}");
    }
    println!("cargo::rustc-link-arg=-Wl,-rpath,{dir}");
    println!("cargo::metadata=libdir={dir}");
}

/// Downloads the wheel with pip, verifies it, extracts and verifies the library into `lib_dir`.
fn fetch(lib_dir: &Path) {
    fs::create_dir_all(lib_dir)
        .unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", lib_dir.display())));
    let python = find_python();
    // A private scratch directory, so that concurrent builds (other target dirs) do not collide;
    // the results are moved into place with atomic renames. Removed on every exit, panics included.
    let scratch = Scratch(lib_dir.join(format!(".fetch-{}", std::process::id())));
    let _ = fs::remove_dir_all(&scratch.0);
    fs::create_dir_all(&scratch.0)
        .unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", scratch.0.display())));
    let scratch = &scratch.0;
    // No `cargo::warning` here: cargo replays a build script's warnings on every later build
    // while its output is cached, which would announce a download that does not happen.
    let out = Command::new(&python)
        .args([
            "-m",
            "pip",
            "download",
            "--no-deps",
            "--no-input",
            "--disable-pip-version-check",
        ])
        .args(["--only-binary=:all:", "--platform", "manylinux_2_28_x86_64"])
        .args([
            "--python-version",
            "3.11",
            "--implementation",
            "cp",
            "--abi",
            "cp311",
        ])
        .arg("--dest")
        .arg(scratch)
        .arg(format!("mujoco=={MUJOCO_VERSION}"))
        .output()
        .unwrap_or_else(|e| fail(&format!("cannot run `{python} -m pip`: {e}")));
    if !out.status.success() {
        fail(&format!(
            "`{python} -m pip download mujoco=={MUJOCO_VERSION}` failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let wheel = scratch.join(WHEEL_FILE);
    check_sha(&wheel, WHEEL_SHA256);

    // A wheel is a zip archive; Python's zipfile extracts the one member we need.
    let extract = "import sys, zipfile, shutil\n\
                   with zipfile.ZipFile(sys.argv[1]) as z, z.open('mujoco/' + sys.argv[2]) as src, \
                   open(sys.argv[3], 'wb') as dst:\n    shutil.copyfileobj(src, dst)\n";
    let tmp_lib = scratch.join(LIB_FILE);
    let out = Command::new(&python)
        .arg("-c")
        .arg(extract)
        .arg(&wheel)
        .arg(LIB_FILE)
        .arg(&tmp_lib)
        .output()
        .unwrap_or_else(|e| fail(&format!("cannot run `{python}`: {e}")));
    if !out.status.success() {
        fail(&format!(
            "extracting mujoco/{LIB_FILE} from {} failed:\n{}",
            wheel.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    check_sha(&tmp_lib, LIB_SHA256);
    // Date the file before this build script started, so that cargo's rerun-if-changed check does
    // not see it as changed and run the script (and rebuild hylo-sim) once more on the next build.
    let earlier = std::time::SystemTime::now() - std::time::Duration::from_secs(3600);
    let _ = fs::File::options()
        .write(true)
        .open(&tmp_lib)
        .and_then(|f| f.set_modified(earlier));
    fs::rename(&tmp_lib, lib_dir.join(LIB_FILE)).unwrap_or_else(|e| {
        fail(&format!(
            "cannot move {LIB_FILE} into {}: {e}",
            lib_dir.display()
        ))
    });
}

/// A directory removed when dropped (also when the build script panics).
struct Scratch(PathBuf);

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

/// `libmujoco.so -> libmujoco.so.3.17.0`, the name a linker looks for (the committed linker script
/// names the versioned file, so this is for other tools and users linking by hand).
fn ensure_symlink(lib_dir: &Path) {
    let link = lib_dir.join("libmujoco.so");
    if fs::read_link(&link)
        .map(|t| t == Path::new(LIB_FILE))
        .unwrap_or(false)
    {
        return;
    }
    let tmp = lib_dir.join(format!(".libmujoco.so.{}", std::process::id()));
    let _ = fs::remove_file(&tmp);
    std::os::unix::fs::symlink(LIB_FILE, &tmp)
        .and_then(|()| fs::rename(&tmp, &link))
        .unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", link.display())));
}

/// The Python that runs pip: `$HYLO_PYTHON`, else the first of `python3`, `python` that has pip.
fn find_python() -> String {
    let candidates: Vec<String> = match env::var("HYLO_PYTHON") {
        Ok(p) => vec![p],
        Err(_) => vec!["python3".into(), "python".into()],
    };
    for p in &candidates {
        let ok = Command::new(p)
            .args(["-m", "pip", "--version"])
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false);
        if ok {
            return p.clone();
        }
    }
    fail(&format!(
        "no Python with pip found (tried {}); pip fetches MuJoCo {MUJOCO_VERSION} from PyPI. \
         Install python3 and pip, or set HYLO_PYTHON, or set MUJOCO_DYNAMIC_LINK_DIR to a \
         directory holding MuJoCo {MUJOCO_VERSION}'s libmujoco.so",
        candidates.join(", ")
    ))
}

fn check_sha(path: &Path, expected: &str) {
    match sha256_file(path) {
        Ok(h) if h == expected => {}
        Ok(h) => {
            let _ = fs::remove_file(path);
            fail(&format!(
                "{} has SHA-256 {h}, expected {expected}: refusing to use it",
                path.display()
            ))
        }
        Err(e) => fail(&format!("cannot read {}: {e}", path.display())),
    }
}

fn sha256_file(path: &Path) -> std::io::Result<String> {
    let mut file = fs::File::open(path)?;
    let mut hasher = Sha256::new();
    let mut buf = vec![0u8; 1 << 16];
    loop {
        let n = file.read(&mut buf)?;
        if n == 0 {
            break;
        }
        hasher.update(&buf[..n]);
    }
    Ok(hasher
        .finalize()
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect())
}

fn same_dir(a: &Path, b: &Path) -> bool {
    match (fs::canonicalize(a), fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

fn fail(msg: &str) -> ! {
    panic!("\n\nhylo-sim: cannot set up MuJoCo {MUJOCO_VERSION}: {msg}\n\n");
}
