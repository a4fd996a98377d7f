//! Triangular solves with the Cholesky factor $L$ (column-major with leading dimension `ld`,
//! lower, `inv_diag` = $1/L_{jj}$), and the symmetric product.
use super::vecops::{axpy, axpy4, dot, dot4};
use super::Arch;

/// $y \leftarrow L^{-1} y$, where `y[..start]` is known to be zero (a bound's unit vector
/// $e_j$ starts at $j$). Column-oriented: four columns at a time, one pass over `y` each.
/// Allocation: none.
#[inline(always)]
pub(crate) fn forward_solve<A: Arch>(
    arch: A,
    l: &[f64],
    ld: usize,
    n: usize,
    inv_diag: &[f64],
    y: &mut [f64],
    start: usize,
) {
    let y = &mut y[..n];
    let mut j = start;
    while j + 4 <= n {
        // Solve the 4×4 diagonal block, then y[j+4..] -= L[j+4.., j..j+4] y[j..j+4].
        let c0 = &l[j * ld..j * ld + n];
        let c1 = &l[(j + 1) * ld..(j + 1) * ld + n];
        let c2 = &l[(j + 2) * ld..(j + 2) * ld + n];
        let c3 = &l[(j + 3) * ld..(j + 3) * ld + n];
        let y0 = y[j] * inv_diag[j];
        let y1 = (y[j + 1] - c0[j + 1] * y0) * inv_diag[j + 1];
        let y2 = (y[j + 2] - c0[j + 2] * y0 - c1[j + 2] * y1) * inv_diag[j + 2];
        let y3 = (y[j + 3] - c0[j + 3] * y0 - c1[j + 3] * y1 - c2[j + 3] * y2) * inv_diag[j + 3];
        y[j] = y0;
        y[j + 1] = y1;
        y[j + 2] = y2;
        y[j + 3] = y3;
        let r = j + 4;
        axpy4(
            arch,
            [-y0, -y1, -y2, -y3],
            &c0[r..],
            &c1[r..],
            &c2[r..],
            &c3[r..],
            &mut y[r..],
        );
        j += 4;
    }
    while j < n {
        let yj = y[j] * inv_diag[j];
        y[j] = yj;
        let c = &l[j * ld..j * ld + n];
        // y[j+1..] -= L[j+1.., j] y_j
        axpy(arch, -yj, &c[j + 1..], &mut y[j + 1..]);
        j += 1;
    }
}

/// $x \leftarrow L^{-\top} x$. Row blocks of four from the bottom, sharing the loads of `x`.
/// Allocation: none.
#[inline(always)]
pub(crate) fn backward_solve<A: Arch>(
    arch: A,
    l: &[f64],
    ld: usize,
    n: usize,
    inv_diag: &[f64],
    x: &mut [f64],
) {
    let x = &mut x[..n];
    let mut j = n;
    while j >= 4 {
        let b = j - 4;
        let c0 = &l[b * ld..b * ld + n];
        let c1 = &l[(b + 1) * ld..(b + 1) * ld + n];
        let c2 = &l[(b + 2) * ld..(b + 2) * ld + n];
        let c3 = &l[(b + 3) * ld..(b + 3) * ld + n];
        // s_k = L[j.., b+k]ᵀ x[j..]
        let s = dot4(arch, &c0[j..], &c1[j..], &c2[j..], &c3[j..], &x[j..]);
        let x3 = (x[b + 3] - s[3]) * inv_diag[b + 3];
        let x2 = (x[b + 2] - s[2] - c2[b + 3] * x3) * inv_diag[b + 2];
        let x1 = (x[b + 1] - s[1] - c1[b + 2] * x2 - c1[b + 3] * x3) * inv_diag[b + 1];
        let x0 = (x[b] - s[0] - c0[b + 1] * x1 - c0[b + 2] * x2 - c0[b + 3] * x3) * inv_diag[b];
        x[b] = x0;
        x[b + 1] = x1;
        x[b + 2] = x2;
        x[b + 3] = x3;
        j = b;
    }
    while j > 0 {
        j -= 1;
        let c = &l[j * ld..j * ld + n];
        // x_j = (x_j - L[j+1.., j]ᵀ x[j+1..]) / L_jj
        let s = dot(arch, &c[j + 1..], &x[j + 1..]);
        x[j] = (x[j] - s) * inv_diag[j];
    }
}

/// $y \leftarrow S x$ for the symmetric matrix whose **lower triangle** is stored column-major in
/// `s` (n×n, leading dimension n; the upper triangle is not read). By blocks of four columns
/// $J$: the $4 \times 4$ diagonal block, then $y_J \mathrel{+}= S_{R,J}^\top x_R$ (four dot
/// products) and $y_R \mathrel{+}= S_{R,J} x_J$ (one pass), $R$ the rows below. Allocation: none.
#[inline(always)]
pub(crate) fn symv<A: Arch>(arch: A, s: &[f64], n: usize, x: &[f64], y: &mut [f64]) {
    let x = &x[..n];
    let y = &mut y[..n];
    y.fill(0.0);
    let mut j = 0;
    while j + 4 <= n {
        let c = [
            &s[j * n..(j + 1) * n],
            &s[(j + 1) * n..(j + 2) * n],
            &s[(j + 2) * n..(j + 3) * n],
            &s[(j + 3) * n..(j + 4) * n],
        ];
        // diagonal block, its upper part mirrored from the lower
        for a in 0..4 {
            let mut t = 0.0;
            for b in 0..4 {
                let v = if a >= b { c[b][j + a] } else { c[a][j + b] };
                t = arch.fma(v, x[j + b], t);
            }
            y[j + a] += t;
        }
        let r = j + 4;
        // y_J += S[R, J]ᵀ x_R
        let d = dot4(
            arch,
            &c[0][r..],
            &c[1][r..],
            &c[2][r..],
            &c[3][r..],
            &x[r..],
        );
        for a in 0..4 {
            y[j + a] += d[a];
        }
        // y_R += S[R, J] x_J
        axpy4(
            arch,
            [x[j], x[j + 1], x[j + 2], x[j + 3]],
            &c[0][r..],
            &c[1][r..],
            &c[2][r..],
            &c[3][r..],
            &mut y[r..],
        );
        j += 4;
    }
    while j < n {
        let col = &s[j * n + j..(j + 1) * n];
        // y_j += S[j.., j]ᵀ x[j..] ; y[j+1..] += x_j S[j+1.., j]
        let d = dot(arch, col, &x[j..]);
        y[j] += d;
        axpy(arch, x[j], &col[1..], &mut y[j + 1..]);
        j += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::cholesky::{cholesky_in_place, padded_ld};
    use crate::linalg::Portable;

    #[test]
    fn solves_invert_the_factor() {
        for n in 0..23 {
            let mut a = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    a[j * n + i] = 1.0 / (1.0 + (i as f64 - j as f64).abs())
                        + if i == j { n as f64 } else { 0.0 };
                }
            }
            let ld = padded_ld(n);
            let mut l = vec![0.0; ld * n];
            for j in 0..n {
                l[j * ld..j * ld + n].copy_from_slice(&a[j * n..(j + 1) * n]);
            }
            let mut inv = vec![0.0; n];
            cholesky_in_place(Portable, &mut l, n, &mut inv, 0.0).unwrap();
            for start in 0..n.max(1) {
                let b: Vec<f64> = (0..n)
                    .map(|i| {
                        if i < start {
                            0.0
                        } else {
                            (i as f64).sin() + 0.3
                        }
                    })
                    .collect();
                let mut y = b.clone();
                forward_solve(Portable, &l, ld, n, &inv, &mut y, start);
                backward_solve(Portable, &l, ld, n, &inv, &mut y);
                let mut ay = vec![0.0; n];
                symv(Portable, &a, n, &y, &mut ay);
                for i in 0..n {
                    assert!((ay[i] - b[i]).abs() < 1e-11, "n={n} start={start} i={i}");
                }
            }
        }
    }
}
