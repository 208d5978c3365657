//! Offsets of `mjModel`/`mjData` fields, one table per vendored MuJoCo
//! release: build.rs compiles `offsets.c` against each
//! `src/mujoco/vendor/<version>/`. [`table`] picks the running library's
//! (`mj_version()`); a release without one gets an error, and the Python side
//! falls back to the Python-driven loop. What is read through a table is
//! checked against numpy's views before it is trusted (`ClosedLoop.bind`,
//! `instep_verify_layout`).

use std::ffi::c_int;
use std::sync::OnceLock;

/// Field offsets of one MuJoCo release (`struct prescribed_mj_table` of
/// offsets.c, same order; field widths asserted there at compile time:
/// 64-bit sizes, an `int` integrator, `double` time and timestep).
#[repr(C)]
#[derive(Debug)]
pub struct Table {
    /// `mjVERSION_HEADER` of the headers, e.g. 4000001.
    pub version: c_int,
    /// `mjINT_RK4`.
    pub int_rk4: c_int,
    model_nq: usize,
    model_nv: usize,
    model_nu: usize,
    model_nuserdata: usize,
    model_integrator: usize,
    model_timestep: usize,
    data_time: usize,
    data_qpos: usize,
    data_qvel: usize,
    data_ctrl: usize,
    data_qfrc_applied: usize,
    data_userdata: usize,
}

/// Declares the tables build.rs compiled and [`tables`] listing them.
macro_rules! mj_tables {
    ($($name:ident,)*) => {
        extern "C" {
            $(static $name: Table;)*
        }
        /// Every compiled table, by ascending version.
        pub fn tables() -> &'static [&'static Table] {
            static ALL: OnceLock<Vec<&'static Table>> = OnceLock::new();
            // SAFETY: constants defined in offsets.c with this layout.
            ALL.get_or_init(|| unsafe { vec![$(&$name),*] })
        }
    };
}

include!(concat!(env!("OUT_DIR"), "/mj_tables.rs"));

/// `mjVERSION_HEADER`/`mj_version()` as MuJoCo's version string
/// (4000001 -> "4.0.1", the format of `mj_versionString()` since 4.0).
pub fn version_string(v: i32) -> String {
    format!("{}.{}.{}", v / 1_000_000, (v / 1000) % 1000, v % 1000)
}

/// The releases whose layout is compiled in, e.g. ["4.0.0", "4.0.1", ...].
pub fn versions() -> Vec<String> {
    tables().iter().map(|t| version_string(t.version)).collect()
}

/// The table of the running library (`mj_version()`, read by the caller), or
/// a message saying none is compiled in and what runs instead.
pub fn table(running: i32) -> Result<&'static Table, String> {
    tables()
        .iter()
        .copied()
        .find(|t| t.version == running)
        .ok_or_else(|| {
            format!(
                "the running MuJoCo {} is not among the releases whose struct layout this build \
                 of prescribed knows ({}): the controller cannot run inside MuJoCo's step on it. \
                 The commands run the Python-driven loop instead (the same results, slower); \
                 supporting {} takes its headers vendored (src/mujoco/vendor/vendor.py) and a \
                 rebuild",
                version_string(running),
                versions().join(", "),
                version_string(running)
            )
        })
}

/// Read-only view of the model fields used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelView {
    /// nq.
    pub nq: i64,
    /// nv.
    pub nv: i64,
    /// nu.
    pub nu: i64,
    /// nuserdata.
    pub nuserdata: i64,
    /// opt.integrator.
    pub integrator: i32,
    /// opt.timestep.
    pub timestep: f64,
}

/// Reads the model fields.
///
/// # Safety
/// `m` must point to a live `mjModel` of the table's release.
pub unsafe fn model_view(t: &Table, m: *const u8) -> ModelView {
    let rd_i64 = |off: usize| std::ptr::read_unaligned(m.add(off) as *const i64);
    ModelView {
        nq: rd_i64(t.model_nq),
        nv: rd_i64(t.model_nv),
        nu: rd_i64(t.model_nu),
        nuserdata: rd_i64(t.model_nuserdata),
        integrator: std::ptr::read_unaligned(m.add(t.model_integrator) as *const i32),
        timestep: std::ptr::read_unaligned(m.add(t.model_timestep) as *const f64),
    }
}

/// Pointers into one `mjData`.
#[derive(Debug, Clone, Copy)]
pub struct DataView {
    /// d->time.
    pub time: *mut f64,
    /// d->qpos.
    pub qpos: *mut f64,
    /// d->qvel.
    pub qvel: *mut f64,
    /// d->ctrl.
    pub ctrl: *mut f64,
    /// d->qfrc_applied.
    pub qfrc_applied: *mut f64,
    /// d->userdata.
    pub userdata: *mut f64,
}

/// The data pointers.
///
/// # Safety
/// `d` must point to a live `mjData` of the table's release.
pub unsafe fn data_view(t: &Table, d: *mut u8) -> DataView {
    let ptr = |off: usize| std::ptr::read_unaligned(d.add(off) as *const *mut f64);
    DataView {
        time: d.add(t.data_time) as *mut f64,
        qpos: ptr(t.data_qpos),
        qvel: ptr(t.data_qvel),
        ctrl: ptr(t.data_ctrl),
        qfrc_applied: ptr(t.data_qfrc_applied),
        userdata: ptr(t.data_userdata),
    }
}
