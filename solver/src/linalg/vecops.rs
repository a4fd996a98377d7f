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
/// Eight lanes per row (two AVX2 registers) so that independent FMA chains hide the latency;
/// a four-wide step and a scalar tail finish.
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
    let xs = [&x0[..n], &x1[..n], &x2[..n], &x3[..n]];
    let mut acc = [[0.0f64; 8]; 4];
    let full = n - n % 8;
    let mut o = 0;
    while o < full {
        let yb: &[f64; 8] = y[o..o + 8].try_into().unwrap_or(&[0.0; 8]);
        for r in 0..4 {
            let xb: &[f64; 8] = xs[r][o..o + 8].try_into().unwrap_or(&[0.0; 8]);
            for k in 0..8 {
                // acc_rk += x_r,k y_k
                acc[r][k] = arch.fma(xb[k], yb[k], acc[r][k]);
            }
        }
        o += 8;
    }
    if n - o >= 4 {
        let yb: &[f64; 4] = y[o..o + 4].try_into().unwrap_or(&[0.0; 4]);
        for r in 0..4 {
            let xb: &[f64; 4] = xs[r][o..o + 4].try_into().unwrap_or(&[0.0; 4]);
            for k in 0..4 {
                acc[r][k] = arch.fma(xb[k], yb[k], acc[r][k]);
            }
        }
        o += 4;
    }
    let mut out = [0.0; 4];
    for r in 0..4 {
        let a = &acc[r];
        let mut t = ((a[0] + a[4]) + (a[2] + a[6])) + ((a[1] + a[5]) + (a[3] + a[7]));
        for i in o..n {
            t = arch.fma(xs[r][i], y[i], t);
        }
        out[r] = t;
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

/// $\|x\|_\infty$ (0 for an empty slice; NaN if an entry is NaN).
#[inline(always)]
pub(crate) fn norm_inf(x: &[f64]) -> f64 {
    let mut m = 0.0f64;
    let mut nan = false;
    for &v in x {
        let a = v.abs();
        m = if a > m { a } else { m };
        nan |= a.is_nan();
    }
    if nan {
        f64::NAN
    } else {
        m
    }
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
