//! With the `python` feature, compile the MuJoCo field-offset table
//! (src/mujoco/offsets.c) once per vendored MuJoCo release: the headers of
//! each supported 4.x release live in `src/mujoco/vendor/<version>/`
//! (Apache-2.0, from the `mujoco-core` wheel; see the README there). Each
//! build defines `prescribed_mj_table_<mjVERSION_HEADER>`; the generated
//! `$OUT_DIR/mj_tables.rs` lists them, and `layout.rs` picks the running
//! library's at run time (`mj_version()`). No Python and no installed `mujoco`
//! are needed to build.

use std::path::{Path, PathBuf};

/// The range of MuJoCo versions (`mjVERSION_HEADER`) the layout code supports: >=4.0, <5.
const SUPPORTED: std::ops::Range<i64> = 4_000_000..5_000_000;

/// Prints `msg` as the build's error and stops.
fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    std::process::exit(1);
}

/// "4.0.1" -> 4000001 (`mjVERSION_HEADER`), for a folder name of three numbers.
fn version_of(name: &str) -> Option<i64> {
    let parts: Vec<i64> = name
        .split('.')
        .map(|p| p.parse().ok())
        .collect::<Option<_>>()?;
    match parts[..] {
        [a, b, c] if b < 1000 && c < 1000 => Some(a * 1_000_000 + b * 1000 + c),
        _ => None,
    }
}

/// The vendored releases: (mjVERSION_HEADER, include folder), ascending.
fn vendored(headers: &Path) -> Vec<(i64, PathBuf)> {
    let entries = std::fs::read_dir(headers)
        .unwrap_or_else(|e| fail(&format!("cannot list {}: {e}", headers.display())));
    let mut out = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().to_string();
        let Some(v) = version_of(&name) else {
            continue;
        };
        if !SUPPORTED.contains(&v) {
            fail(&format!(
                "{}: MuJoCo {name} is outside the supported >=4.0,<5",
                entry.path().display()
            ));
        }
        for h in ["mjmodel.h", "mjdata.h", "mjtype.h"] {
            if !entry.path().join("mujoco").join(h).is_file() {
                fail(&format!(
                    "{} lacks mujoco/{h} (src/mujoco/vendor/vendor.py {name})",
                    entry.path().display()
                ));
            }
        }
        out.push((v, entry.path()));
    }
    out.sort();
    if out.is_empty() {
        fail(&format!(
            "no vendored MuJoCo headers in {}",
            headers.display()
        ));
    }
    out
}

fn main() {
    println!("cargo:rerun-if-changed=src/mujoco/offsets.c");
    println!("cargo:rerun-if-changed=src/mujoco/vendor");
    if std::env::var_os("CARGO_FEATURE_PYTHON").is_none() {
        return;
    }
    let manifest = std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let headers = Path::new(&manifest)
        .join("src")
        .join("mujoco")
        .join("vendor");
    let releases = vendored(&headers);
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let mut list = String::new();
    for (v, include) in &releases {
        for h in ["mjmodel.h", "mjdata.h", "mjtype.h"] {
            println!(
                "cargo:rerun-if-changed={}",
                include.join("mujoco").join(h).display()
            );
        }
        cc::Build::new()
            .file("src/mujoco/offsets.c")
            // Only the vendored headers: never a system-wide or wheel copy.
            .include(include)
            .define("PRESCRIBED_MJ_VERSION", v.to_string().as_str())
            .warnings(true)
            // One object folder per release: the same source file is compiled each time.
            .out_dir(out.join(format!("mj{v}")))
            .compile(&format!("prescribed_mjoffsets_{v}"));
        list.push_str(&format!("prescribed_mj_table_{v},\n"));
    }
    // `mj_tables!` is defined in src/mujoco/layout.rs.
    std::fs::write(out.join("mj_tables.rs"), format!("mj_tables!(\n{list});\n"))
        .unwrap_or_else(|e| fail(&format!("cannot write mj_tables.rs: {e}")));
}
