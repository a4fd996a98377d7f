//! The committed header `capi/include/hylo.h` is what cbindgen generates from this crate today,
//! so C callers build against a header that matches the library without running cbindgen, and a
//! change of the API shows in review as a diff of the header. `UPDATE_SNAPSHOTS=1` rewrites it
//! (as for the generated kinematics' snapshot). x86 only: the header does not depend on the target.
#![cfg(target_arch = "x86_64")]

use std::path::Path;

#[test]
fn the_committed_header_is_cbindgens_output() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).unwrap();
    let bindings = cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(config)
        .generate()
        .expect("cbindgen failed on hylo-capi");
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    let generated = String::from_utf8(generated).unwrap();
    let path = dir.join("include/hylo.h");
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::write(&path, &generated).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is not cbindgen's output for the current API; refresh it with \
         `UPDATE_SNAPSHOTS=1 cargo test -p hylo-capi --test it -- header::` and review the diff",
        path.display()
    );
}
