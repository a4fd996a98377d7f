//! Every kind of bad URDF gets its typed error, never a panic.

use hylo_robot_model::{LoadSettings, ModelError, RobotModel};

const INERTIAL: &str = r#"<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;

fn link(name: &str) -> String {
    format!(r#"<link name="{name}">{INERTIAL}</link>"#)
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    format!(
        r#"<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>
           <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
    )
}

fn robot(body: &str) -> String {
    format!(r#"<robot name="bad">{body}</robot>"#)
}

fn load(body: &str) -> Result<RobotModel, ModelError> {
    RobotModel::from_urdf_str(&robot(body))
}

#[test]
fn a_good_chain_loads() {
    let m = load(&format!(
        "{}{}{}",
        link("a"),
        link("b"),
        revolute("j", "a", "b")
    ))
    .unwrap();
    assert_eq!(m.dof(), 1);
}

#[test]
fn malformed_xml() {
    let e = RobotModel::from_urdf_str("<robot name='x'><link name='a'></robot>").unwrap_err();
    assert!(matches!(e, ModelError::Malformed(_)), "{e:?}");
    assert!(!e.to_string().contains('\n'), "one-line message: {e}");
    assert!(matches!(
        RobotModel::from_urdf_str("").unwrap_err(),
        ModelError::Malformed(_)
    ));
    assert!(matches!(
        RobotModel::from_urdf_str("not xml at all").unwrap_err(),
        ModelError::Malformed(_)
    ));
}

#[test]
fn no_links() {
    assert_eq!(load("").unwrap_err(), ModelError::NoLinks);
}

#[test]
fn unknown_link() {
    let e = load(&format!("{}{}", link("a"), revolute("j", "a", "ghost"))).unwrap_err();
    assert_eq!(
        e,
        ModelError::UnknownLink {
            joint: "j".into(),
            link: "ghost".into()
        }
    );
    assert_eq!(e.to_string(), "joint 'j' names unknown link 'ghost'");
}

#[test]
fn several_roots() {
    let e = load(&format!("{}{}{}", link("a"), link("b"), link("c"))).unwrap_err();
    assert_eq!(
        e,
        ModelError::SeveralRoots(vec!["a".into(), "b".into(), "c".into()])
    );
}

#[test]
fn cycle() {
    // a -> b -> c -> b: c has one parent, b has two.
    let e = load(&format!(
        "{}{}{}{}{}{}",
        link("a"),
        link("b"),
        link("c"),
        revolute("ab", "a", "b"),
        revolute("bc", "b", "c"),
        revolute("cb", "c", "b")
    ))
    .unwrap_err();
    assert!(matches!(e, ModelError::SeveralParents { .. }), "{e:?}");
    // A pure cycle (no root) and a detached cycle beside a root.
    let e = load(&format!(
        "{}{}{}{}",
        link("a"),
        link("b"),
        revolute("ab", "a", "b"),
        revolute("ba", "b", "a")
    ))
    .unwrap_err();
    assert!(matches!(e, ModelError::Cycle(_)), "{e:?}");
    let e = load(&format!(
        "{}{}{}{}{}",
        link("root"),
        link("a"),
        link("b"),
        revolute("ab", "a", "b"),
        revolute("ba", "b", "a")
    ))
    .unwrap_err();
    assert!(matches!(e, ModelError::Cycle(_)), "{e:?}");
    // A self-loop.
    let e = load(&format!(
        "{}{}{}",
        link("root"),
        link("a"),
        revolute("aa", "a", "a")
    ))
    .unwrap_err();
    assert!(matches!(e, ModelError::Cycle(_)), "{e:?}");
}

#[test]
fn duplicate_names() {
    assert_eq!(
        load(&format!("{}{}", link("a"), link("a"))).unwrap_err(),
        ModelError::DuplicateLink("a".into())
    );
    let e = load(&format!(
        "{}{}{}{}{}",
        link("a"),
        link("b"),
        link("c"),
        revolute("j", "a", "b"),
        revolute("j", "a", "c")
    ))
    .unwrap_err();
    assert_eq!(e, ModelError::DuplicateJoint("j".into()));
}

#[test]
fn unsupported_joint_types_and_mimic() {
    for kind in ["floating", "planar", "spherical"] {
        let j =
            format!(r#"<joint name="j" type="{kind}"><parent link="a"/><child link="b"/></joint>"#);
        let e = load(&format!("{}{}{}", link("a"), link("b"), j)).unwrap_err();
        assert!(
            matches!(e, ModelError::UnsupportedJointType { kind: k, .. } if k == kind),
            "{e:?}"
        );
    }
    // An unknown type string is malformed XML for urdf-rs.
    let j = r#"<joint name="j" type="screw"><parent link="a"/><child link="b"/></joint>"#;
    assert!(matches!(
        load(&format!("{}{}{}", link("a"), link("b"), j)).unwrap_err(),
        ModelError::Malformed(_)
    ));
    let j = r#"<joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="k"/></joint>"#;
    let e = load(&format!("{}{}{}", link("a"), link("b"), j)).unwrap_err();
    assert!(
        matches!(
            e,
            ModelError::UnsupportedFeature {
                feature: "mimic",
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn zero_axis() {
    let j = r#"<joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/></joint>"#;
    assert_eq!(
        load(&format!("{}{}{}", link("a"), link("b"), j)).unwrap_err(),
        ModelError::ZeroAxis("j".into())
    );
}

#[test]
fn negative_mass_and_bad_inertia() {
    let neg = r#"<link name="a"><inertial><mass value="-1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#;
    assert!(
        matches!(load(neg).unwrap_err(), ModelError::NegativeMass { mass, .. } if mass == -1.0)
    );
    for inertia in [
        r#"ixx="1" ixy="0" ixz="0" iyy="-1" iyz="0" izz="1""#, // indefinite
        r#"ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1""#,  // indefinite through a product
        r#"ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="0""#,  // singular with mass
    ] {
        let l = format!(
            r#"<link name="a"><inertial><mass value="1"/><inertia {inertia}/></inertial></link>"#
        );
        let e = load(&l).unwrap_err();
        assert!(
            matches!(e, ModelError::InertiaNotPositiveDefinite { .. }),
            "{inertia}: {e:?}"
        );
    }
    // A point mass (all-zero inertia), as vendors write for sensors, is accepted.
    let point = r#"<link name="a"><inertial><mass value="0.1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>"#;
    assert!(load(point).is_ok());
}

#[test]
fn nan_and_inf_numbers() {
    let cases = [
        (
            r#"<link name="a"><inertial><mass value="nan"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#.to_owned(),
            "mass",
        ),
        (
            r#"<link name="a"><inertial><mass value="1"/><inertia ixx="inf" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#.to_owned(),
            "inertia",
        ),
        (
            r#"<link name="a"><inertial><origin xyz="0 NaN 0"/><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#.to_owned(),
            "inertial origin",
        ),
        (
            format!(
                r#"{}{}<joint name="j" type="fixed"><origin xyz="0 0 inf"/><parent link="a"/><child link="b"/></joint>"#,
                link("a"),
                link("b")
            ),
            "origin xyz",
        ),
        (
            format!(
                r#"{}{}<joint name="j" type="fixed"><origin rpy="nan 0 0"/><parent link="a"/><child link="b"/></joint>"#,
                link("a"),
                link("b")
            ),
            "origin rpy",
        ),
        (
            format!(
                r#"{}{}<joint name="j" type="continuous"><axis xyz="0 nan 1"/><parent link="a"/><child link="b"/></joint>"#,
                link("a"),
                link("b")
            ),
            "axis",
        ),
    ];
    for (body, what) in cases {
        let e = load(&body).unwrap_err();
        assert!(
            matches!(&e, ModelError::NonFinite { what: w, .. } if *w == what),
            "{what}: {e:?}"
        );
    }
    let j = r#"<joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="nan" upper="1" effort="1" velocity="1"/></joint>"#;
    assert!(matches!(
        load(&format!("{}{}{}", link("a"), link("b"), j)).unwrap_err(),
        ModelError::InvalidLimits { .. }
    ));
}

#[test]
fn invalid_limits() {
    for limit in [
        r#"<limit lower="1" upper="-1" effort="1" velocity="1"/>"#,
        r#"<limit lower="-1" upper="1" effort="-1" velocity="1"/>"#,
        r#"<limit lower="-1" upper="1" effort="1" velocity="-2"/>"#,
        "",
    ] {
        let j = format!(
            r#"<joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>{limit}</joint>"#
        );
        let e = load(&format!("{}{}{}", link("a"), link("b"), j)).unwrap_err();
        assert!(
            matches!(e, ModelError::InvalidLimits { .. }),
            "{limit}: {e:?}"
        );
    }
}

#[test]
fn huge_revolute_limits_mean_continuous() {
    let j = r#"<joint name="wheel" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
        <limit lower="-1e6" upper="1e6" effort="30" velocity="20"/></joint>"#;
    let m = load(&format!("{}{}{}", link("a"), link("b"), j)).unwrap();
    assert_eq!(m.joints()[0].kind, hylo_robot_model::JointKind::Continuous);
    assert_eq!(m.joints()[0].limits.lower, f64::NEG_INFINITY);
    assert_eq!(m.joints()[0].limits.velocity, 20.0);
}

#[test]
fn unreadable_file_and_bad_settings() {
    let e = RobotModel::from_urdf_file("/nonexistent/robot.urdf").unwrap_err();
    assert!(matches!(e, ModelError::Io { .. }));
    let s = LoadSettings {
        continuous_threshold: f64::NAN,
        ..Default::default()
    };
    assert!(matches!(
        RobotModel::from_urdf_str_with(&robot(&link("a")), &s).unwrap_err(),
        ModelError::InvalidSettings(_)
    ));
}

#[test]
fn fixed_joints_merge_mass_and_keep_frames() {
    let body = format!(
        r#"{}{}<link name="sensor"><inertial><origin xyz="0 0 1"/><mass value="1"/>
           <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
           <link name="tip"/>
           {}<joint name="s" type="fixed"><origin xyz="1 0 0"/><parent link="b"/><child link="sensor"/></joint>
           <joint name="t" type="fixed"><origin xyz="0 1 0" rpy="0 0 1.5707963267948966"/><parent link="sensor"/><child link="tip"/></joint>"#,
        link("a"),
        link("b"),
        revolute("j", "a", "b")
    );
    let m = load(&body).unwrap();
    assert_eq!(m.bodies().len(), 2);
    assert_eq!(m.frames().len(), 4);
    let b = &m.bodies()[1];
    assert_eq!(b.inertia.mass, 2.0);
    // CoM: (0 + (1, 0, 1)) / 2.
    assert!((b.inertia.com - nalgebra::Vector3::new(0.5, 0.0, 0.5)).norm() < 1e-15);
    // Parallel axis: I_yy = 0.01 + 0.01 + 2 · 1 · (0.5² + 0.5²).
    assert!((b.inertia.rotational[(1, 1)] - (0.02 + 1.0)).abs() < 1e-12);
    let tip = &m.frames()[m.frame_id("tip").unwrap().index()];
    assert_eq!(tip.body, hylo_robot_model::BodyId(1));
    assert!(
        (tip.body_from_frame.translation.vector - nalgebra::Vector3::new(1.0, 1.0, 0.0)).norm()
            < 1e-15
    );
}

#[test]
fn mangled_pholus_files_never_panic() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../urdf/pholus.urdf"))
        .unwrap();
    let bytes = text.as_bytes();
    // xorshift64: deterministic, no dependency.
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let alphabet = b"<>/=\" -.0123456789eEnaifx";
    let mut errors = 0;
    for _ in 0..300 {
        let mut mangled = bytes.to_vec();
        for _ in 0..1 + next() % 4 {
            let at = (next() as usize) % mangled.len();
            match next() % 3 {
                0 => {
                    mangled.remove(at);
                }
                1 => mangled[at] = alphabet[(next() as usize) % alphabet.len()],
                _ => mangled.insert(at, alphabet[(next() as usize) % alphabet.len()]),
            }
        }
        if let Ok(s) = String::from_utf8(mangled) {
            if RobotModel::from_urdf_str(&s).is_err() {
                errors += 1;
            }
        }
    }
    assert!(errors > 0, "some mangled files must be refused");
}
