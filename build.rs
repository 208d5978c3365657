//! With the `python` feature, compile the MuJoCo field-offset table
//! (src/mujoco/offsets.c) against the vendored MuJoCo headers.

fn main() {
    println!("cargo:rerun-if-changed=src/mujoco/offsets.c");
    println!("cargo:rerun-if-changed=vendor/mujoco-4.0.1/include");
    if std::env::var_os("CARGO_FEATURE_PYTHON").is_some() {
        cc::Build::new()
            .file("src/mujoco/offsets.c")
            .include("vendor/mujoco-4.0.1/include")
            .warnings(true)
            .compile("prescribed_mjoffsets");
    }
}
