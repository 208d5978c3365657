//! Serial-chain description of an arm of revolute joints, loadable from TOML.
//!
//! Each link carries the joint that moves it: the joint's origin and axis are
//! given in the parent link's frame (the world for the first link), then the
//! link frame is the parent frame translated to `origin`, turned by the fixed
//! `rpy` (or the unit quaternion `quat`) and then by `q` about `axis`. Mass
//! properties are in the link frame; `armature` is the rotor inertia that the
//! joint adds to the diagonal of `M(q)` (the simulator's `armature`), and
//! `damping` and `frictionloss` the joint friction the nominal model knows
//! (zero unless it says so: by default the simulator's joint friction is a
//! plant effect the controller does not know).

use std::path::Path;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use serde::{Deserialize, Serialize};

use super::rotation;
use super::shape::{self, Along, LinkShape, Turn};
use crate::error::{rule, Error, Result};

/// One link of the chain, with the revolute joint that moves it.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Link {
    /// Link name (free text).
    #[serde(default)]
    pub name: String,
    /// Joint origin in the parent frame, metres.
    pub origin: [f64; 3],
    /// Fixed roll-pitch-yaw of the joint frame in the parent frame, radians.
    #[serde(default)]
    pub rpy: [f64; 3],
    /// Fixed rotation of the joint frame in the parent frame as a quaternion
    /// `[w, x, y, z]` (scalar first, the simulator's order; normalised on load), instead of `rpy`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quat: Option<[f64; 4]>,
    /// Joint axis in the joint frame (normalised on load; must be non-zero).
    pub axis: [f64; 3],
    /// Link mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, metres.
    pub com: [f64; 3],
    /// Inertia about the centre of mass in the link frame,
    /// `[ixx, iyy, izz, ixy, ixz, iyz]`, kg m^2.
    pub inertia: [f64; 6],
    /// Rotor inertia reflected to the joint, kg m^2 (>= 0): added to `M_ii`.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub armature: f64,
    /// Viscous joint damping the nominal model knows, N m s/rad (>= 0):
    /// RNEA adds `damping * qd_i` to joint `i`'s torque (the simulator's
    /// joint `damping`, whose passive force is `-damping * qd_i`).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub damping: f64,
    /// Dry (Coulomb) joint friction the nominal model knows, N m (>= 0):
    /// RNEA adds `frictionloss * sign(qd_i)` (zero at `qd_i = 0`) to joint
    /// `i`'s torque, the simulator's joint `frictionloss` while the joint
    /// slides.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub frictionloss: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl Link {
    /// The inertia tensor about the centre of mass as a matrix.
    pub fn inertia_matrix(&self) -> Matrix3<f64> {
        let [xx, yy, zz, xy, xz, yz] = self.inertia;
        Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
    }
}

/// The TOML form of a chain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ChainFile {
    #[serde(default)]
    name: String,
    #[serde(default = "default_gravity")]
    gravity: [f64; 3],
    end_effector: [f64; 3],
    links: Vec<Link>,
}

fn default_gravity() -> [f64; 3] {
    [0.0, 0.0, -9.81]
}

/// Precomputed per-link quantities used by the recursions.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LinkData {
    pub origin: Vector3<f64>,
    pub fixed: Matrix3<f64>,
    /// `rpy` is zero: `fixed` is the identity and the recursions skip it.
    pub fixed_is_identity: bool,
    /// The axis as a coordinate axis, when it is one (faster turns).
    pub basis_axis: Option<rotation::BasisAxis>,
    pub axis: Vector3<f64>,
    pub mass: f64,
    pub com: Vector3<f64>,
    pub inertia: Matrix3<f64>,
    /// First moment `mass * com` about the joint origin, link frame.
    pub first_moment: Vector3<f64>,
    /// Rotational inertia about the joint origin (not the centre of mass),
    /// link frame: `inertia + mass (|c|^2 E - c c^T)`.
    pub inertia_origin: Matrix3<f64>,
    pub armature: f64,
    pub damping: f64,
    pub frictionloss: f64,
    /// Which of the constants above have exact zeros the recursions skip.
    pub shape: shape::LinkShape,
}

/// A validated serial chain of revolute joints.
#[derive(Debug, Clone, PartialEq)]
pub struct SerialChain {
    name: String,
    links: Vec<Link>,
    gravity: Vector3<f64>,
    end_effector: Vector3<f64>,
    pub(crate) data: Vec<LinkData>,
}

impl SerialChain {
    /// Builds a chain, validating every link.
    pub fn new(
        name: &str,
        links: Vec<Link>,
        gravity: [f64; 3],
        end_effector: [f64; 3],
    ) -> Result<Self> {
        if links.is_empty() {
            return Err(Error::invalid(
                "links",
                0,
                "a chain needs at least one link",
            ));
        }
        for (k, g) in gravity.iter().enumerate() {
            rule::finite(&format!("gravity[{k}]"), *g)?;
        }
        for (k, p) in end_effector.iter().enumerate() {
            rule::finite(&format!("end_effector[{k}]"), *p)?;
        }
        let mut data = Vec::with_capacity(links.len());
        for (i, link) in links.iter().enumerate() {
            data.push(validate_link(i, link)?);
        }
        Ok(SerialChain {
            name: name.to_string(),
            links,
            gravity: Vector3::from(gravity),
            end_effector: Vector3::from(end_effector),
            data,
        })
    }

    /// The project's default anthropomorphic RRR arm (an assumption: the
    /// paper's robot parameters are not published; see `models/arm3dof/README.md`).
    pub fn default_arm() -> Self {
        // name, joint origin, axis, mass, centre of mass, inertia [ixx, iyy, izz, ixy, ixz, iyz]
        #[rustfmt::skip]
        let table = [
            ("link1", [0.0, 0.0, 0.0],  [0.0, 0.0, 1.0],  20.0, [0.0, 0.0, 0.225], [0.3695, 0.3695, 0.064, 0.0, 0.0, 0.0]),
            ("link2", [0.0, 0.0, 0.45], [0.0, -1.0, 0.0], 15.0, [0.30, 0.0, 0.0],  [0.01875, 0.459375, 0.459375, 0.0, 0.0, 0.0]),
            ("link3", [0.60, 0.0, 0.0], [0.0, -1.0, 0.0], 10.0, [0.30, 0.0, 0.0],  [0.008, 0.304, 0.304, 0.0, 0.0, 0.0]),
        ];
        let links = table.map(|(name, origin, axis, mass, com, inertia)| Link {
            name: name.into(),
            origin,
            rpy: [0.0; 3],
            axis,
            mass,
            com,
            inertia,
            ..Link::default()
        });
        SerialChain::new("arm3dof", links.into(), [0.0, 0.0, -9.81], [0.60, 0.0, 0.0])
            .expect("the built-in arm is valid")
    }

    /// Parses a chain from TOML text; `source_name` names it in errors.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self> {
        let file: ChainFile =
            toml::from_str(text).map_err(|e| Error::toml(&e, text, source_name))?;
        SerialChain::new(&file.name, file.links, file.gravity, file.end_effector).map_err(|e| {
            let key = e.param_name().unwrap_or_default().to_string();
            e.in_file(text, source_name, &key)
        })
    }

    /// Reads a chain from a TOML file.
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// The chain as TOML text (round-trips through [`Self::from_toml_str`]).
    pub fn to_toml(&self) -> String {
        let file = ChainFile {
            name: self.name.clone(),
            gravity: self.gravity.into(),
            end_effector: self.end_effector.into(),
            links: self.links.clone(),
        };
        toml::to_string(&file).expect("a chain serialises")
    }

    /// The same chain with every link's mass and inertia tensor multiplied by
    /// `scale` (centres of mass unchanged): M, C and g all scale by `scale`.
    /// Armatures are kept (as the MjSpec plant's `mass_scale` keeps them).
    pub fn scaled(&self, scale: f64) -> Result<Self> {
        rule::positive("scale", scale)?;
        let links = self
            .links
            .iter()
            .map(|l| Link {
                mass: l.mass * scale,
                inertia: l.inertia.map(|x| x * scale),
                ..l.clone()
            })
            .collect();
        SerialChain::new(
            &self.name,
            links,
            self.gravity.into(),
            self.end_effector.into(),
        )
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// The chain's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The links as given.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// Gravity in the base frame, m/s^2.
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// End-effector point in the last link's frame.
    pub fn end_effector_offset(&self) -> Vector3<f64> {
        self.end_effector
    }
}

fn validate_link(i: usize, link: &Link) -> Result<LinkData> {
    let tag = |field: &str| format!("links[{i}].{field}");
    for (field, v) in [
        ("origin", &link.origin),
        ("rpy", &link.rpy),
        ("axis", &link.axis),
        ("com", &link.com),
    ] {
        for (k, x) in v.iter().enumerate() {
            rule::finite(&format!("{}[{k}]", tag(field)), *x)?;
        }
    }
    rule::positive(&tag("mass"), link.mass)?;
    for (field, v) in [
        ("armature", link.armature),
        ("damping", link.damping),
        ("frictionloss", link.frictionloss),
    ] {
        rule::finite(&tag(field), v)?;
        if v < 0.0 {
            return Err(Error::invalid(&tag(field), v, "must be >= 0"));
        }
    }
    let fixed = match link.quat {
        None => rotation::rpy(link.rpy[0], link.rpy[1], link.rpy[2]),
        Some(quat) => {
            for (k, x) in quat.iter().enumerate() {
                rule::finite(&format!("{}[{k}]", tag("quat")), *x)?;
            }
            if link.rpy != [0.0; 3] {
                return Err(Error::invalid(
                    &tag("quat"),
                    format!("{quat:?}"),
                    "give either `rpy` or `quat`, not both",
                ));
            }
            rotation::quat(quat).ok_or_else(|| {
                Error::invalid(
                    &tag("quat"),
                    format!("{quat:?}"),
                    "must be a non-zero quaternion",
                )
            })?
        }
    };
    let axis = Vector3::from(link.axis);
    let norm = axis.norm();
    if norm < 1e-12 {
        return Err(Error::invalid(
            &tag("axis"),
            format!("{:?}", link.axis),
            "must be a non-zero vector",
        ));
    }
    for (k, x) in link.inertia.iter().enumerate() {
        rule::finite(&format!("{}[{k}]", tag("inertia")), *x)?;
    }
    let inertia = link.inertia_matrix();
    let eig = SymmetricEigen::new(inertia).eigenvalues;
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    if a <= 0.0 || b <= 0.0 || c <= 0.0 {
        return Err(Error::invalid(
            &tag("inertia"),
            format!("{:?}", link.inertia),
            "must be positive definite",
        ));
    }
    let tol = 1e-12 * (a + b + c);
    if a + b + tol < c || a + c + tol < b || b + c + tol < a {
        return Err(Error::invalid(
            &tag("inertia"),
            format!("{:?}", link.inertia),
            "principal moments must satisfy the triangle inequality",
        ));
    }
    let com = Vector3::from(link.com);
    let origin = Vector3::from(link.origin);
    let fixed_is_identity = fixed == Matrix3::identity();
    let basis_axis = rotation::BasisAxis::of(&(axis / norm));
    let [_, _, _, ixy, ixz, iyz] = link.inertia;
    let shape = LinkShape {
        turn: basis_axis.filter(|_| fixed_is_identity).map(Turn),
        origin: Along::of(&origin),
        com: Along::of(&com),
        diagonal_inertia: ixy == 0.0 && ixz == 0.0 && iyz == 0.0,
    };
    Ok(LinkData {
        origin,
        fixed_is_identity,
        basis_axis,
        fixed,
        axis: axis / norm,
        mass: link.mass,
        com,
        inertia,
        first_moment: com * link.mass,
        inertia_origin: inertia
            + (Matrix3::identity() * com.dot(&com) - com * com.transpose()) * link.mass,
        armature: link.armature,
        damping: link.damping,
        frictionloss: link.frictionloss,
        shape,
    })
}
