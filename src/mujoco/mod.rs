//! The controller inside MuJoCo's step (feature `python`).
//!
//! MuJoCo calls a process-wide control callback (`mjcb_control`) in every
//! `mj_forward`, before actuation. [`callback`] is a C-ABI function that runs
//! the same [`crate::closed_loop::ClosedLoop::step`] as the Python-driven
//! loop, with each simulation's controller state and metrics kept in its own
//! `mjData.userdata` ([`userdata`]), so `mujoco.batch` can run it on its own
//! threads with no lock and no Python. [`layout`] reads the few struct fields
//! it needs at offsets taken, at build time, from the headers of the installed
//! `mujoco` wheel (build.rs).

/// Declares consecutive slot indices, `pub const A: usize = 0;`, `B = 1`,
/// ... in the order written (each with its doc comment), then the count
/// under the name given first: `indices! { LEN; A, B, }` gives `A = 0, B =
/// 1, LEN = 2` (the discriminants of a private enum).
macro_rules! indices {
    ($(#[$lm:meta])* $len:ident; $($(#[$m:meta])* $name:ident,)*) => {
        #[allow(non_camel_case_types, clippy::upper_case_acronyms, dead_code)]
        #[repr(usize)]
        enum Index {
            $($name,)*
            $len,
        }
        $(
            $(#[$m])*
            pub const $name: usize = Index::$name as usize;
        )*
        $(#[$lm])*
        pub const $len: usize = Index::$len as usize;
    };
}

pub mod callback;
#[cfg(feature = "instep-floor")]
pub mod floor;
pub mod layout;
pub mod online;
pub mod userdata;
