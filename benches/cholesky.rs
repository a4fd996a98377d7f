//! Dense Cholesky at the solver's sizes: hylo-solver's kernel against faer's `cholesky_in_place`.
//!
//! `cargo bench --bench cholesky`
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{
    cholesky_in_place, cholesky_in_place_scratch, LltRegularization,
};
use faer::{MatMut, Par};
use std::hint::black_box;

fn spd(n: usize) -> Vec<f64> {
    let mut a = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            a[j * n + i] =
                1.0 / (1.0 + (i as f64 - j as f64).abs()) + if i == j { n as f64 } else { 0.0 };
        }
    }
    a
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("cholesky");
    for &n in &[16usize, 32, 47, 64, 100, 150] {
        let a = spd(n);
        let ld = hylo_solver::linalg::padded_ld(n);
        let mut padded = vec![0.0; ld * n];
        for j in 0..n {
            padded[j * ld..j * ld + n].copy_from_slice(&a[j * n..(j + 1) * n]);
        }
        let mut work_pad = padded.clone();
        let mut work = a.clone();
        let mut inv = vec![0.0; n];
        group.bench_with_input(BenchmarkId::new("hylo", n), &n, |b, &n| {
            b.iter(|| {
                work_pad.copy_from_slice(&padded);
                black_box(
                    hylo_solver::linalg::cholesky_in_place(&mut work_pad, n, &mut inv).unwrap(),
                );
            })
        });
        let mut mem = MemBuffer::new(cholesky_in_place_scratch::<f64>(
            n,
            Par::Seq,
            Default::default(),
        ));
        group.bench_with_input(BenchmarkId::new("faer", n), &n, |b, &n| {
            b.iter(|| {
                work.copy_from_slice(&a);
                let m = MatMut::from_column_major_slice_mut(&mut work, n, n);
                let stack = MemStack::new(&mut mem);
                black_box(
                    cholesky_in_place(
                        m,
                        LltRegularization::default(),
                        Par::Seq,
                        stack,
                        Default::default(),
                    )
                    .unwrap(),
                );
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
