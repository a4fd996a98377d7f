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
    let inv_diag = &inv_diag[..n];
    let mut j = start;
    while j + 4 <= n {
        // Columns j..j+4 from row j: the 4×4 diagonal block, then the rows below it.
        let col = |k: usize| &l[(j + k) * ld + j..(j + k) * ld + n];
        let (c0, c1, c2, c3) = (col(0), col(1), col(2), col(3));
        let (Some((d0, r0)), Some((d1, r1)), Some((d2, r2)), Some((d3, r3))) = (
            c0.split_first_chunk::<4>(),
            c1.split_first_chunk::<4>(),
            c2.split_first_chunk::<4>(),
            c3.split_first_chunk::<4>(),
        ) else {
            break;
        };
        let (Some((yb, yr)), Some(inv)) = (
            y[j..].split_first_chunk_mut::<4>(),
            inv_diag[j..].first_chunk::<4>(),
        ) else {
            break;
        };
        let y0 = yb[0] * inv[0];
        let y1 = (yb[1] - d0[1] * y0) * inv[1];
        let y2 = (yb[2] - d0[2] * y0 - d1[2] * y1) * inv[2];
        let y3 = (yb[3] - d0[3] * y0 - d1[3] * y1 - d2[3] * y2) * inv[3];
        *yb = [y0, y1, y2, y3];
        let _ = d3;
        // y[j+4..] -= L[j+4.., j..j+4] y[j..j+4]
        axpy4(arch, [-y0, -y1, -y2, -y3], r0, r1, r2, r3, yr);
        j += 4;
    }
    while j < n {
        let yj = y[j] * inv_diag[j];
        y[j] = yj;
        let c = &l[j * ld + j + 1..j * ld + n];
        // y[j+1..] -= L[j+1.., j] y_j
        axpy(arch, -yj, c, &mut y[j + 1..]);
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
    let inv_diag = &inv_diag[..n];
    let mut j = n;
    while j >= 4 {
        let b = j - 4;
        let col = |k: usize| &l[(b + k) * ld + b..(b + k) * ld + n];
        let (c0, c1, c2, c3) = (col(0), col(1), col(2), col(3));
        let (Some((d0, r0)), Some((d1, r1)), Some((d2, r2)), Some((_, r3))) = (
            c0.split_first_chunk::<4>(),
            c1.split_first_chunk::<4>(),
            c2.split_first_chunk::<4>(),
            c3.split_first_chunk::<4>(),
        ) else {
            break;
        };
        let (Some((xb, xr)), Some(inv)) = (
            x[b..].split_first_chunk_mut::<4>(),
            inv_diag[b..].first_chunk::<4>(),
        ) else {
            break;
        };
        // s_k = L[j.., b+k]ᵀ x[j..]
        let s = dot4(arch, r0, r1, r2, r3, xr);
        let x3 = (xb[3] - s[3]) * inv[3];
        let x2 = (xb[2] - s[2] - d2[3] * x3) * inv[2];
        let x1 = (xb[1] - s[1] - d1[2] * x2 - d1[3] * x3) * inv[1];
        let x0 = (xb[0] - s[0] - d0[1] * x1 - d0[2] * x2 - d0[3] * x3) * inv[0];
        *xb = [x0, x1, x2, x3];
        j = b;
    }
    while j > 0 {
        j -= 1;
        let c = &l[j * ld + j + 1..j * ld + n];
        // x_j = (x_j - L[j+1.., j]ᵀ x[j+1..]) / L_jj
        let s = dot(arch, c, &x[j + 1..]);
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
