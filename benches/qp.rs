//! QP solver latency: hylo-solver (warm and cold) against clarabel on the controller's two QP
//! shapes, as sequences of 200 drifting ticks built before timing (issue 3).
//!
//! * `ik`: whole-body-IK-shaped (paper Eq. 14): n = 47, H = Σ JᵀWJ + damping changing every
//!   tick, two-sided bounds on all variables, 3 equalities (rolling constraints), ~10 active.
//!   One timed tick = `update_hessian` + `update_linear_cost` + `update_eq` + `update_bounds` +
//!   `solve`.
//! * `mpc`: CoM-MPC-shaped (paper Eq. 13): n = 32 (jerk over 16 knots, x and y), fixed H and
//!   C, 64 one-sided inequalities from a rotated support rectangle, only g and the bounds
//!   changing, ~15 active. One timed tick = `update_linear_cost` + `update_ineq_bounds` +
//!   `update_bounds` + `solve`.
//!
//! `warm` keeps the previous active set (the default), `cold` calls `reset_warm_start()` before
//! each solve. clarabel (default tolerances, presolve off so that its data can be updated in
//! place) gets the same ticks through `update_P/q/A/b` + `solve`.
//!
//! * `recorded/<qp>_<mode>`: QPs of real controller ticks on Pholus (`benches/data/*.qp`, written
//!   by `examples/record_qps.rs`, format in `hylo_testkit::qp_record`): the CoM MPC over 200 ticks and the
//!   whole-body IK over 50, for driving, walking and thin-plane crossing. Replayed forward and
//!   back (so that every step is one tick to the next, as on the robot), warm-started; one timed
//!   tick updates what the controller updates — the matrices (`update_hessian`, `update_eq`,
//!   `update_ineq_matrix`) only on the ticks they changed, then the right sides and bounds — and
//!   solves.
//!
//! Run: `cargo bench --bench qp` (`-- recorded` for the recorded sequences only).
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SupportedConeT};
use criterion::{criterion_group, Criterion};
use hylo_solver::{QpSettings, QpSolver, SolveStatus};
use hylo_testkit::qp_record::QpSequence;
use hylo_testkit::DenseQp;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

const TICKS: usize = 200;

fn randn(r: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = r.gen_range(1e-12..1.0);
    let u2: f64 = r.gen_range(0.0..1.0);
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// Whole-body-IK-shaped sequence: 6 tasks of 6 rows (CoM, feet, pelvis) with weight 1, a
/// posture task on the 41 joints with weight 0.1, joint-velocity damping 0.1; three rolling
/// equalities; velocity bounds on all 47 variables, ten of them tight enough to be active.
fn ik_sequence() -> Vec<DenseQp> {
    let n = 47;
    let rows = 36;
    let mut r = ChaCha8Rng::seed_from_u64(47);
    let j0: Vec<f64> = (0..rows * n).map(|_| randn(&mut r) * 0.5).collect();
    let j1: Vec<f64> = (0..rows * n).map(|_| randn(&mut r) * 0.05).collect();
    let v0: Vec<f64> = (0..rows).map(|_| randn(&mut r)).collect();
    let v1: Vec<f64> = (0..rows).map(|_| randn(&mut r) * 0.3).collect();
    let a0: Vec<f64> = (0..3 * n).map(|_| randn(&mut r)).collect();
    let a1: Vec<f64> = (0..3 * n).map(|_| randn(&mut r) * 0.05).collect();
    let phase: Vec<f64> = (0..rows * n)
        .map(|_| r.gen_range(0.0..std::f64::consts::TAU))
        .collect();
    let build = |t: usize| -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let s = t as f64 * 0.05;
        // J(t) row-major rows×n
        let jt: Vec<f64> = (0..rows * n)
            .map(|k| j0[k] + j1[k] * (s + phase[k]).sin())
            .collect();
        let vt: Vec<f64> = (0..rows)
            .map(|i| v0[i] + v1[i] * (0.6 * s + i as f64).sin())
            .collect();
        let mut h = vec![0.0; n * n];
        for a in 0..n {
            for b in 0..=a {
                let mut v = 0.0;
                for i in 0..rows {
                    v += jt[i * n + a] * jt[i * n + b];
                }
                h[b * n + a] = v;
                h[a * n + b] = v;
            }
        }
        for a in 0..n {
            // damping 0.1 on every variable, posture 0.1 on the joints
            h[a * n + a] += 0.1 + if a >= 6 { 0.1 } else { 0.0 };
        }
        let g: Vec<f64> = (0..n)
            .map(|a| -(0..rows).map(|i| jt[i * n + a] * vt[i]).sum::<f64>())
            .collect();
        // A_eq column-major 3×n
        let mut a_eq = vec![0.0; 3 * n];
        for i in 0..3 {
            for j in 0..n {
                a_eq[j * 3 + i] = a0[i * n + j] + a1[i * n + j] * (0.8 * s + j as f64).cos();
            }
        }
        (h, g, a_eq)
    };
    // Bounds: solve tick 0 without bounds and clip the ten largest velocities to 60 %.
    let (h, g, a_eq) = build(0);
    let free = DenseQp {
        n,
        h,
        g,
        a_eq,
        b_eq: vec![0.0; 3],
        c: vec![],
        lo: vec![],
        hi: vec![],
        lb: vec![],
        ub: vec![],
    };
    let mut s = QpSolver::setup(&free.problem(), QpSettings::default()).expect("IK fixture");
    assert_eq!(s.solve(), SolveStatus::Solved);
    let x = s.solution().x.to_vec();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| x[b].abs().total_cmp(&x[a].abs()));
    let big = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut ub = vec![2.0 * big; n];
    for &j in &order[..10] {
        ub[j] = 0.6 * x[j].abs();
    }
    let lb: Vec<f64> = ub.iter().map(|v| -v).collect();
    (0..TICKS)
        .map(|t| {
            let (h, g, a_eq) = build(t);
            let wobble = 1.0 + 0.05 * (t as f64 * 0.07).sin();
            DenseQp {
                n,
                h,
                g,
                a_eq,
                b_eq: vec![0.0; 3],
                c: vec![],
                lo: vec![],
                hi: vec![],
                lb: lb.iter().map(|v| v * wobble).collect(),
                ub: ub.iter().map(|v| v * wobble).collect(),
            }
        })
        .collect()
}

/// CoM-MPC-shaped sequence: cart-table with jerk input, N = 16 knots of 0.1 s, ZMP of each
/// knot kept in a support rectangle rotated by 0.3 rad that moves forward at 0.5 m/s, cost
/// α‖jerk‖² + β‖Z − Z_ref‖² with a lateral ZMP reference that swings beyond the rectangle; the
/// receding horizon advances 5 ms per tick and the CoM state follows the solution.
fn mpc_sequence() -> Vec<DenseQp> {
    let nk = 16;
    let n = 2 * nk;
    let dt = 0.1;
    let height_over_g = 0.8 / hylo_dynamics::STANDARD_GRAVITY;
    let (alpha, beta) = (1e-4, 1.0);
    // ZMP rows: Z_k = Px_k X0 + Σ_{i<=k} Pu_{k,i} u_i
    let mut pu = vec![0.0; nk * nk];
    let mut px = vec![[0.0; 3]; nk];
    for k in 0..nk {
        let t = (k + 1) as f64 * dt;
        px[k] = [1.0, t, t * t / 2.0 - height_over_g];
        for i in 0..=k {
            let tau = (k - i) as f64 * dt;
            // position and acceleration after the jerk of knot i
            let pos = dt * dt * dt / 6.0 + tau * dt * dt / 2.0 + tau * tau * dt / 2.0;
            let acc = dt;
            pu[k * nk + i] = pos - height_over_g * acc;
        }
    }
    // H = α I + β blockdiag(PuᵀPu, PuᵀPu)
    let mut h = vec![0.0; n * n];
    for axis in 0..2 {
        for a in 0..nk {
            for b in 0..nk {
                let mut v = 0.0;
                for k in 0..nk {
                    v += pu[k * nk + a] * pu[k * nk + b];
                }
                let (ia, ib) = (axis * nk + a, axis * nk + b);
                h[ib * n + ia] = beta * v + if a == b { alpha } else { 0.0 };
            }
        }
    }
    // Rectangle edges (outward normals, offsets) rotated by θ.
    let theta: f64 = 0.3;
    let (cs, sn) = (theta.cos(), theta.sin());
    let half = [0.25, 0.12];
    let edges = [
        ([cs, sn], half[0]),
        ([-cs, -sn], half[0]),
        ([-sn, cs], half[1]),
        ([sn, -cs], half[1]),
    ];
    let m = 4 * nk;
    let mut c = vec![0.0; m * n];
    for k in 0..nk {
        for (e, (nrm, _)) in edges.iter().enumerate() {
            let row = 4 * k + e;
            for i in 0..nk {
                c[i * m + row] = nrm[0] * pu[k * nk + i];
                c[(nk + i) * m + row] = nrm[1] * pu[k * nk + i];
            }
        }
    }
    let jmax = 3.0;
    let (lb, ub) = (vec![-jmax; n], vec![jmax; n]);
    let v = 0.5;
    let mut state = [[0.0, v, 0.0], [0.0, 0.0, 0.0]];
    let mut out = Vec::with_capacity(TICKS);
    let mut solver: Option<QpSolver> = None;
    for tick in 0..TICKS {
        let t0 = tick as f64 * 0.005;
        let mut g = vec![0.0; n];
        let mut hi = vec![0.0; m];
        let lo = vec![f64::NEG_INFINITY; m];
        let mut free = [[0.0; 2]; 16];
        for k in 0..nk {
            let tk = t0 + (k + 1) as f64 * dt;
            for axis in 0..2 {
                let x0 = state[axis];
                free[k][axis] = px[k][0] * x0[0] + px[k][1] * x0[1] + px[k][2] * x0[2];
            }
            let zref = [v * tk, 0.2 * (2.0 * std::f64::consts::PI * 0.8 * tk).sin()];
            let centre = [v * tk, 0.0];
            for axis in 0..2 {
                // g = β Puᵀ (Px X0 − Z_ref)
                let err = free[k][axis] - zref[axis];
                for i in 0..=k {
                    g[axis * nk + i] += beta * pu[k * nk + i] * err;
                }
            }
            for (e, (nrm, d)) in edges.iter().enumerate() {
                hi[4 * k + e] =
                    nrm[0] * (centre[0] - free[k][0]) + nrm[1] * (centre[1] - free[k][1]) + d;
            }
        }
        let tk = DenseQp {
            n,
            h: h.clone(),
            g,
            a_eq: vec![],
            b_eq: vec![],
            c: c.clone(),
            lo,
            hi,
            lb: lb.clone(),
            ub: ub.clone(),
        };
        // Advance the state 5 ms with the first jerk of the solution.
        let s = solver.get_or_insert_with(|| {
            QpSolver::setup(&tk.problem(), QpSettings::default()).expect("MPC fixture")
        });
        s.update_linear_cost(&tk.g).unwrap();
        s.update_ineq_bounds(&tk.lo, &tk.hi).unwrap();
        assert!(s.solve().is_usable());
        let x = s.solution().x;
        let step = 0.005;
        for axis in 0..2 {
            let j = x[axis * nk];
            let [p, vel, a] = state[axis];
            state[axis] = [
                p + vel * step + a * step * step / 2.0 + j * step * step * step / 6.0,
                vel + a * step + j * step * step / 2.0,
                a + j * step,
            ];
        }
        out.push(tk);
    }
    out
}

/// Dense CSC with every entry stored (fixed pattern), from a column-major matrix; `upper`
/// keeps only the upper triangle (clarabel's P).
fn dense_csc(rows: usize, cols: usize, a: &[f64], upper: bool) -> CscMatrix<f64> {
    let mut colptr = vec![0];
    let (mut rowval, mut nzval) = (vec![], vec![]);
    for j in 0..cols {
        for i in 0..rows {
            if !upper || i <= j {
                rowval.push(i);
                nzval.push(a[j * rows + i]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows, cols, colptr, rowval, nzval)
}

/// The tick as clarabel data: A = [A_eq; C; −C; I; −I] (finite sides only, same pattern every
/// tick), b accordingly.
struct ClarabelForm {
    p: Vec<f64>,
    a: Vec<f64>,
    b: Vec<f64>,
    rows: usize,
    meq: usize,
}

fn clarabel_form(t: &DenseQp, n: usize) -> ClarabelForm {
    let meq = t.b_eq.len();
    let m = t.lo.len();
    let mut rows: Vec<(Vec<f64>, f64)> = vec![];
    for i in 0..meq {
        rows.push(((0..n).map(|j| t.a_eq[j * meq + i]).collect(), t.b_eq[i]));
    }
    for i in 0..m {
        let row: Vec<f64> = (0..n).map(|j| t.c[j * m + i]).collect();
        if t.hi[i].is_finite() {
            rows.push((row.clone(), t.hi[i]));
        }
        if t.lo[i].is_finite() {
            rows.push((row.iter().map(|v| -v).collect(), -t.lo[i]));
        }
    }
    for j in 0..n {
        let mut e = vec![0.0; n];
        e[j] = 1.0;
        rows.push((e.clone(), t.ub[j]));
        e[j] = -1.0;
        rows.push((e, -t.lb[j]));
    }
    let r = rows.len();
    let mut a = vec![0.0; r * n];
    for (i, (row, _)) in rows.iter().enumerate() {
        for j in 0..n {
            a[j * r + i] = row[j];
        }
    }
    let mut p = vec![];
    for j in 0..n {
        for i in 0..=j {
            p.push(t.h[j * n + i]);
        }
    }
    ClarabelForm {
        p,
        a,
        b: rows.iter().map(|x| x.1).collect(),
        rows: r,
        meq,
    }
}

fn clarabel_solver(first: &ClarabelForm, t: &DenseQp, n: usize) -> DefaultSolver<f64> {
    let p = dense_csc(n, n, &t.h, true);
    let a = dense_csc(first.rows, n, &first.a, false);
    let mut cones = vec![];
    if first.meq > 0 {
        cones.push(SupportedConeT::ZeroConeT(first.meq));
    }
    cones.push(SupportedConeT::NonnegativeConeT(first.rows - first.meq));
    let settings = DefaultSettings {
        verbose: false,
        presolve_enable: false,
        ..DefaultSettings::default()
    };
    DefaultSolver::new(&p, &t.g, &a, &first.b, &cones, settings).expect("clarabel setup")
}

/// Mean active constraints and iterations of a warm-started pass, printed with the results.
fn describe(name: &str, ticks: &[DenseQp], full_update: bool) {
    let mut s = QpSolver::setup(&ticks[0].problem(), QpSettings::default()).unwrap();
    let (mut active, mut iters, mut reused, mut refined) = (0usize, 0usize, 0usize, 0usize);
    for t in ticks {
        apply(&mut s, t, full_update);
        assert!(s.solve().is_usable(), "{name}: fixture tick not solved");
        active += s.info().active_constraints;
        iters += s.info().iterations;
        reused += s.info().factorization_reused as usize;
        refined += s.info().refinement_steps;
    }
    let k = ticks.len() as f64;
    eprintln!(
        "{name}: n = {}, {:.1} active on average, {:.2} iterations per warm tick, working-set factorisation reused on {:.0} % of ticks, {:.2} refinement steps per tick",
        ticks[0].g.len(),
        active as f64 / k,
        iters as f64 / k,
        100.0 * reused as f64 / k,
        refined as f64 / k
    );
}

fn apply(s: &mut QpSolver, t: &DenseQp, full_update: bool) {
    if full_update {
        s.update_hessian(&t.h).unwrap();
        s.update_eq(&t.a_eq, &t.b_eq).unwrap();
    }
    s.update_linear_cost(&t.g).unwrap();
    s.update_ineq_bounds(&t.lo, &t.hi).unwrap();
    s.update_bounds(&t.lb, &t.ub).unwrap();
}

fn bench_shape(c: &mut Criterion, name: &str, ticks: &[DenseQp], full_update: bool) {
    describe(name, ticks, full_update);
    let n = ticks[0].g.len();
    let mut group = c.benchmark_group(name);
    for warm in [true, false] {
        let mut s = QpSolver::setup(&ticks[0].problem(), QpSettings::default()).unwrap();
        let mut i = 0;
        group.bench_function(if warm { "hylo_warm" } else { "hylo_cold" }, |b| {
            b.iter(|| {
                let t = &ticks[i % ticks.len()];
                i += 1;
                apply(&mut s, t, full_update);
                if !warm {
                    s.reset_warm_start();
                }
                black_box(s.solve())
            })
        });
    }
    if full_update {
        let mut s = QpSolver::setup(&ticks[0].problem(), QpSettings::default()).unwrap();
        let mut i = 0;
        group.bench_function("hylo_update_hessian_only", |b| {
            b.iter(|| {
                let t = &ticks[i % ticks.len()];
                i += 1;
                black_box(s.update_hessian(&t.h))
            })
        });
    }
    let forms: Vec<ClarabelForm> = ticks.iter().map(|t| clarabel_form(t, n)).collect();
    let mut cl = clarabel_solver(&forms[0], &ticks[0], n);
    let mut i = 0;
    group.bench_function("clarabel", |b| {
        b.iter(|| {
            let (t, f) = (&ticks[i % ticks.len()], &forms[i % ticks.len()]);
            i += 1;
            if full_update {
                cl.update_P(&f.p).unwrap();
                cl.update_A(&f.a).unwrap();
            }
            cl.update_q(&t.g).unwrap();
            cl.update_b(&f.b).unwrap();
            cl.solve();
            black_box(cl.solution.status)
        })
    });
    group.finish();
}

/// The recorded sequences' names (files `benches/data/<name>.qp`).
const RECORDED: [&str; 6] = [
    "mpc_drive",
    "mpc_walk",
    "mpc_crossing",
    "ik_drive",
    "ik_walk",
    "ik_crossing",
];

fn load_recorded(name: &str) -> QpSequence {
    let path = format!("{}/data/{name}.qp", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e} (cargo run --release --example record_qps)"));
    QpSequence::parse(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// DenseQp indices forward and back: 0, 1, …, n−1, n−2, …, 1 (then 0 again).
fn ping_pong(n: usize) -> Vec<usize> {
    (0..n).chain((1..n.saturating_sub(1)).rev()).collect()
}

/// The updates of one replayed tick, from tick `prev` (the solver's current data) to `cur`.
fn apply_recorded(s: &mut QpSolver, seq: &QpSequence, prev: usize, cur: usize) {
    let t = &seq.ticks[cur].qp;
    // A matrix differs between neighbours iff the later one says it changed.
    let later = &seq.ticks[prev.max(cur)];
    if later.h_changed && prev != cur {
        s.update_hessian(&t.h).unwrap();
    }
    s.update_linear_cost(&t.g).unwrap();
    if seq.m_eq > 0 {
        if later.a_eq_changed && prev != cur {
            s.update_eq(&t.a_eq, &t.b_eq).unwrap();
        } else {
            s.update_eq_rhs(&t.b_eq).unwrap();
        }
    }
    if seq.m > 0 {
        if later.c_changed && prev != cur {
            s.update_ineq_matrix(&t.c).unwrap();
        }
        s.update_ineq_bounds(&t.lo, &t.hi).unwrap();
    }
    if !t.lb.is_empty() {
        s.update_bounds(&t.lb, &t.ub).unwrap();
    }
}

/// A solver on the sequence, warmed up by one forward-and-back pass (every tick must solve);
/// prints the pass's mean iterations and active constraints.
fn recorded_solver(seq: &QpSequence, order: &[usize]) -> QpSolver {
    let mut s = QpSolver::setup(&seq.ticks[0].qp.problem(), QpSettings::default()).unwrap();
    let (mut iters, mut active, mut prev) = (0usize, 0usize, 0usize);
    for &i in order {
        apply_recorded(&mut s, seq, prev, i);
        let status = s.solve();
        assert!(status.is_usable(), "{}: tick {i} {status:?}", seq.name);
        iters += s.info().iterations;
        active += s.info().active_constraints;
        prev = i;
    }
    let k = order.len() as f64;
    let changed =
        |f: fn(&hylo_testkit::qp_record::QpTick) -> bool| seq.ticks.iter().filter(|t| f(t)).count();
    eprintln!(
        "recorded/{}: {} ticks, n = {}, m_eq = {}, m = {}; H changed on {}, A_eq on {}, C on {} ticks; {:.2} iterations and {:.1} active constraints per warm tick",
        seq.name,
        seq.ticks.len(),
        seq.n,
        seq.m_eq,
        seq.m,
        changed(|t| t.h_changed),
        changed(|t| t.a_eq_changed),
        changed(|t| t.c_changed),
        iters as f64 / k,
        active as f64 / k,
    );
    // Back at tick 0, ready for the timed replay.
    apply_recorded(&mut s, seq, prev, 0);
    assert!(s.solve().is_usable());
    s
}

fn recorded(c: &mut Criterion) {
    let mut group = c.benchmark_group("recorded");
    for name in RECORDED {
        let seq = load_recorded(name);
        let order = ping_pong(seq.ticks.len());
        let mut s = recorded_solver(&seq, &order);
        let (mut k, mut prev) = (1usize, 0usize);
        group.bench_function(name, |b| {
            b.iter(|| {
                let cur = order[k % order.len()];
                k += 1;
                apply_recorded(&mut s, &seq, prev, cur);
                prev = cur;
                black_box(s.solve())
            })
        });
    }
    group.finish();
}

fn qp(c: &mut Criterion) {
    let ik = ik_sequence();
    bench_shape(c, "qp_ik_n47", &ik, true);
    let mpc = mpc_sequence();
    bench_shape(c, "qp_mpc_n32", &mpc, false);
}

/// Runs `ticks` warm ticks of one shape in a plain loop (for perf or callgrind, with
/// `--toggle-collect=qp::profile_ticks`).
#[inline(never)]
fn profile_ticks(s: &mut QpSolver, seq: &[DenseQp], full_update: bool, ticks: usize) -> usize {
    let mut solved = 0;
    for i in 0..ticks {
        apply(s, &seq[i % seq.len()], full_update);
        solved += s.solve().is_usable() as usize;
    }
    solved
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(60).warm_up_time(std::time::Duration::from_secs(1)).measurement_time(std::time::Duration::from_secs(3));
    targets = qp, recorded
}

/// `HYLO_QP_PROFILE=ik` (or `mpc`) with optional `HYLO_QP_TICKS` runs that shape's warm ticks
/// outside criterion, for profiling; otherwise the criterion benchmarks run.
pub fn main() {
    if let Ok(shape) = std::env::var("HYLO_QP_PROFILE") {
        let ticks: usize = std::env::var("HYLO_QP_TICKS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(10_000);
        let (seq, full) = if shape == "ik" {
            (ik_sequence(), true)
        } else {
            (mpc_sequence(), false)
        };
        let mut s = QpSolver::setup(&seq[0].problem(), QpSettings::default()).unwrap();
        let t = std::time::Instant::now();
        let solved = profile_ticks(&mut s, &seq, full, ticks);
        let mean = t.elapsed().as_secs_f64() * 1e6 / ticks as f64;
        // The fastest pass over the sequence: robust to other load on a shared machine.
        let mut fastest = f64::INFINITY;
        for _ in 0..(ticks / seq.len()).max(1) {
            let t = std::time::Instant::now();
            profile_ticks(&mut s, &seq, full, seq.len());
            fastest = fastest.min(t.elapsed().as_secs_f64() * 1e6 / seq.len() as f64);
        }
        eprintln!(
            "{shape}: {solved}/{ticks} solved, {mean:.3} µs per tick, fastest pass {fastest:.3} µs per tick"
        );
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
