//! Controller parameters as serde structs; the defaults are the paper's
//! Table I. Parameters are validated when a controller is built.

use std::fmt::Debug;

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::reaching_law::ReachingDiscretisation;
use crate::error::{check_len, rule, Result};

/// Declares a controller's parameter struct: its fields, each
/// `name: Type = default,` with its doc comment (`name: f64 = default =>
/// rule,` adds the check [`rule`]`::rule` of that key to
/// [`DeclaredRules::check_rules`],
/// in the fields' order), and the groups of the
/// paper's keys it shares with the other controllers, each spelled out in
/// place with Table I's defaults and the methods that build what the group
/// defines:
///
/// - `..surface,` (eq. 5, 20): `kp, ki1, ki2, w`; `surface()`;
/// - `..envelope,` (eq. 13-14): `delta_l, delta_u, mu, psi0, psi_inf`;
///   `transform()`, `psi(n)`, `check_envelope(n)` and
///   `check_envelope_joint(i)` (the envelope's rules, in the order every
///   controller checks them);
/// - `..reaching,` (eq. 22-24): `eta, delta_s, alpha10..alpha40, phi0`;
///   `reaching_law()`.
///
/// The struct is flat (its `[name]` table's keys, in this order; serde's
/// `flatten` would lose `deny_unknown_fields`), declared by
/// `crate::toml_table::toml_table!` (`#[serde(deny_unknown_fields,
/// default)]`, with `Default` from the defaults).
///
/// ```ignore
/// controller_params! {
///     /// PPC's parameters.
///     pub struct PpcParams {
///         /// Filter slope lambda, 1/s.
///         lambda: f64 = 20.0,
///         ..envelope,
///     }
/// }
/// ```
macro_rules! controller_params {
    (@munch $meta:tt $name:ident [$($acc:tt)*] [$($imp:tt)*] ..surface, $($rest:tt)*) => {
        $crate::control::params::controller_params!(@munch $meta $name [$($acc)*
            /// Kp.
            kp: f64 = 20.0,
            /// KI1.
            ki1: f64 = 0.02,
            /// KI2.
            ki2: f64 = 0.01,
            /// varpi, in (0, 1).
            w: f64 = 0.5,
        ] [$($imp)*
            /// The integral terminal surface of `kp, ki1, ki2, w` (eq. 5, 20),
            /// refusing invalid gains.
            pub fn surface(&self) -> $crate::error::Result<$crate::control::IntegralTerminalSurface> {
                $crate::control::IntegralTerminalSurface::new(self.kp, self.ki1, self.ki2, self.w)
            }
        ] $($rest)*);
    };
    (@munch $meta:tt $name:ident [$($acc:tt)*] [$($imp:tt)*] ..envelope, $($rest:tt)*) => {
        $crate::control::params::controller_params!(@munch $meta $name [$($acc)*
            /// Lower band factor delta_l (eq. 14).
            delta_l: f64 = 1.0,
            /// Upper band factor delta_u (eq. 14).
            delta_u: f64 = 1.0,
            /// Decay rate mu of psi (eq. 13), 1/s.
            mu: f64 = 10.0,
            /// psi(0) per joint, rad.
            psi0: Vec<f64> = vec![0.34, 0.15, 0.3],
            /// psi(inf) per joint, rad.
            psi_inf: Vec<f64> = vec![0.005, 0.005, 0.005],
        ] [$($imp)*
            /// The error transformation of `delta_l, delta_u` (eq. 15-18).
            pub fn transform(&self) -> $crate::error::Result<$crate::performance::ErrorTransform> {
                $crate::performance::ErrorTransform::new(self.delta_l, self.delta_u)
            }

            /// psi of each of `n` joints (eq. 13).
            pub fn psi(
                &self,
                n: usize,
            ) -> $crate::error::Result<Vec<$crate::performance::PerformanceFunction>> {
                (0..n)
                    .map(|i| {
                        $crate::performance::PerformanceFunction::new(
                            self.psi0[i],
                            self.psi_inf[i],
                            self.mu,
                        )
                    })
                    .collect()
            }

            /// The envelope's rules for `n` joints but the per-joint ones
            /// ([`Self::check_envelope_joint`]): the transformation, mu, the
            /// lengths of psi0 and psi_inf.
            pub fn check_envelope(&self, n: usize) -> $crate::error::Result<()> {
                self.transform()?;
                $crate::error::rule::positive("mu", self.mu)?;
                $crate::error::check_len("psi0", &self.psi0, n)?;
                $crate::error::check_len("psi_inf", &self.psi_inf, n)
            }

            /// Joint `i`'s envelope: `psi_inf > 0`, `psi0 > 0`, `psi0 > psi_inf`.
            pub fn check_envelope_joint(&self, i: usize) -> $crate::error::Result<()> {
                $crate::error::rule::positive(&format!("psi_inf[{i}]"), self.psi_inf[i])?;
                $crate::error::rule::positive(&format!("psi0[{i}]"), self.psi0[i])?;
                if self.psi0[i] <= self.psi_inf[i] {
                    return Err($crate::error::Error::invalid(
                        &format!("psi0[{i}]"),
                        self.psi0[i],
                        &format!("must be > psi_inf[{i}] = {}", self.psi_inf[i]),
                    ));
                }
                Ok(())
            }
        ] $($rest)*);
    };
    (@munch $meta:tt $name:ident [$($acc:tt)*] [$($imp:tt)*] ..reaching, $($rest:tt)*) => {
        $crate::control::params::controller_params!(@munch $meta $name [$($acc)*
            /// Adaptation rate eta (eq. 24).
            eta: f64 = 30.0,
            /// Adaptation dead band delta_s (eq. 24).
            delta_s: f64 = 0.01,
            /// alpha10 (eq. 23).
            alpha10: f64 = 10.0,
            /// alpha20 (eq. 23).
            alpha20: f64 = 10.0,
            /// alpha30 (eq. 23).
            alpha30: f64 = 30.0,
            /// alpha40 (eq. 23).
            alpha40: f64 = 200.0,
            /// phi(0) per joint.
            phi0: Vec<f64> = vec![1.0, 1.0, 1.0],
        ] [$($imp)*
            /// The adaptive super-twisting reaching law of `alpha10..alpha40,
            /// eta, delta_s` (eq. 22-24), refusing invalid gains.
            pub fn reaching_law(
                &self,
            ) -> $crate::error::Result<$crate::control::AdaptiveSuperTwisting> {
                $crate::control::AdaptiveSuperTwisting::new(
                    self.alpha10,
                    self.alpha20,
                    self.alpha30,
                    self.alpha40,
                    self.eta,
                    self.delta_s,
                )
            }
        ] $($rest)*);
    };
    (@munch $meta:tt $name:ident [$($acc:tt)*] [$($imp:tt)*]
        $(#[$f:meta])* $field:ident : $ty:ty = $default:expr $(=> $rule:ident)?, $($rest:tt)*) => {
        $crate::control::params::controller_params!(@munch $meta $name [$($acc)*
            $(#[$f])* $field: $ty = $default $(=> $rule)?,
        ] [$($imp)*] $($rest)*);
    };
    (@munch [$(#[$meta:meta])*] $name:ident
        [$($(#[$f:meta])* $field:ident : $ty:ty = $default:expr $(=> $rule:ident)?,)*]
        [$($imp:tt)*]) => {
        $crate::toml_table::toml_table! {
            $(#[$meta])*
            pub struct $name {
                $($(#[$f])* $field: $ty = $default,)*
            }
        }

        impl $crate::control::params::DeclaredRules for $name {
            fn check_rules(&self) -> $crate::error::Result<()> {
                $($($crate::error::rule::$rule(stringify!($field), self.$field)?;)?)*
                Ok(())
            }
        }

        impl $name {
            $($imp)*
        }
    };
    ($(#[$meta:meta])* pub struct $name:ident { $($body:tt)* }) => {
        $crate::control::params::controller_params!(@munch [$(#[$meta])*] $name [] [] $($body)*);
    };
}

pub(crate) use controller_params;

/// The rules declared on the keys of a parameter struct
/// ([`controller_params!`]'s `name: f64 = default => rule,`): what
/// [`LawParams::validate`] checks by default.
pub trait DeclaredRules {
    /// Checks the declared rules (`=> positive`: [`rule::positive`]) in the
    /// keys' order; the error names the key. None declared: `Ok`.
    fn check_rules(&self) -> Result<()> {
        Ok(())
    }
}

/// A law's parameters ([`Law::Params`], [`Registered::Params`]): its
/// `[name]` table (`#[serde(deny_unknown_fields, default)]`, the default
/// being the reference tuning) and its rules.
///
/// [`Law::Params`]: super::step::Law::Params
/// [`Registered::Params`]: super::Registered::Params
pub trait LawParams:
    DeclaredRules + Serialize + DeserializeOwned + Default + Clone + PartialEq + Debug + Send + Sync
{
    /// Checks every rule for an arm of `n` joints, naming the bad parameter
    /// (what [`Registered::validate`] and [`Shell::new`] apply); by default
    /// the rules declared on its keys ([`DeclaredRules::check_rules`]).
    ///
    /// [`Registered::validate`]: super::Registered::validate
    /// [`Shell::new`]: super::step::Shell::new
    fn validate(&self, _n: usize) -> Result<()> {
        self.check_rules()
    }
}

controller_params! {
    /// ITSMC parameters (eq. 5, 9). Table I: `w, kp, ki1, ki2, delta, gamma =
    /// 0.5, 20, 0.02, 0.01, 16, 0.1`.
    pub struct ItsmcParams {
        ..surface,
        /// Bound delta on the lumped uncertainty (Assumption 1, eq. 4).
        delta: f64 = 16.0 => positive,
        /// Margin gamma of the switching gain (eq. 9).
        gamma: f64 = 0.1 => positive,
    }
}

impl LawParams for ItsmcParams {
    /// Checks every rule; the error names the parameter.
    fn validate(&self, _n: usize) -> Result<()> {
        self.surface()?;
        self.check_rules()
    }
}

controller_params! {
    /// PP-ITSMC parameters (eq. 13-24). Table I: `delta_l, delta_u, mu = 1, 1, 10`,
    /// `psi0 = [0.34, 0.15, 0.3]`, `psi_inf = [0.005; 3]`, `w, kp, ki1, ki2 =
    /// 0.5, 20, 0.02, 0.01`, `eta, delta_s, alpha10..alpha40 = 30, 0.01, 10, 10,
    /// 30, 200`; `phi0 = [1; 3]` (the paper leaves it open).
    pub struct PpItsmcParams {
        ..surface,
        ..envelope,
        ..reaching,
        /// How the reaching law is discretised: `"explicit"` (forward Euler,
        /// the paper's law as every result before issue #19 ran it) or
        /// `"implicit"` (`docs/implicit_sta.md`: no gain limit
        /// `phi* = alpha20 / (alpha40 h)` on the delay-free loop) ["explicit"].
        #[serde(skip_serializing_if = "ReachingDiscretisation::is_explicit")]
        reaching_discretisation: ReachingDiscretisation = ReachingDiscretisation::Explicit,
    }
}

/// The super-twisting gain condition of section IV.C,
/// `4 a30 a40 >= (8 a30 + 9 a10^2) a20^2`, evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainCondition {
    /// `4 a30 a40`.
    pub lhs: f64,
    /// `(8 a30 + 9 a10^2) a20^2`.
    pub rhs: f64,
}

impl GainCondition {
    /// Whether the sufficient condition holds.
    pub fn holds(&self) -> bool {
        self.lhs >= self.rhs
    }

    /// A sentence for logs and reports.
    pub fn message(&self) -> String {
        let verdict = if self.holds() { "holds" } else { "is VIOLATED" };
        format!(
            "super-twisting gain condition 4*alpha30*alpha40 >= (8*alpha30 + 9*alpha10^2)*alpha20^2 \
             {verdict}: {} vs {}",
            self.lhs, self.rhs
        )
    }
}

impl LawParams for PpItsmcParams {
    /// Checks every rule for an arm of `n` joints; the error names the parameter.
    fn validate(&self, n: usize) -> Result<()> {
        self.surface()?;
        self.reaching_law()?;
        self.check_envelope(n)?;
        check_len("phi0", &self.phi0, n)?;
        for i in 0..n {
            self.check_envelope_joint(i)?;
            rule::positive(&format!("phi0[{i}]"), self.phi0[i])?;
        }
        Ok(())
    }
}

impl PpItsmcParams {
    /// The super-twisting gain condition for these gains (Table I violates it).
    pub fn gain_condition(&self) -> GainCondition {
        GainCondition {
            lhs: 4.0 * self.alpha30 * self.alpha40,
            rhs: (8.0 * self.alpha30 + 9.0 * self.alpha10 * self.alpha10)
                * self.alpha20
                * self.alpha20,
        }
    }
}
