//! Typed errors of URDF loading.

use std::path::PathBuf;

/// Why a URDF could not be turned into a [`RobotModel`](crate::RobotModel).
///
/// Loading happens once, at set-up, and the message is read by a person fixing a robot file, so the
/// variants carry the offending link and joint names (as `String`s, unlike the per-tick errors of the
/// other crates, which hold only `&'static str` and numbers). Every message fits on one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The file could not be read.
    #[error("cannot read {path}: {reason}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        reason: String,
    },
    /// The text is not well-formed URDF XML (urdf-rs' message, flattened to one line).
    #[error("malformed URDF: {0}")]
    Malformed(String),
    /// The robot has no links.
    #[error("the URDF has no links")]
    NoLinks,
    /// Two links share a name.
    #[error("two links are named '{0}'")]
    DuplicateLink(String),
    /// Two joints share a name.
    #[error("two joints are named '{0}'")]
    DuplicateJoint(String),
    /// A joint names a link that does not exist.
    #[error("joint '{joint}' names unknown link '{link}'")]
    UnknownLink {
        /// The joint.
        joint: String,
        /// The missing link.
        link: String,
    },
    /// A link is the child of two joints (the links do not form a tree).
    #[error("link '{link}' is the child of two joints, '{first}' and '{second}'")]
    SeveralParents {
        /// The link.
        link: String,
        /// One joint.
        first: String,
        /// The other joint.
        second: String,
    },
    /// More than one link has no parent joint.
    #[error("the URDF has several root links: {}", .0.join(", "))]
    SeveralRoots(Vec<String>),
    /// The joints form a cycle (no root, or links unreachable from the root).
    #[error("the joints form a cycle through link '{0}'")]
    Cycle(String),
    /// A joint type this library does not model.
    #[error("joint '{joint}' has unsupported type '{kind}' (supported: revolute, continuous, prismatic, fixed)")]
    UnsupportedJointType {
        /// The joint.
        joint: String,
        /// Its URDF type.
        kind: &'static str,
    },
    /// A joint feature this library does not model.
    #[error("joint '{joint}' uses <{feature}>, which is not supported")]
    UnsupportedFeature {
        /// The joint.
        joint: String,
        /// The URDF element.
        feature: &'static str,
    },
    /// A moving joint's axis is (numerically) zero.
    #[error("joint '{0}' has a zero axis")]
    ZeroAxis(String),
    /// A link's mass is negative.
    #[error("link '{link}' has negative mass {mass}")]
    NegativeMass {
        /// The link.
        link: String,
        /// Its mass, kg.
        mass: f64,
    },
    /// A massive link's rotational inertia is not positive definite (or a massless link's is not
    /// positive semidefinite).
    #[error("link '{link}' has an inertia that is not positive definite (smallest eigenvalue {min_eigenvalue:e} kg m^2)")]
    InertiaNotPositiveDefinite {
        /// The link.
        link: String,
        /// The smallest eigenvalue of its inertia tensor, kg m².
        min_eigenvalue: f64,
    },
    /// A number is NaN or infinite where a finite value is required.
    #[error("{what} of {owner} '{name}' is not a finite number")]
    NonFinite {
        /// `"link"` or `"joint"`.
        owner: &'static str,
        /// The link's or joint's name.
        name: String,
        /// Which number (`"origin xyz"`, `"mass"`, …).
        what: &'static str,
    },
    /// A joint's position limits are reversed or NaN, or a velocity/effort limit is negative or NaN.
    #[error("joint '{joint}' has invalid limits ({reason})")]
    InvalidLimits {
        /// The joint.
        joint: String,
        /// What is wrong.
        reason: &'static str,
    },
    /// The settings of the loader are invalid.
    #[error("invalid load settings: {0}")]
    InvalidSettings(&'static str),
}
