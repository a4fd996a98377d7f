//! RobotModel → straight-line kinematics.
//!
//! Every body gets a *joint-aligned* frame: its URDF link frame turned by a constant rotation $B_b$
//! so that its joint axis is the local $z$. A joint then moves its body by $R_z(q)$ (12 multiplies
//! on two columns, the third column and the origin untouched), and every constant transform out of
//! the body is pre-rotated by $B_b^\top$ at generation time. $B_b$ is chosen so that the constant
//! rotation between a joint-aligned frame and its parent's is a signed permutation (or the identity
//! when the two axes are parallel, as along a leg's pitch chain), which constant-folds to aliases.

use std::collections::{HashMap, HashSet};

use hylo_robot_model::{BaseKind, FrameId, JointKind, RobotModel};
use nalgebra::{Matrix3, Vector3};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::emit::{float, ident, snap, Coef, Program, V3};
use crate::{CodegenError, CodegenSpec};

/// Columns and origin of a frame in the world, as generated-code vectors.
#[derive(Clone, Debug)]
struct Frame4 {
    cols: [V3; 3],
    p: V3,
}

fn snap_m(m: Matrix3<f64>) -> Matrix3<f64> {
    m.map(snap)
}

fn snap_v(v: Vector3<f64>) -> Vector3<f64> {
    v.map(snap)
}

/// A rotation C with C e_z = a (a unit): a signed permutation when a is a signed basis vector.
fn align_z_to(a: &Vector3<f64>) -> Matrix3<f64> {
    let a = snap_v(*a);
    let cols =
        |x: Vector3<f64>, y: Vector3<f64>, z: Vector3<f64>| Matrix3::from_columns(&[x, y, z]);
    let (ex, ey, ez) = (Vector3::x(), Vector3::y(), Vector3::z());
    if a == ez {
        Matrix3::identity()
    } else if a == -ez {
        cols(ex, -ey, -ez)
    } else if a == ex {
        cols(ey, ez, ex)
    } else if a == -ex {
        cols(ez, ey, -ex)
    } else if a == ey {
        cols(ez, ex, ey)
    } else if a == -ey {
        cols(ex, ez, -ey)
    } else {
        // Smallest rotation taking e_z to a (a is not ±e_z here).
        nalgebra::Rotation3::rotation_between(&ez, &a)
            .map(|r| r.into_inner())
            .unwrap_or_else(|| cols(ex, -ey, -ez))
    }
}

/// Snake-case identifier fragment of a URDF name.
fn fragment(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    s
}

/// CamelCase identifier of a URDF name.
fn camel(name: &str) -> String {
    let mut out = String::new();
    for part in fragment(name).split('_').filter(|p| !p.is_empty()) {
        let mut chars = part.chars();
        if let Some(c) = chars.next() {
            out.push(c.to_ascii_uppercase());
            out.extend(chars);
        }
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, 'F');
    }
    out
}

/// Hands out unique variable-name stems.
#[derive(Default)]
struct Names(HashSet<String>);

impl Names {
    fn unique(&mut self, stem: &str) -> String {
        let mut name = stem.to_owned();
        let mut k = 2;
        while !self.0.insert(name.clone()) {
            name = format!("{stem}_{k}");
            k += 1;
        }
        name
    }
}

fn axis_label(a: &Vector3<f64>) -> String {
    let a = snap_v(*a);
    for (v, l) in [
        (Vector3::x(), "x"),
        (Vector3::y(), "y"),
        (Vector3::z(), "z"),
    ] {
        if a == v {
            return format!("+{l}");
        }
        if a == -v {
            return format!("-{l}");
        }
    }
    format!("({:.6}, {:.6}, {:.6})", a.x, a.y, a.z)
}

/// Everything the generator derives from the model.
struct Plan<'m> {
    model: &'m RobotModel,
    frames: Vec<FrameId>,
    /// Joint-aligned basis of each body: link frame → aligned frame.
    basis: Vec<Matrix3<f64>>,
    /// Per joint: rotation and translation of its joint frame (z = axis) in the parent's aligned frame.
    joint_rot: Vec<Matrix3<f64>>,
    joint_trans: Vec<Vector3<f64>>,
}

fn plan<'m>(model: &'m RobotModel, spec: &CodegenSpec<'_>) -> Result<Plan<'m>, CodegenError> {
    let mut frames = Vec::new();
    for name in spec.frames {
        let id = model
            .frame_id(name)
            .ok_or_else(|| CodegenError::UnknownFrame((*name).to_owned()))?;
        if frames.contains(&id) {
            return Err(CodegenError::DuplicateFrame((*name).to_owned()));
        }
        frames.push(id);
    }
    if frames.is_empty() {
        return Err(CodegenError::NoFrames);
    }
    let nb = model.bodies().len();
    let mut basis = vec![Matrix3::identity(); nb];
    let mut joint_rot = Vec::with_capacity(model.dof());
    let mut joint_trans = Vec::with_capacity(model.dof());
    for joint in model.joints() {
        let bp = basis[joint.parent.0];
        let rt = *joint.parent_from_joint.rotation.matrix();
        let a_parent_aligned = bp.transpose() * rt * joint.axis.into_inner();
        let c = snap_m(align_z_to(&a_parent_aligned));
        joint_rot.push(c);
        joint_trans.push(snap_v(
            bp.transpose() * joint.parent_from_joint.translation.vector,
        ));
        basis[joint.body.0] = snap_m(rt.transpose() * bp * c);
    }
    Ok(Plan {
        model,
        frames,
        basis,
        joint_rot,
        joint_trans,
    })
}

/// `Σ_i m[i][col] frame.cols[i]`: column `col` of `frame.rot · m`.
fn rotate_col(frame: &Frame4, m: &Matrix3<f64>, col: usize) -> Vec<(Coef, V3)> {
    (0..3)
        .map(|i| (Coef::Const(m[(i, col)]), frame.cols[i].clone()))
        .collect()
}

/// `Σ_i v[i] frame.cols[i]`.
fn rotate_vec(frame: &Frame4, v: &Vector3<f64>) -> Vec<(Coef, V3)> {
    (0..3)
        .map(|i| (Coef::Const(v[i]), frame.cols[i].clone()))
        .collect()
}

/// An unsuffixed integer literal (`6`, not `6usize`).
fn u(x: usize) -> Literal {
    Literal::usize_unsuffixed(x)
}

fn var(name: &str) -> V3 {
    V3::Var {
        name: name.to_owned(),
        neg: false,
    }
}

/// The body of `forward_kinematics`.
fn forward_kinematics_body(plan: &Plan<'_>) -> TokenStream {
    let model = plan.model;
    let mut prog = Program::default();
    let mut names = Names::default();
    let nb = model.bodies().len();
    let mut frame: Vec<Option<Frame4>> = vec![None; nb];

    // Root.
    let root = &model.bodies()[0];
    let root_stem = names.unique(&format!("world_from_{}", fragment(&root.name)));
    frame[0] = Some(match model.base() {
        BaseKind::Floating => {
            prog.comment(&format!(
                "floating base {}: position q[0..3], unit quaternion q[3..7] = (x, y, z, w)",
                root.name
            ));
            let [x, y, z, p] = ["x", "y", "z", "p"].map(|s| format!("{root_stem}_{s}"));
            let (xi, yi, zi, pi) = (ident(&x), ident(&y), ident(&z), ident(&p));
            prog.define(
                &["qx", "qy", "qz", "qw"],
                &[],
                quote!(let [qx, qy, qz, qw] = [q[3], q[4], q[5], q[6]];),
            );
            prog.define(
                &[&x],
                &["qx", "qy", "qz", "qw"],
                quote!(let #xi = [1.0 - 2.0 * (qy * qy + qz * qz), 2.0 * (qx * qy + qz * qw), 2.0 * (qx * qz - qy * qw)];),
            );
            prog.define(
                &[&y],
                &["qx", "qy", "qz", "qw"],
                quote!(let #yi = [2.0 * (qx * qy - qz * qw), 1.0 - 2.0 * (qx * qx + qz * qz), 2.0 * (qy * qz + qx * qw)];),
            );
            prog.define(
                &[&z],
                &["qx", "qy", "qz", "qw"],
                quote!(let #zi = [2.0 * (qx * qz + qy * qw), 2.0 * (qy * qz - qx * qw), 1.0 - 2.0 * (qx * qx + qy * qy)];),
            );
            prog.define(&[&p], &[], quote!(let #pi = [q[0], q[1], q[2]];));
            Frame4 {
                cols: [var(&x), var(&y), var(&z)],
                p: var(&p),
            }
        }
        BaseKind::Fixed => Frame4 {
            cols: [
                V3::Const([1.0, 0.0, 0.0]),
                V3::Const([0.0, 1.0, 0.0]),
                V3::Const([0.0, 0.0, 1.0]),
            ],
            p: V3::zero(),
        },
    });

    // Joints, root to leaves.
    for (j, joint) in model.joints().iter().enumerate() {
        let parent = frame[joint.parent.0]
            .clone()
            .expect("parents precede children");
        let body = &model.bodies()[joint.body.0];
        let (rot, trans) = (&plan.joint_rot[j], &plan.joint_trans[j]);
        prog.comment(&format!(
            "{}: {} about {} (joint frame), q[{}]; moves {}",
            joint.name,
            joint.kind.urdf_name(),
            axis_label(&joint.axis),
            joint.idx_q,
            body.name
        ));
        let jstem = names.unique(&format!("world_from_{}", fragment(&joint.name)));
        let cols = [0, 1, 2].map(|c| {
            prog.lincomb(
                &format!("{jstem}_{}", ["x", "y", "z"][c]),
                None,
                &rotate_col(&parent, rot, c),
            )
        });
        let p = prog.lincomb(
            &format!("{jstem}_p"),
            Some(&parent.p),
            &rotate_vec(&parent, trans),
        );
        let jf = Frame4 { cols, p };
        let jl = u(j);
        prog.store_v3(&jf.cols[2], |v| quote!(s.joint_axis[#jl] = #v;));
        prog.store_v3(&jf.p, |v| quote!(s.joint_origin[#jl] = #v;));
        let bstem = names.unique(&format!("world_from_{}", fragment(&body.name)));
        let qi = u(joint.idx_q);
        let moved = match joint.kind {
            JointKind::Revolute | JointKind::Continuous => {
                let (sn, cs) = (
                    format!("sin_{}", fragment(&joint.name)),
                    format!("cos_{}", fragment(&joint.name)),
                );
                let (si, ci) = (ident(&sn), ident(&cs));
                prog.define(&[&sn, &cs], &[], quote!(let (#si, #ci) = q[#qi].sin_cos();));
                let sc = |name: &str, neg: bool| Coef::Scalar {
                    name: name.to_owned(),
                    neg,
                };
                // R_z(q): x' = c x + s y, y' = −s x + c y, z' = z.
                let x = prog.lincomb(
                    &format!("{bstem}_x"),
                    None,
                    &[
                        (sc(&cs, false), jf.cols[0].clone()),
                        (sc(&sn, false), jf.cols[1].clone()),
                    ],
                );
                let y = prog.lincomb(
                    &format!("{bstem}_y"),
                    None,
                    &[
                        (sc(&sn, true), jf.cols[0].clone()),
                        (sc(&cs, false), jf.cols[1].clone()),
                    ],
                );
                Frame4 {
                    cols: [x, y, jf.cols[2].clone()],
                    p: jf.p.clone(),
                }
            }
            JointKind::Prismatic => {
                let dn = format!("d_{}", fragment(&joint.name));
                let di = ident(&dn);
                prog.define(&[&dn], &[], quote!(let #di = q[#qi];));
                let p = prog.lincomb(
                    &format!("{bstem}_p"),
                    Some(&jf.p),
                    &[(
                        Coef::Scalar {
                            name: dn.clone(),
                            neg: false,
                        },
                        jf.cols[2].clone(),
                    )],
                );
                Frame4 {
                    cols: jf.cols.clone(),
                    p,
                }
            }
        };
        frame[joint.body.0] = Some(moved);
    }

    // Requested frames.
    for (k, &fid) in plan.frames.iter().enumerate() {
        let f = model.frame(fid);
        let body_frame = frame[f.body.0].clone().expect("every body placed");
        let bt = plan.basis[f.body.0].transpose();
        let r = snap_m(bt * f.body_from_frame.rotation.matrix());
        let t = snap_v(bt * f.body_from_frame.translation.vector);
        prog.comment(&format!(
            "frame {} (on body {})",
            f.name,
            model.body(f.body).name
        ));
        let stem = names.unique(&format!("world_from_{}", fragment(&f.name)));
        let cols = [0, 1, 2].map(|c| {
            prog.lincomb(
                &format!("{stem}_{}", ["x", "y", "z"][c]),
                None,
                &rotate_col(&body_frame, &r, c),
            )
        });
        let p = prog.lincomb(
            &format!("{stem}_p"),
            Some(&body_frame.p),
            &rotate_vec(&body_frame, &t),
        );
        let (c0, c1, c2) = (cols[0].tokens(), cols[1].tokens(), cols[2].tokens());
        let uses: Vec<&str> = cols.iter().filter_map(V3::var).collect();
        let kl = u(k);
        prog.effect(&uses, quote!(s.frame_rotation[#kl] = [#c0, #c1, #c2];));
        prog.store_v3(&p, |v| quote!(s.frame_position[#kl] = #v;));
    }

    // Centre of mass: body CoMs, then first moments Σ m c summed from the leaves up.
    prog.comment(
        "centre of mass: first moments h = sum of m c over each subtree, from the leaves up",
    );
    let mut moment: Vec<V3> = vec![V3::zero(); nb];
    for (b, body) in model.bodies().iter().enumerate().rev() {
        let mut terms: Vec<(Coef, V3)> = Vec::new();
        if body.inertia.mass > 0.0 {
            let f = frame[b].as_ref().expect("every body placed");
            let com = snap_v(plan.basis[b].transpose() * body.inertia.com);
            let c = prog.lincomb(
                &names.unique(&format!("com_{}", fragment(&body.name))),
                Some(&f.p),
                &rotate_vec(f, &com),
            );
            terms.push((Coef::Const(body.inertia.mass), c));
        }
        for child in &body.children {
            terms.push((Coef::Const(1.0), moment[child.0].clone()));
        }
        moment[b] = prog.lincomb(
            &names.unique(&format!("first_moment_{}", fragment(&body.name))),
            None,
            &terms,
        );
        if let Some(j) = body.joint {
            let jl = u(j.index());
            prog.store_v3(&moment[b], |v| quote!(s.subtree_first_moment[#jl] = #v;));
        }
    }
    let mass = model.total_mass();
    let com = if mass > 0.0 {
        prog.lincomb("com", None, &[(Coef::Const(1.0 / mass), moment[0].clone())])
    } else {
        frame[0].as_ref().expect("root placed").p.clone()
    };
    prog.store_v3(&com, |v| quote!(s.com = #v;));
    prog.finish()
}

/// The six base columns (floating base) of a Jacobian at the world point `x` (a `[f64; 3]`
/// expression): $[I;\,0]$ for the linear velocity, $[-[x - p]_\times;\, I]$ for the angular velocity
/// (only the first `rows` rows: 6 for a frame, 3 for the CoM).
fn base_columns(point: TokenStream, rows: usize) -> TokenStream {
    let set = if rows == 6 {
        quote!(set_column6)
    } else {
        quote!(set_column3)
    };
    let cols: Vec<TokenStream> = (0..6)
        .map(|c| {
            let lin: [TokenStream; 3] = match c {
                0 => [quote!(1.0), quote!(0.0), quote!(0.0)],
                1 => [quote!(0.0), quote!(1.0), quote!(0.0)],
                2 => [quote!(0.0), quote!(0.0), quote!(1.0)],
                3 => [quote!(0.0), quote!(-r[2]), quote!(r[1])],
                4 => [quote!(r[2]), quote!(0.0), quote!(-r[0])],
                _ => [quote!(-r[1]), quote!(r[0]), quote!(0.0)],
            };
            let [l0, l1, l2] = lin;
            let cl = u(c);
            if rows == 6 {
                let ang: Vec<TokenStream> = (0..3)
                    .map(|i| {
                        if c >= 3 && c - 3 == i {
                            quote!(1.0)
                        } else {
                            quote!(0.0)
                        }
                    })
                    .collect();
                let (a0, a1, a2) = (&ang[0], &ang[1], &ang[2]);
                quote!(#set(out, #cl, [#l0, #l1, #l2, #a0, #a1, #a2]);)
            } else {
                quote!(#set(out, #cl, [#l0, #l1, #l2]);)
            }
        })
        .collect();
    quote! {
        __comment!("floating base: linear columns [I; 0], angular columns [-[x - p]x; I]");
        {
            let x = #point;
            let r = [x[0] - s.q[0], x[1] - s.q[1], x[2] - s.q[2]];
            #(#cols)*
        }
    }
}

/// The frame Jacobian function of requested frame `k`: every column written once, in order.
fn frame_jacobian_fn(plan: &Plan<'_>, k: usize) -> TokenStream {
    let model = plan.model;
    let f = model.frame(plan.frames[k]);
    let fname = ident(&format!("frame_jacobian_{}", fragment(&f.name)));
    let doc = format!(
        " Jacobian of frame `{}` (6 x NV, rows [linear; angular], world-aligned at the frame origin), \
         written into `out` in full. Does nothing if `out` is not 6 x NV.",
        f.name
    );
    let kl = u(k);
    let mut body = TokenStream::new();
    let nb = model.base().nv();
    if nb > 0 {
        body.extend(base_columns(quote!(p), 6));
    }
    let support: HashSet<usize> = model.support(f.body).map(|j| j.index()).collect();
    for (ji, joint) in model.joints().iter().enumerate() {
        let col = u(joint.idx_v);
        if !support.contains(&ji) {
            body.extend(quote!(set_column6(out, #col, [0.0; 6]);));
            continue;
        }
        let text = format!("{}: column {}", joint.name, joint.idx_v);
        let j = u(ji);
        body.extend(match joint.kind {
            JointKind::Revolute | JointKind::Continuous => quote! {
                __comment!(#text);
                {
                    let a = s.joint_axis[#j];
                    let o = s.joint_origin[#j];
                    let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
                    set_column6(
                        out,
                        #col,
                        [a[1] * d[2] - a[2] * d[1], a[2] * d[0] - a[0] * d[2], a[0] * d[1] - a[1] * d[0], a[0], a[1], a[2]],
                    );
                }
            },
            JointKind::Prismatic => quote! {
                __comment!(#text);
                {
                    let a = s.joint_axis[#j];
                    set_column6(out, #col, [a[0], a[1], a[2], 0.0, 0.0, 0.0]);
                }
            },
        });
    }
    quote! {
        #[doc = #doc]
        pub fn #fname(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
            if out.nrows() != 6 || out.ncols() != NV {
                return;
            }
            let p = s.frame_position[#kl];
            #body
        }
    }
}

/// The CoM Jacobian function.
fn com_jacobian_fn(plan: &Plan<'_>) -> TokenStream {
    let model = plan.model;
    let mass = model.total_mass();
    let mut body = TokenStream::new();
    if model.base() == BaseKind::Floating {
        body.extend(base_columns(quote!(s.com), 3));
    }
    let inv = float(if mass > 0.0 { 1.0 / mass } else { 0.0 });
    for (j, joint) in model.joints().iter().enumerate() {
        let (jl, col) = (u(j), u(joint.idx_v));
        let subtree = model.body(joint.body).subtree_mass;
        let ratio = if mass > 0.0 { subtree / mass } else { 0.0 };
        if ratio == 0.0 {
            body.extend(quote!(set_column3(out, #col, [0.0; 3]);));
            continue;
        }
        let text = format!(
            "{}: column {}, subtree mass {:.4} kg",
            joint.name, joint.idx_v, subtree
        );
        let r = float(ratio);
        body.extend(match joint.kind {
            JointKind::Revolute | JointKind::Continuous => quote! {
                __comment!(#text);
                {
                    let a = s.joint_axis[#jl];
                    let o = s.joint_origin[#jl];
                    let h = s.subtree_first_moment[#jl];
                    let d = [h[0] * #inv - #r * o[0], h[1] * #inv - #r * o[1], h[2] * #inv - #r * o[2]];
                    set_column3(out, #col, [a[1] * d[2] - a[2] * d[1], a[2] * d[0] - a[0] * d[2], a[0] * d[1] - a[1] * d[0]]);
                }
            },
            JointKind::Prismatic => quote! {
                __comment!(#text);
                {
                    let a = s.joint_axis[#jl];
                    set_column3(out, #col, [#r * a[0], #r * a[1], #r * a[2]]);
                }
            },
        });
    }
    quote! {
        /// Jacobian of the centre of mass (3 x NV, world frame), written into `out` in full:
        /// column j is (1/M) a_j x (h_j - m_j o_j) for the first moment h_j and mass m_j of the
        /// bodies moved by joint j. Does nothing if `out` is not 3 x NV.
        pub fn com_jacobian(s: &State, out: &mut DMatrixViewMut<'_, f64>) {
            if out.nrows() != 3 || out.ncols() != NV {
                return;
            }
            #body
        }
    }
}

fn kind_tokens(kind: JointKind) -> TokenStream {
    match kind {
        JointKind::Revolute => quote!(crate::JointKind::Revolute),
        JointKind::Continuous => quote!(crate::JointKind::Continuous),
        JointKind::Prismatic => quote!(crate::JointKind::Prismatic),
    }
}

/// All items of the generated file.
pub(crate) fn generate_items(
    model: &RobotModel,
    spec: &CodegenSpec<'_>,
) -> Result<TokenStream, CodegenError> {
    let plan = plan(model, spec)?;
    let nframes_usize = plan.frames.len();
    let (nq, nv, dof, nframes) = (
        u(model.nq()),
        u(model.nv()),
        u(model.dof()),
        u(nframes_usize),
    );
    let name = model.name();
    let mass = float(model.total_mass());
    let base = match model.base() {
        BaseKind::Floating => quote!(crate::BaseKind::Floating),
        BaseKind::Fixed => quote!(crate::BaseKind::Fixed),
    };
    let joints = model.joints().iter().map(|j| {
        let (n, k) = (&j.name, kind_tokens(j.kind));
        let a = j.axis.into_inner().map(snap);
        let (ax, ay, az) = (float(a.x), float(a.y), float(a.z));
        let l = j.limits;
        let (lo, hi, ve, ef) = (
            float(l.lower),
            float(l.upper),
            float(l.velocity),
            float(l.effort),
        );
        let parent = &model.body(j.parent).name;
        let child = &model.body(j.body).name;
        quote! {
            super::GeneratedJoint {
                name: #n,
                kind: #k,
                axis: [#ax, #ay, #az],
                limits: crate::JointLimits { lower: #lo, upper: #hi, velocity: #ve, effort: #ef },
                parent_body: #parent,
                child_body: #child,
            }
        }
    });
    let frame_names: Vec<&str> = plan
        .frames
        .iter()
        .map(|&f| model.frame(f).name.as_str())
        .collect();
    let mut variants: Vec<proc_macro2::Ident> = Vec::new();
    let mut seen: HashMap<String, usize> = HashMap::new();
    for n in &frame_names {
        let mut v = camel(n);
        let count = seen.entry(v.clone()).or_insert(0);
        *count += 1;
        if *count > 1 {
            v = format!("{v}{count}");
        }
        variants.push(ident(&v));
    }
    let indices: Vec<Literal> = (0..nframes_usize).map(u).collect();
    let variant_docs: Vec<String> = frame_names
        .iter()
        .map(|n| format!(" Frame `{n}`."))
        .collect();
    let jac_fns: Vec<TokenStream> = (0..nframes_usize)
        .map(|k| frame_jacobian_fn(&plan, k))
        .collect();
    let jac_names: Vec<proc_macro2::Ident> = frame_names
        .iter()
        .map(|n| ident(&format!("frame_jacobian_{}", fragment(n))))
        .collect();
    let fk_body = forward_kinematics_body(&plan);
    let com_fn = com_jacobian_fn(&plan);
    let subtree_mass = model
        .joints()
        .iter()
        .map(|j| float(model.body(j.body).subtree_mass));
    let robot_doc = format!(" Name of the robot (URDF `<robot name>`): `{name}`.");
    Ok(quote! {
        use nalgebra::DMatrixViewMut;

        #[doc = #robot_doc]
        pub const ROBOT_NAME: &str = #name;
        /// Number of configuration coordinates.
        pub const NQ: usize = #nq;
        /// Number of velocity coordinates.
        pub const NV: usize = #nv;
        /// Number of actuated joints.
        pub const DOF: usize = #dof;
        /// Number of frames the generated kinematics place.
        pub const NFRAMES: usize = #nframes;
        /// Total mass, kg.
        pub const TOTAL_MASS: f64 = #mass;
        /// Floating or fixed base.
        pub const BASE: crate::BaseKind = #base;
        /// The actuated joints, in coordinate order.
        pub const JOINTS: [super::GeneratedJoint; DOF] = [#(#joints),*];
        /// Mass moved by each joint (its subtree), kg.
        pub const SUBTREE_MASS: [f64; DOF] = [#(#subtree_mass),*];
        /// Names of the frames, in `Frame` order.
        pub const FRAME_NAMES: [&str; NFRAMES] = [#(#frame_names),*];

        /// The frames the generated kinematics place.
        #[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
        pub enum Frame {
            #(#[doc = #variant_docs] #variants = #indices,)*
        }

        impl Frame {
            /// Every frame, in index order.
            pub const ALL: [Frame; NFRAMES] = [#(Frame::#variants),*];

            /// The frame of that index.
            pub const fn from_index(index: usize) -> Option<Frame> {
                match index {
                    #(#indices => Some(Frame::#variants),)*
                    _ => None,
                }
            }

            /// Its index.
            pub const fn index(self) -> usize {
                self as usize
            }

            /// Its URDF link name.
            pub const fn name(self) -> &'static str {
                FRAME_NAMES[self as usize]
            }
        }

        /// Output of `forward_kinematics` (all world frame; rotations as columns).
        #[derive(Clone, Debug, PartialEq)]
        pub struct State {
            /// The configuration (unit quaternion).
            pub q: [f64; NQ],
            /// Rotation of each frame, columns x, y, z.
            pub frame_rotation: [[[f64; 3]; 3]; NFRAMES],
            /// Origin of each frame, m.
            pub frame_position: [[f64; 3]; NFRAMES],
            /// Axis of each joint.
            pub joint_axis: [[f64; 3]; DOF],
            /// Origin of each joint (a point on its axis), m.
            pub joint_origin: [[f64; 3]; DOF],
            /// Sum of m c over the bodies moved by each joint, kg m.
            pub subtree_first_moment: [[f64; 3]; DOF],
            /// Centre of mass, m.
            pub com: [f64; 3],
        }

        impl State {
            /// All zeros (not a placement; overwritten by `forward_kinematics`).
            pub const ZERO: State = State {
                q: [0.0; NQ],
                frame_rotation: [[[0.0; 3]; 3]; NFRAMES],
                frame_position: [[0.0; 3]; NFRAMES],
                joint_axis: [[0.0; 3]; DOF],
                joint_origin: [[0.0; 3]; DOF],
                subtree_first_moment: [[0.0; 3]; DOF],
                com: [0.0; 3],
            };
        }

        /// Forward kinematics at `q` (base quaternion of unit norm): frame placements, joint axes
        /// and origins, subtree first moments and the centre of mass, written into `s`.
        /// Straight-line code: one block per joint, constant transforms folded.
        pub fn forward_kinematics(q: &[f64; NQ], s: &mut State) {
            s.q = *q;
            #fk_body
        }

        /// Jacobian of `frame` (6 x NV, rows [linear; angular], world-aligned at the frame origin),
        /// written into `out` in full. Does nothing if `out` is not 6 x NV.
        pub fn frame_jacobian(s: &State, frame: Frame, out: &mut DMatrixViewMut<'_, f64>) {
            match frame {
                #(Frame::#variants => #jac_names(s, out),)*
            }
        }

        /// Writes column `c` of a 6-row matrix (its rows are contiguous in a column-major view).
        #[inline(always)]
        fn set_column6(out: &mut DMatrixViewMut<'_, f64>, c: usize, value: [f64; 6]) {
            let mut column = out.column_mut(c);
            if let Ok(column) = <&mut [f64; 6]>::try_from(column.as_mut_slice()) {
                *column = value;
            }
        }

        /// Writes column `c` of a 3-row matrix.
        #[inline(always)]
        fn set_column3(out: &mut DMatrixViewMut<'_, f64>, c: usize, value: [f64; 3]) {
            let mut column = out.column_mut(c);
            if let Ok(column) = <&mut [f64; 3]>::try_from(column.as_mut_slice()) {
                *column = value;
            }
        }

        #(#jac_fns)*

        #com_fn
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aligned_bases_map_z_to_the_axis_and_are_rotations() {
        let axes = [
            Vector3::x(),
            -Vector3::x(),
            Vector3::y(),
            -Vector3::y(),
            Vector3::z(),
            -Vector3::z(),
            Vector3::new(0.0, 0.984807753012208, 0.17364817766693033),
            Vector3::new(-0.3, 0.5, -0.8).normalize(),
        ];
        for a in axes {
            let c = align_z_to(&a);
            assert!((c * Vector3::z() - a).norm() < 1e-15, "{a}");
            assert!((c.transpose() * c - Matrix3::identity()).amax() < 1e-15);
            assert!((c.determinant() - 1.0).abs() < 1e-15);
        }
        // Signed basis vectors give signed permutations.
        for a in [Vector3::x(), -Vector3::y(), -Vector3::z()] {
            assert!(align_z_to(&a)
                .iter()
                .all(|&e| e == 0.0 || e == 1.0 || e == -1.0));
        }
    }

    #[test]
    fn identifiers_from_urdf_names() {
        assert_eq!(fragment("FL_hip-joint.1"), "fl_hip_joint_1");
        assert_eq!(fragment("3rd"), "_3rd");
        assert_eq!(camel("wheel_hub_lf"), "WheelHubLf");
        assert_eq!(camel("3rd"), "F3rd");
        let mut names = Names::default();
        assert_eq!(names.unique("a"), "a");
        assert_eq!(names.unique("a"), "a_2");
    }
}
