//! Closed-form inverse dynamics of an elbow arm, from Lagrange's equations:
//! the crate's tests check it against [`SerialChain::rnea_into`] (an
//! identity from a different method), and the floor tool's `closed_form`
//! mode times the in-step callback with it in RNEA's place (feature
//! `instep-floor`; docs/speed.md, "A closed form"). Not in a release build:
//! it rounds differently from RNEA, so a controller built on it would give
//! other numbers.
//!
//! The arm (the paper's 3-joint arm, `SerialChain::default_arm`, is one):
//! joint 1 turns about the world's vertical through the base; joints 2 and
//! 3 turn about their frames' `-y`, parallel, horizontal at every pose;
//! link 3's origin is on link 2's `x` axis, a distance `l2` out; link `i`'s
//! centre of mass is on its `x` axis, `r_i` out (link 1's on the vertical);
//! every inertia is diagonal in its link frame; no fixed rotations,
//! armature, damping or friction; gravity `g` straight down.
//!
//! With `c_i = cos q_i`, `s_i = sin q_i`, `c23 = cos(q2 + q3)`,
//! `s23 = sin(q2 + q3)`, link 2 turns at `(q1' s2, -q2', q1' c2)` in its
//! frame and link 3 at `(q1' s23, -(q2' + q3'), q1' c23)`; the centres of
//! mass lie `r2 c2` and `l2 c2 + r3 c23` from the vertical. The kinetic
//! energy is `T = A q1'^2 / 2 + M22 q2'^2 / 2 + M23 q2' q3' + M33 q3'^2 / 2`
//! with (`h = m3 l2 r3`, `P2 = Izz2 + m2 r2^2 + m3 l2^2`,
//! `P3 = Izz3 + m3 r3^2`)
//!
//! - `A = Izz1 + Ixx2 s2^2 + P2 c2^2 + Ixx3 s23^2 + P3 c23^2 + 2 h c2 c23`,
//! - `M22 = Iyy2 + m2 r2^2 + Iyy3 + m3 (l2^2 + r3^2) + 2 h c3`,
//! - `M23 = Iyy3 + m3 r3^2 + h c3`, `M33 = Iyy3 + m3 r3^2`,
//!
//! and the potential `V = g (m2 r2 s2 + m3 (l2 s2 + r3 s23))`. Lagrange's
//! equations, with `A2 = dA/dq2`, `A3 = dA/dq3`, give
//!
//! - `tau1 = A q1'' + (A2 q2' + A3 q3') q1'`,
//! - `tau2 = M22 q2'' + M23 q3'' - h s3 (2 q2' + q3') q3' - A2 q1'^2 / 2
//!   + g ((m2 r2 + m3 l2) c2 + m3 r3 c23)`,
//! - `tau3 = M23 q2'' + M33 q3'' + h s3 q2'^2 - A3 q1'^2 / 2 + g m3 r3 c23`,
//!
//! where `A2 = 2 s2 c2 (Ixx2 - P2) + 2 s23 c23 (Ixx3 - P3) - 2 h (s2 c23 + c2 s23)`
//! and `A3 = 2 s23 c23 (Ixx3 - P3) - 2 h c2 s23`.
//! Joint 1's angle enters nowhere, so the closed form takes two `sin_cos`
//! where RNEA takes three.

use super::SerialChain;

/// The constants of an elbow arm's closed form (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElbowArm {
    izz1: f64,
    ixx2: f64,
    p2: f64,
    ixx3: f64,
    p3: f64,
    h: f64,
    /// `M22` less `2 h c3`.
    m22: f64,
    /// `M33`, and `M23` less `h c3`.
    m33: f64,
    /// `g (m2 r2 + m3 l2)`.
    g2: f64,
    /// `g m3 r3`.
    g3: f64,
}

impl ElbowArm {
    /// The closed form of `chain`, or `None` if the chain is not an elbow
    /// arm in the exact sense of the module doc (every zero it needs is an
    /// exact zero).
    pub fn from_chain(chain: &SerialChain) -> Option<ElbowArm> {
        let d = &chain.data;
        let gravity = chain.gravity();
        if d.len() != 3 || gravity.x != 0.0 || gravity.y != 0.0 || gravity.z > 0.0 {
            return None;
        }
        let plain = d.iter().all(|l| {
            let i = l.inertia;
            l.fixed_is_identity
                && l.armature == 0.0
                && l.damping == 0.0
                && l.frictionloss == 0.0
                && i[(0, 1)] == 0.0
                && i[(0, 2)] == 0.0
                && i[(1, 2)] == 0.0
        });
        let minus_y =
            |l: &super::chain::LinkData| l.axis.x == 0.0 && l.axis.y == -1.0 && l.axis.z == 0.0;
        let on_x = |v: &nalgebra::Vector3<f64>| v.y == 0.0 && v.z == 0.0;
        let ok = plain
            && d[0].axis.x == 0.0
            && d[0].axis.y == 0.0
            && d[0].axis.z == 1.0
            && d[0].com.x == 0.0
            && d[0].com.y == 0.0
            && d[1].origin.x == 0.0
            && d[1].origin.y == 0.0
            && minus_y(&d[1])
            && minus_y(&d[2])
            && on_x(&d[1].com)
            && on_x(&d[2].com)
            && on_x(&d[2].origin);
        if !ok {
            return None;
        }
        let g = -gravity.z;
        let (m2, r2, l2) = (d[1].mass, d[1].com.x, d[2].origin.x);
        let (m3, r3) = (d[2].mass, d[2].com.x);
        let (i2, i3) = (d[1].inertia, d[2].inertia);
        Some(ElbowArm {
            izz1: d[0].inertia[(2, 2)],
            ixx2: i2[(0, 0)],
            p2: i2[(2, 2)] + m2 * r2 * r2 + m3 * l2 * l2,
            ixx3: i3[(0, 0)],
            p3: i3[(2, 2)] + m3 * r3 * r3,
            h: m3 * l2 * r3,
            m22: i2[(1, 1)] + m2 * r2 * r2 + i3[(1, 1)] + m3 * (l2 * l2 + r3 * r3),
            m33: i3[(1, 1)] + m3 * r3 * r3,
            g2: g * (m2 * r2 + m3 * l2),
            g3: g * m3 * r3,
        })
    }

    /// `M(q) qdd + C(q, qd) qd + g(q)` (without `g` unless `with_gravity`;
    /// `None` for zero), what [`SerialChain::rnea_into`] computes, into
    /// `tau`. Slices of length 3.
    pub fn inverse_dynamics_into(
        &self,
        q: &[f64],
        qd: Option<&[f64]>,
        qdd: Option<&[f64]>,
        with_gravity: bool,
        tau: &mut [f64],
    ) {
        let (s2, c2) = q[1].sin_cos();
        let (s3, c3) = q[2].sin_cos();
        let c23 = c2 * c3 - s2 * s3;
        let s23 = s2 * c3 + c2 * s3;
        let [v1, v2, v3] = qd.map_or([0.0; 3], |v| [v[0], v[1], v[2]]);
        let [a1, a2, a3] = qdd.map_or([0.0; 3], |a| [a[0], a[1], a[2]]);
        let h = self.h;
        let k2 = self.ixx2 - self.p2;
        let k3 = self.ixx3 - self.p3;
        let big_a = self.izz1
            + self.ixx2 * s2 * s2
            + self.p2 * c2 * c2
            + self.ixx3 * s23 * s23
            + self.p3 * c23 * c23
            + 2.0 * h * c2 * c23;
        let a_3 = 2.0 * s23 * c23 * k3 - 2.0 * h * c2 * s23;
        let a_2 = 2.0 * s2 * c2 * k2 + 2.0 * s23 * c23 * k3 - 2.0 * h * (s2 * c23 + c2 * s23);
        let m22 = self.m22 + 2.0 * h * c3;
        let m23 = self.m33 + h * c3;
        let (g2, g3) = if with_gravity {
            (self.g2 * c2 + self.g3 * c23, self.g3 * c23)
        } else {
            (0.0, 0.0)
        };
        tau[0] = big_a * a1 + (a_2 * v2 + a_3 * v3) * v1;
        tau[1] = m22 * a2 + m23 * a3 - h * s3 * (2.0 * v2 + v3) * v3 - 0.5 * a_2 * v1 * v1 + g2;
        tau[2] = m23 * a2 + self.m33 * a3 + h * s3 * v2 * v2 - 0.5 * a_3 * v1 * v1 + g3;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::dynamics::Workspace;
    use crate::model::Link;

    /// A deterministic spread of states: angles over several turns, rates
    /// and accelerations of both signs.
    fn states() -> impl Iterator<Item = [[f64; 3]; 3]> {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        (0..500).map(move |_| {
            let q = [7.0 * next(), 7.0 * next(), 7.0 * next()];
            let qd = [4.0 * next(), 4.0 * next(), 4.0 * next()];
            let qdd = [20.0 * next(), 20.0 * next(), 20.0 * next()];
            [q, qd, qdd]
        })
    }

    #[test]
    fn the_closed_form_is_rnea_on_the_default_arm_up_to_rounding() {
        let chain = SerialChain::default_arm();
        let arm = ElbowArm::from_chain(&chain).expect("the default arm is an elbow arm");
        let mut ws = Workspace::new(3);
        let mut worst = 0.0f64;
        for [q, qd, qdd] in states() {
            for with_gravity in [true, false] {
                for (v, a) in [
                    (Some(&qd[..]), Some(&qdd[..])),
                    (None, Some(&qdd[..])),
                    (Some(&qd[..]), None),
                ] {
                    let (mut by_rnea, mut closed) = ([0.0; 3], [0.0; 3]);
                    chain.rnea_into(&mut ws, &q, v, a, with_gravity, &mut by_rnea);
                    arm.inverse_dynamics_into(&q, v, a, with_gravity, &mut closed);
                    for j in 0..3 {
                        // Some twenty terms of up to a few hundred N m, each rounded
                        // (eps 2.2e-16): the two methods differ by about 1e-13.
                        let err = (by_rnea[j] - closed[j]).abs();
                        worst = worst.max(err);
                        assert!(
                            err <= 1e-12,
                            "joint {j} at q {q:?}: {} vs {}",
                            by_rnea[j],
                            closed[j]
                        );
                    }
                }
            }
        }
        assert!(
            worst > 0.0,
            "the two methods never differed in rounding: not two methods"
        );
    }

    #[test]
    fn the_closed_form_is_rnea_on_an_arm_with_other_constants() {
        let mut links: Vec<Link> = SerialChain::default_arm().links().to_vec();
        links[0].origin = [0.0, 0.0, 0.1];
        links[0].com = [0.0, 0.0, 0.3];
        links[0].inertia = [0.12, 0.1, 0.05, 0.0, 0.0, 0.0];
        links[1].origin = [0.0, 0.0, 0.7];
        links[1].mass = 4.0;
        links[1].com = [0.21, 0.0, 0.0];
        links[1].inertia = [0.04, 0.2, 0.17, 0.0, 0.0, 0.0];
        links[2].origin = [0.45, 0.0, 0.0];
        links[2].mass = 2.5;
        links[2].com = [-0.05, 0.0, 0.0];
        links[2].inertia = [0.01, 0.09, 0.085, 0.0, 0.0, 0.0];
        let chain = SerialChain::new("other", links, [0.0, 0.0, -3.7], [0.4, 0.0, 0.0]).unwrap();
        let arm = ElbowArm::from_chain(&chain).expect("still an elbow arm");
        let mut ws = Workspace::new(3);
        for [q, qd, qdd] in states() {
            let (mut by_rnea, mut closed) = ([0.0; 3], [0.0; 3]);
            chain.rnea_into(&mut ws, &q, Some(&qd), Some(&qdd), true, &mut by_rnea);
            arm.inverse_dynamics_into(&q, Some(&qd), Some(&qdd), true, &mut closed);
            for j in 0..3 {
                assert!(
                    (by_rnea[j] - closed[j]).abs() <= 1e-12,
                    "joint {j}: {by_rnea:?} vs {closed:?}"
                );
            }
        }
    }

    #[test]
    fn a_chain_of_another_shape_has_no_closed_form() {
        let base = SerialChain::default_arm().links().to_vec();
        let mut cases: Vec<(&str, Vec<Link>)> = Vec::new();
        let mut off_axis = base.clone();
        off_axis[2].com = [0.3, 0.01, 0.0];
        cases.push(("centre of mass off the link's axis", off_axis));
        let mut product = base.clone();
        product[1].inertia[3] = 1e-3;
        cases.push(("a product of inertia", product));
        let mut armature = base.clone();
        armature[2].armature = 0.1;
        cases.push(("armature", armature));
        let mut tilted = base.clone();
        tilted[1].axis = [0.0, 1.0, 0.0];
        cases.push(("joint 2 about +y", tilted));
        let mut four = base.clone();
        four.push(base[2].clone());
        cases.push(("four links", four));
        for (what, links) in cases {
            let chain = SerialChain::new(what, links, [0.0, 0.0, -9.81], [0.6, 0.0, 0.0]).unwrap();
            assert!(ElbowArm::from_chain(&chain).is_none(), "{what}");
        }
        let sideways =
            SerialChain::new("sideways", base, [0.0, 9.81, 0.0], [0.6, 0.0, 0.0]).unwrap();
        assert!(
            ElbowArm::from_chain(&sideways).is_none(),
            "gravity not along -z"
        );
    }
}
