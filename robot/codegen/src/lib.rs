//! # hylo-robot-codegen
//!
//! Straight-line Rust kinematics generated from a kinematic tree ([`RobotModel`]); `robot/build.rs`
//! is a thin shim over [`generate`].
//!
//! The output is one Rust file (no allocation, no loop over a tree, no panic) with:
//! - `NQ`, `NV`, `DOF`, `NFRAMES`, `TOTAL_MASS`, `BASE`, the joint table `JOINTS` (names, kinds,
//!   axes, limits), `SUBTREE_MASS` and `FRAME_NAMES`, as named-field constant literals;
//! - `forward_kinematics(q: &[f64; NQ], s: &mut State)`: the world placements of the requested
//!   frames, every joint's world axis and origin, each joint subtree's first moment
//!   $h_j = \sum_{b \in S_j} m_b c_b$ and the centre of mass;
//! - `frame_jacobian(s, frame, out)` (dispatching to one function per frame) and
//!   `com_jacobian(s, out)`, writing 6×NV and 3×NV matrices.
//!
//! The kinematics are those of `hylo-robot`'s conventions: $q$ = base position, unit quaternion
//! (x, y, z, w), joint coordinates; Jacobian columns for the world-frame base linear and angular
//! velocity, then the joint rates. Every body gets a *joint-aligned* frame (its link frame turned by a
//! constant rotation so that its joint axis is $z$), so each joint costs one `sin_cos` and 12
//! multiplies; constant transforms are pre-multiplied and constant-folded at generation time (no
//! multiplication by 0 or ±1 is emitted), and code nobody reads is dropped (a wheel whose centre of
//! mass lies on its axis costs nothing in the forward kinematics). Blocks are headed by comments
//! naming the joint and its axis, variables are named by frame (`world_from_thigh_lf_x`).
//!
//! The generated file refers to `crate::{BaseKind, JointKind, JointLimits}` and
//! `super::GeneratedJoint` of `hylo-robot`, where it is `include!`d.
#![warn(missing_docs)]

mod emit;
mod generate;

use hylo_robot_model::RobotModel;

/// What to generate.
#[derive(Clone, Debug)]
pub struct CodegenSpec<'a> {
    /// The URDF's path as printed in the header (e.g. `urdf/pholus.urdf`).
    pub source: &'a str,
    /// SHA-256 of the URDF's bytes, hex, printed in the header.
    pub source_sha256: &'a str,
    /// Names of the frames (URDF links) to place, in order; their indices are the `Frame` enum's.
    pub frames: &'a [&'a str],
}

/// Why generation failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CodegenError {
    /// A requested frame is not a link of the model.
    #[error("the model has no frame (link) named '{0}'")]
    UnknownFrame(String),
    /// A frame was requested twice.
    #[error("frame '{0}' requested twice")]
    DuplicateFrame(String),
    /// No frames were requested.
    #[error("no frames requested")]
    NoFrames,
    /// The generated tokens did not parse as Rust (a generator bug).
    #[error("generated code does not parse: {0}")]
    Unparsable(String),
}

/// Generates the kinematics of `model` as formatted Rust source, headed by
/// `// @generated from <source> (sha256 <hash>). Do not edit.` (no timestamp, so that the output
/// changes only when the model or the generator does).
///
/// # Errors
/// [`CodegenError`] for unknown or duplicate frames; [`CodegenError::Unparsable`] would be a bug.
pub fn generate(model: &RobotModel, spec: &CodegenSpec<'_>) -> Result<String, CodegenError> {
    let items = generate::generate_items(model, spec)?;
    let file: syn::File =
        syn::parse2(items).map_err(|e| CodegenError::Unparsable(e.to_string()))?;
    let body = emit::expand_comments(&prettyplease::unparse(&file));
    let frames = spec.frames.join(", ");
    Ok(format!(
        "// @generated from {} (sha256 {}). Do not edit.\n\
         //\n\
         // Analytic kinematics of robot '{}' ({} joints), frames {}.\n\
         // Written by hylo-robot-codegen from robot/build.rs at every build where the URDF or the\n\
         // generator changes. Body frames below are joint-aligned (the URDF link frame turned so\n\
         // that z is the joint axis); the frames placed for the caller are the URDF ones.\n\
         // Snapshot: robot/generated/, refreshed with\n\
         // `UPDATE_SNAPSHOTS=1 cargo test -p hylo-robot --test it generated_snapshot`.\n\n{}",
        spec.source,
        spec.source_sha256,
        model.name(),
        model.dof(),
        frames,
        body
    ))
}
