//! A controller's saved state, declared once per controller with
//! [`joint_state!`]: the per-joint fields (scalars or short arrays, each
//! with its unit and an optional check). The declaration gives the struct,
//! its width, its flat layout (block-major: field `k` of joint `i` at
//! `k n + i`, after the step shell's `[has_prev, t_prev]`), the checked
//! restore that names the bad field, and the field names and units the
//! bindings export (`controller.state_names()`).

use crate::error::{Error, Result};

/// One declared field of a per-joint state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field {
    /// Its name (`phi`, `chi_hist`).
    pub name: &'static str,
    /// Its unit (`rad`, `rad/s`, `1`, `s`).
    pub unit: &'static str,
    /// Values per joint: 1 for a scalar, N for `[f64; N]`.
    pub width: usize,
    /// The rule a restored value must satisfy.
    pub check: Check,
}

/// What a restored value must satisfy besides being finite.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Check {
    /// Any finite value.
    Any,
    /// `> 0`.
    Positive,
    /// `>= 0`.
    NonNegative,
    /// `0` or `1` (a flag).
    Flag,
}

impl Check {
    /// The reason `x` breaks the rule, if it does.
    pub fn reason(self, x: f64) -> Option<&'static str> {
        match self {
            Check::Any => None,
            Check::Positive => (x <= 0.0).then_some("must be > 0"),
            Check::NonNegative => (x < 0.0).then_some("must be >= 0"),
            Check::Flag => (x != 0.0 && x != 1.0).then_some("must be 0 or 1"),
        }
    }
}

/// The accumulators of [`JointState::poison`].
pub type Lanes = [f64; 4];

/// A field's storage: `f64`, `[f64; N]`, or a state declared with
/// [`joint_state!`] nested in another (its fields in its own order).
pub trait Slots: Copy + Default {
    /// Values per joint.
    const WIDTH: usize;
    /// Writes the values as blocks `k, k + 1, ...` of `n`, joint `i`.
    fn put_slots(&self, out: &mut [f64], k: &mut usize, n: usize, i: usize);
    /// Reads them back.
    fn get_slots(state: &[f64], k: &mut usize, n: usize, i: usize) -> Self;
    /// `x * 0` of each value added into four accumulators in turn (the
    /// lanes rotate by one per value, so the adds form four independent
    /// chains, not one): a lane is NaN iff one of its values is not finite.
    fn poison_slots(&self, acc: Lanes) -> Lanes;
    /// The value in slot `k` of the field.
    fn at_slot(&self, k: usize) -> f64;
}

impl Slots for f64 {
    const WIDTH: usize = 1;
    #[inline(always)]
    fn put_slots(&self, out: &mut [f64], k: &mut usize, n: usize, i: usize) {
        out[*k * n + i] = *self;
        *k += 1;
    }
    #[inline(always)]
    fn get_slots(state: &[f64], k: &mut usize, n: usize, i: usize) -> Self {
        let x = state[*k * n + i];
        *k += 1;
        x
    }
    #[inline(always)]
    fn poison_slots(&self, acc: Lanes) -> Lanes {
        [acc[1], acc[2], acc[3], acc[0] + self * 0.0]
    }
    #[inline(always)]
    fn at_slot(&self, _k: usize) -> f64 {
        *self
    }
}

impl<const N: usize> Slots for [f64; N]
where
    [f64; N]: Default,
{
    const WIDTH: usize = N;
    #[inline(always)]
    fn put_slots(&self, out: &mut [f64], k: &mut usize, n: usize, i: usize) {
        for x in self {
            x.put_slots(out, k, n, i);
        }
    }
    #[inline(always)]
    fn get_slots(state: &[f64], k: &mut usize, n: usize, i: usize) -> Self {
        std::array::from_fn(|_| f64::get_slots(state, k, n, i))
    }
    #[inline(always)]
    fn poison_slots(&self, acc: Lanes) -> Lanes {
        self.iter().fold(acc, |a, x| x.poison_slots(a))
    }
    #[inline(always)]
    fn at_slot(&self, k: usize) -> f64 {
        self[k]
    }
}

/// A per-joint state declared with [`joint_state!`]. Its flat layout is
/// its [`Slots`] (a nested state's fields stand where it is declared).
pub trait JointState:
    Slots + Copy + Default + std::fmt::Debug + PartialEq + Send + Sync + 'static
{
    /// The fields, in the order of the flat layout (a nested state's
    /// fields in its place, under their own names).
    const FIELDS: &'static [Field];
    /// Values per joint (the sum of the fields' widths).
    const WIDTH: usize = <Self as Slots>::WIDTH;
    /// Writes joint `i`'s values into the blocks of `out` (`n` joints).
    #[inline(always)]
    fn put(&self, out: &mut [f64], n: usize, i: usize) {
        self.put_slots(out, &mut 0, n, i);
    }
    /// Reads joint `i`'s values from the blocks of `state`.
    #[inline(always)]
    fn get(state: &[f64], n: usize, i: usize) -> Self {
        Self::get_slots(state, &mut 0, n, i)
    }
    /// NaN iff a value is not finite (one branch-free pass; NaN is
    /// absorbing, so the lanes' order of addition does not matter).
    #[inline(always)]
    fn poison(&self) -> f64 {
        let a = self.poison_slots([0.0; 4]);
        (a[0] + a[1]) + (a[2] + a[3])
    }
    /// The value of slot `k` (`0..WIDTH`, layout order).
    fn slot(&self, k: usize) -> f64 {
        self.at_slot(k)
    }
}

/// How many fields `parts` hold together (for [`concat_fields`]).
pub const fn count_fields(parts: &[&[Field]]) -> usize {
    let (mut p, mut n) = (0, 0);
    while p < parts.len() {
        n += parts[p].len();
        p += 1;
    }
    n
}

/// The fields of `parts` one after the other (`N` = [`count_fields`]): a
/// declaration's own fields and those of the states nested in it.
pub const fn concat_fields<const N: usize>(parts: &[&[Field]]) -> [Field; N] {
    let mut out = [Field {
        name: "",
        unit: "",
        width: 0,
        check: Check::Any,
    }; N];
    let (mut p, mut k) = (0, 0);
    while p < parts.len() {
        let mut j = 0;
        while j < parts[p].len() {
            out[k] = parts[p][j];
            k += 1;
            j += 1;
        }
        p += 1;
    }
    assert!(k == N, "concat_fields: N is not the number of fields");
    out
}

/// The name of slot `k` of a state's fields: the field's name, with
/// `[j]` for an array field's `j`-th value.
pub fn slot_name(fields: &[Field], k: usize) -> String {
    let mut k = k;
    for f in fields {
        if k < f.width {
            return if f.width == 1 {
                f.name.to_string()
            } else {
                format!("{}[{k}]", f.name)
            };
        }
        k -= f.width;
    }
    unreachable!("slot beyond the declared fields")
}

/// `(name, unit)` of every slot of a flat state for `n` joints, with the
/// step shell's header: `has_prev`, `t_prev`, then each field's block,
/// named `field_1..field_n` (array fields `field[j]_1..`, joints 1-based).
pub fn flat_names(fields: &[Field], n: usize, header: bool) -> Vec<(String, &'static str)> {
    let mut out = Vec::new();
    if header {
        out.push(("has_prev".to_string(), "1"));
        out.push(("t_prev".to_string(), "s"));
    }
    let width: usize = fields.iter().map(|f| f.width).sum();
    for k in 0..width {
        let name = slot_name(fields, k);
        let unit = unit_of(fields, k);
        out.extend((1..=n).map(|i| (format!("{name}_{i}"), unit)));
    }
    out
}

fn unit_of(fields: &[Field], k: usize) -> &'static str {
    let mut k = k;
    for f in fields {
        if k < f.width {
            return f.unit;
        }
        k -= f.width;
    }
    unreachable!("slot beyond the declared fields")
}

/// Checks the declared rules of every field over a flat state's blocks
/// (`n` joints, finiteness already checked), naming the first bad one as
/// `state field[i]` (joint `i`, 0-based).
pub fn check_blocks(fields: &[Field], blocks: &[f64], n: usize) -> Result<()> {
    let mut k = 0;
    for f in fields {
        for j in 0..f.width {
            for i in 0..n {
                let x = blocks[(k + j) * n + i];
                if let Some(reason) = f.check.reason(x) {
                    let name = if f.width == 1 {
                        format!("state {}[{i}]", f.name)
                    } else {
                        format!("state {}[{j}][{i}]", f.name)
                    };
                    return Err(Error::invalid(&name, x, reason));
                }
            }
        }
        k += f.width;
    }
    Ok(())
}

/// Declares a per-joint state: each field `name: type = "unit"` with an
/// optional `, check` ([`Check`] variant), in the order of the flat layout;
/// a field without a unit, `name: Type;`, is a state declared with this
/// macro nested in this one: its fields stand there in the flat layout,
/// under their own names and units.
///
/// ```ignore
/// joint_state! {
///     /// ITSMC's state of one joint.
///     pub struct ItsmcJoint {
///         /// The surface integral.
///         integral: f64 = "rad s";
///         phi: f64 = "1", Positive;
///         hist: [f64; 3] = "rad";
///     }
/// }
/// joint_state! {
///     pub struct Wider {
///         /// ItsmcJoint's fields first (`integral`, `phi`, `hist`).
///         base: ItsmcJoint;
///         offset: f64 = "rad";
///     }
/// }
/// ```
#[macro_export]
macro_rules! joint_state {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $(
                $(#[$fmeta:meta])*
                $field:ident : $ty:ty $(= $unit:literal $(, $check:ident)?)? ;
            )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, Default, PartialEq)]
        $vis struct $name {
            $(
                $(#[$fmeta])*
                $(#[doc = concat!("Unit: ", $unit, ".")])?
                pub $field: $ty,
            )*
        }

        impl $crate::control::state::Slots for $name {
            const WIDTH: usize = 0 $(+ <$ty as $crate::control::state::Slots>::WIDTH)*;

            #[inline(always)]
            #[allow(unused_variables)]
            fn put_slots(&self, out: &mut [f64], k: &mut usize, n: usize, i: usize) {
                $($crate::control::state::Slots::put_slots(&self.$field, out, k, n, i);)*
            }

            #[inline(always)]
            #[allow(unused_variables)]
            fn get_slots(state: &[f64], k: &mut usize, n: usize, i: usize) -> Self {
                $name {
                    $($field: <$ty as $crate::control::state::Slots>::get_slots(state, k, n, i),)*
                }
            }

            #[inline(always)]
            fn poison_slots(&self, acc: $crate::control::state::Lanes) -> $crate::control::state::Lanes {
                $(let acc = $crate::control::state::Slots::poison_slots(&self.$field, acc);)*
                acc
            }

            #[allow(unused_variables, unused_mut, unused_assignments)]
            fn at_slot(&self, k: usize) -> f64 {
                let mut k = k;
                $(
                    let w = <$ty as $crate::control::state::Slots>::WIDTH;
                    if k < w {
                        return $crate::control::state::Slots::at_slot(&self.$field, k);
                    }
                    k -= w;
                )*
                unreachable!("slot beyond the declared fields")
            }
        }

        impl $crate::control::state::JointState for $name {
            const FIELDS: &'static [$crate::control::state::Field] = {
                const PARTS: &[&[$crate::control::state::Field]] = &[
                    $($crate::joint_state!(@fields $field, $ty $(, $unit $(, $check)?)?),)*
                ];
                const N: usize = $crate::control::state::count_fields(PARTS);
                const ALL: [$crate::control::state::Field; N] =
                    $crate::control::state::concat_fields(PARTS);
                &ALL
            };
        }
    };
    (@fields $field:ident, $ty:ty) => {
        <$ty as $crate::control::state::JointState>::FIELDS
    };
    (@fields $field:ident, $ty:ty, $unit:literal $(, $check:ident)?) => {
        &[$crate::control::state::Field {
            name: stringify!($field),
            unit: $unit,
            width: <$ty as $crate::control::state::Slots>::WIDTH,
            check: $crate::joint_state!(@check $($check)?),
        }]
    };
    (@check) => { $crate::control::state::Check::Any };
    (@check $check:ident) => { $crate::control::state::Check::$check };
}

crate::joint_state! {
    /// The state of a law without memory: nothing (its flat state is empty).
    pub struct Stateless {}
}
