//! The struct of a TOML table whose keys are all optional, declared once
//! with its defaults (`toml_table!`): the configuration tables
//! (`[run]`, `[model]`, `[plant]`, `[loop]`) and, through
//! `controller_params!`, every controller's parameters.

/// Declares a TOML table's struct: each field `name: Type = default,` with
/// its doc comment and attributes, in the table's key order. The struct is
/// `pub` with `pub` fields, derives `Debug, Clone, PartialEq, Serialize,
/// Deserialize` (more derives may be given with its doc comment), is
/// `#[serde(deny_unknown_fields, default)]` (unknown keys refused, absent
/// ones the default's), and gets `Default` from the defaults.
///
/// ```ignore
/// toml_table! {
///     /// Timing of a run.
///     pub struct RunConfig {
///         /// Episode length, s.
///         duration: f64 = 20.0,
///     }
/// }
/// ```
macro_rules! toml_table {
    (
        $(#[$meta:meta])*
        pub struct $name:ident {
            $($(#[$f:meta])* $field:ident : $ty:ty = $default:expr,)*
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields, default)]
        pub struct $name {
            $($(#[$f])* pub $field: $ty,)*
        }

        impl Default for $name {
            fn default() -> Self {
                $name {
                    $($field: $default,)*
                }
            }
        }
    };
}

pub(crate) use toml_table;
