//! Vector kernels: dot products, `axpy`, scaling, norms (Clarabel `algebra/math_traits.rs`).
use super::Arch;

/// $x^\top y$ over `x.len()` entries (`y` at least as long). Eight independent accumulators.
#[inline(always)]
pub(crate) fn dot<A: Arch>(arch: A, x: &[f64], y: &[f64]) -> f64 {
    let n = x.len();
    let y = &y[..n];
    let mut acc = [0.0f64; 8];
    let mut xc = x.chunks_exact(8);
    let mut yc = y.chunks_exact(8);
    for (xs, ys) in (&mut xc).zip(&mut yc) {
        for k in 0..8 {
            // acc_k += x_k y_k
            acc[k] = arch.fma(xs[k], ys[k], acc[k]);
        }
    }
    let (xr, yr) = (xc.remainder(), yc.remainder());
    let mut i = 0;
    if xr.len() >= 4 {
        for k in 0..4 {
            acc[k] = arch.fma(xr[k], yr[k], acc[k]);
        }
        i = 4;
    }
    let mut tail = 0.0;
    while i < xr.len() {
        tail = arch.fma(xr[i], yr[i], tail);
        i += 1;
    }
    ((acc[0] + acc[4]) + (acc[2] + acc[6])) + ((acc[1] + acc[5]) + (acc[3] + acc[7])) + tail
}

/// Four dot products sharing one vector: $(x_0^\top y, \dots, x_3^\top y)$, all of `y.len()`.
#[inline(always)]
pub(crate) fn dot4<A: Arch>(
    arch: A,
    x0: &[f64],
    x1: &[f64],
    x2: &[f64],
    x3: &[f64],
    y: &[f64],
) -> [f64; 4] {
    let n = y.len();
    let (x0, x1, x2, x3) = (&x0[..n], &x1[..n], &x2[..n], &x3[..n]);
    let mut acc = [[0.0f64; 4]; 4];
    let blocks = n / 4;
    for b in 0..blocks {
        let o = 4 * b;
        for k in 0..4 {
            let yk = y[o + k];
            acc[0][k] = arch.fma(x0[o + k], yk, acc[0][k]);
            acc[1][k] = arch.fma(x1[o + k], yk, acc[1][k]);
            acc[2][k] = arch.fma(x2[o + k], yk, acc[2][k]);
            acc[3][k] = arch.fma(x3[o + k], yk, acc[3][k]);
        }
    }
    let mut out = [0.0; 4];
    for r in 0..4 {
        out[r] = (acc[r][0] + acc[r][2]) + (acc[r][1] + acc[r][3]);
    }
    for i in 4 * blocks..n {
        out[0] = arch.fma(x0[i], y[i], out[0]);
        out[1] = arch.fma(x1[i], y[i], out[1]);
        out[2] = arch.fma(x2[i], y[i], out[2]);
        out[3] = arch.fma(x3[i], y[i], out[3]);
    }
    out
}

/// $y \mathrel{+}= a x$ over `x.len()` entries.
#[inline(always)]
pub(crate) fn axpy<A: Arch>(arch: A, a: f64, x: &[f64], y: &mut [f64]) {
    let n = x.len();
    let y = &mut y[..n];
    let mut xc = x.chunks_exact(8);
    let mut yc = y.chunks_exact_mut(8);
    for (xs, ys) in (&mut xc).zip(&mut yc) {
        for k in 0..8 {
            // y_k += a x_k
            ys[k] = arch.fma(a, xs[k], ys[k]);
        }
    }
    for (xv, yv) in xc.remainder().iter().zip(yc.into_remainder()) {
        *yv = arch.fma(a, *xv, *yv);
    }
}

/// $y \mathrel{+}= a_0 x_0 + a_1 x_1 + a_2 x_2 + a_3 x_3$ over `y.len()` entries (one pass over `y`).
#[inline(always)]
pub(crate) fn axpy4<A: Arch>(
    arch: A,
    a: [f64; 4],
    x0: &[f64],
    x1: &[f64],
    x2: &[f64],
    x3: &[f64],
    y: &mut [f64],
) {
    let n = y.len();
    let (x0, x1, x2, x3) = (&x0[..n], &x1[..n], &x2[..n], &x3[..n]);
    for i in 0..n {
        // y_i += a_0 x0_i + a_1 x1_i + a_2 x2_i + a_3 x3_i
        let mut s = arch.fma(a[0], x0[i], y[i]);
        s = arch.fma(a[1], x1[i], s);
        s = arch.fma(a[2], x2[i], s);
        y[i] = arch.fma(a[3], x3[i], s);
    }
}

/// $x \leftarrow a x$.
#[inline(always)]
pub(crate) fn scale(a: f64, x: &mut [f64]) {
    for v in x {
        *v *= a;
    }
}

/// $\|x\|_\infty$ (0 for an empty slice; NaN propagates as NaN).
#[inline(always)]
pub(crate) fn norm_inf(x: &[f64]) -> f64 {
    let mut m = 0.0f64;
    for &v in x {
        let a = v.abs();
        if a > m || a.is_nan() {
            m = a;
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::Portable;

    #[test]
    fn dot_axpy_match_naive_for_all_lengths() {
        for n in 0..40 {
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
            let y: Vec<f64> = (0..n).map(|i| (i as f64 * 0.91).cos()).collect();
            let naive: f64 = x.iter().zip(&y).map(|(a, b)| a * b).sum();
            assert!((dot(Portable, &x, &y) - naive).abs() <= 1e-13 * (1.0 + naive.abs()));
            let d4 = dot4(Portable, &x, &y, &x, &y, &y);
            assert!((d4[0] - naive).abs() <= 1e-13 * (1.0 + naive.abs()));
            let mut z = y.clone();
            axpy(Portable, 2.0, &x, &mut z);
            for i in 0..n {
                assert!((z[i] - (y[i] + 2.0 * x[i])).abs() <= 1e-15);
            }
        }
    }
}
