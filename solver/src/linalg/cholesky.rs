//! Dense Cholesky factorisation $A = L L^\top$ in place, tuned for $n \le 150$.
//!
//! Left-looking by panels of four columns: the panel is first updated with all previous
//! columns by an $8 \times 4$ register-blocked kernel ($A_{P} \mathrel{-}= L_{P,0:j} L_{J,0:j}^\top$),
//! then factorised column by column. Only the lower triangle of the buffer is read and the
//! upper triangle is left holding scratch values.
use super::vecops::{axpy, scale};
use super::Arch;

/// A pivot of the factorisation was not positive enough.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotPositiveDefinite {
    /// Column whose pivot failed.
    pub index: usize,
}

/// `A[i0..i0+4V, j0..j0+C] -= L[i0..i0+4V, 0..j0] · L[j0..j0+C, 0..j0]ᵀ`, where `left` holds
/// columns `0..j0` and `right` columns `j0..` of the column-major buffer (leading dimension
/// `ld`): `V` vectors of four rows by `C` columns of accumulators, one broadcast per column
/// and one load per vector for each `p`.
#[inline(always)]
fn panel_update<A: Arch, const V: usize, const C: usize>(
    arch: A,
    left: &[f64],
    right: &mut [f64],
    ld: usize,
    i0: usize,
    j0: usize,
) {
    let mut acc = [[arch.zero(); V]; C];
    // One check for the whole kernel: every column of `left` has `ld` entries, and
    // `i0 + 4V <= ld`, `j0 + C <= ld` (the callers' loop bounds).
    assert!(
        i0 + 4 * V <= ld
            && j0 + C <= ld
            && left.len() % ld == 0
            && right.len() >= (C - 1) * ld + i0 + 4 * V
    );
    for col in left.chunks_exact(ld) {
        let p = col.as_ptr();
        let mut li = [arch.zero(); V];
        for v in 0..V {
            // SAFETY: i0 + 4v + 4 <= ld = col.len() (asserted above).
            li[v] = unsafe { arch.load_ptr(p.add(i0 + 4 * v)) };
        }
        for c in 0..C {
            // acc_c += L_{i0.., p} L_{j0+c, p}
            // SAFETY: j0 + c < ld = col.len() (asserted above).
            let ljc = arch.splat(unsafe { *p.add(j0 + c) });
            for v in 0..V {
                acc[c][v] = arch.vfma(li[v], ljc, acc[c][v]);
            }
        }
    }
    let pr = right.as_mut_ptr();
    for c in 0..C {
        for v in 0..V {
            let o = c * ld + i0 + 4 * v;
            // SAFETY: o + 4 <= (C-1)·ld + i0 + 4V <= right.len() (asserted above).
            unsafe {
                let t = arch.vsub(arch.load_ptr(pr.add(o)), acc[c][v]);
                arch.store_ptr(t, pr.add(o));
            }
        }
    }
}

/// Updates rows `j0..ld` of the panel (`ld - j0` is a multiple of 4).
#[inline(always)]
fn panel_update_rows<A: Arch, const C: usize>(arch: A, a: &mut [f64], ld: usize, j0: usize) {
    let (left, right) = a.split_at_mut(j0 * ld);
    let mut i0 = j0;
    while i0 + 8 <= ld {
        panel_update::<A, 2, C>(arch, left, right, ld, i0, j0);
        i0 += 8;
    }
    if i0 + 4 <= ld {
        panel_update::<A, 1, C>(arch, left, right, ld, i0, j0);
    }
}

/// The leading dimension the factor buffers use for `n` columns: `n` rounded up to a multiple of
/// four, so that the row blocks of the kernels never need a scalar tail.
#[inline]
pub fn padded_ld(n: usize) -> usize {
    n.div_ceil(4) * 4
}

/// Factorises the lower triangle of the `n×n` matrix stored column-major with leading dimension
/// `ld = padded_ld(n)` in `a` as $L L^\top$ in place, and writes $1/L_{jj}$ to `inv_diag`.
/// Rows `n..ld` of every column must be zero on entry (they stay zero).
///
/// A pivot $d_j = L_{jj}^2$ that is not above `min_pivot` (or is NaN) stops the factorisation
/// with [`NotPositiveDefinite`]; on success the smallest pivot $\min_j d_j$ is returned.
/// Allocation: none.
#[inline(always)]
pub(crate) fn cholesky_in_place<A: Arch>(
    arch: A,
    a: &mut [f64],
    n: usize,
    inv_diag: &mut [f64],
    min_pivot: f64,
) -> Result<f64, NotPositiveDefinite> {
    let ld = padded_ld(n);
    let a = &mut a[..ld * n];
    let mut smallest = f64::INFINITY;
    let mut j0 = 0;
    while j0 < n {
        let jb = (n - j0).min(4);
        if j0 > 0 {
            match jb {
                4 => panel_update_rows::<A, 4>(arch, a, ld, j0),
                3 => panel_update_rows::<A, 3>(arch, a, ld, j0),
                2 => panel_update_rows::<A, 2>(arch, a, ld, j0),
                _ => panel_update_rows::<A, 1>(arch, a, ld, j0),
            }
        }
        for c in 0..jb {
            let j = j0 + c;
            let (left, right) = a.split_at_mut(j * ld);
            let col_j = &mut right[..n];
            for jp in j0..j {
                let col_p = &left[jp * ld..jp * ld + n];
                // A_{j:, j} -= L_{j, jp} L_{j:, jp}
                axpy(arch, -col_p[j], &col_p[j..], &mut col_j[j..]);
            }
            let d = col_j[j];
            if !(d > min_pivot) {
                return Err(NotPositiveDefinite { index: j });
            }
            smallest = smallest.min(d);
            // 1/√d as √d · (1/d): the square root and the division run in parallel.
            let l = d.sqrt();
            let inv = l * (1.0 / d);
            col_j[j] = l;
            inv_diag[j] = inv;
            // L_{j+1:, j} = A_{j+1:, j} / L_jj
            scale(inv, &mut col_j[j + 1..]);
        }
        j0 += jb;
    }
    Ok(smallest)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::Portable;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn random_spd(n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
        let b: Vec<f64> = (0..n * n).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                let mut s = if i == j { 0.5 } else { 0.0 };
                for k in 0..n {
                    s += b[k * n + i] * b[k * n + j];
                }
                a[j * n + i] = s;
            }
        }
        a
    }

    #[test]
    fn reconstructs_lower_times_transpose_for_sizes_0_to_70() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for n in 0..70 {
            let a = random_spd(n, &mut rng);
            let ld = padded_ld(n);
            let mut l = vec![0.0; ld * n];
            for j in 0..n {
                l[j * ld..j * ld + n].copy_from_slice(&a[j * n..(j + 1) * n]);
            }
            let mut inv = vec![0.0; n];
            cholesky_in_place(Portable, &mut l, n, &mut inv, 0.0).unwrap();
            let max = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..n {
                for j in 0..=i {
                    let mut s = 0.0;
                    for k in 0..=j {
                        s += l[k * ld + i] * l[k * ld + j];
                    }
                    assert!(
                        (s - a[j * n + i]).abs() <= 1e-12 * (1.0 + max),
                        "n={n} ({i},{j})"
                    );
                }
                assert!((inv[i] * l[i * ld + i] - 1.0).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn rejects_indefinite_at_the_failing_pivot() {
        // diag(1, -1, 1): fails at column 1 (leading dimension 4).
        let mut a = vec![1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let mut inv = [0.0; 3];
        assert_eq!(
            cholesky_in_place(Portable, &mut a, 3, &mut inv, 0.0),
            Err(NotPositiveDefinite { index: 1 })
        );
        let mut nan = vec![f64::NAN, 0.0, 0.0, 0.0];
        assert!(cholesky_in_place(Portable, &mut nan, 1, &mut inv, 0.0).is_err());
    }
}
