//! Vector kernels: dot products, `axpy`, scaling, norms (Clarabel `algebra/math_traits.rs`).
use super::Arch;

// The four hot kernels below check every slice length once on entry (by re-slicing to `n`)
// and then read and write through raw pointers at offsets `o + 4 <= n` or `o + 8 <= n`; the last
// `n % 4` entries go through masked loads and stores of the in-bounds remainder slices.

/// $x^\top y$ over `x.len()` entries (`y` at least as long). Two vector accumulators over
/// chunks of eight, one of four, then a masked tail.
#[inline(always)]
pub(crate) fn dot<A: Arch>(arch: A, x: &[f64], y: &[f64]) -> f64 {
    let n = x.len();
    let y = &y[..n];
    let (px, py) = (x.as_ptr(), y.as_ptr());
    let (mut a0, mut a1) = (arch.zero(), arch.zero());
    let mut o = 0;
    while o + 8 <= n {
        // SAFETY: o + 8 <= n = x.len() = y.len().
        unsafe {
            // acc += x y, eight lanes
            a0 = arch.vfma(arch.load_ptr(px.add(o)), arch.load_ptr(py.add(o)), a0);
            a1 = arch.vfma(
                arch.load_ptr(px.add(o + 4)),
                arch.load_ptr(py.add(o + 4)),
                a1,
            );
        }
        o += 8;
    }
    if o + 4 <= n {
        // SAFETY: o + 4 <= n.
        unsafe { a0 = arch.vfma(arch.load_ptr(px.add(o)), arch.load_ptr(py.add(o)), a0) };
        o += 4;
    }
    if o < n {
        // masked tail: the missing lanes are zero
        a1 = arch.vfma(arch.load_partial(&x[o..]), arch.load_partial(&y[o..]), a1);
    }
    arch.hsum(arch.vadd(a0, a1))
}

/// Four dot products sharing one vector: $(x_0^\top y, \dots, x_3^\top y)$, all of `y.len()`.
/// Two vector accumulators per row (eight independent FMA chains), one transposing reduction.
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
    let p = [
        xs[0].as_ptr(),
        xs[1].as_ptr(),
        xs[2].as_ptr(),
        xs[3].as_ptr(),
    ];
    let py = y.as_ptr();
    let z = arch.zero();
    let (mut a, mut b) = ([z; 4], [z; 4]);
    let mut o = 0;
    while o + 8 <= n {
        // SAFETY: o + 8 <= n and every slice has length n.
        unsafe {
            let (y0, y1) = (arch.load_ptr(py.add(o)), arch.load_ptr(py.add(o + 4)));
            for r in 0..4 {
                // acc_r += x_r y
                a[r] = arch.vfma(arch.load_ptr(p[r].add(o)), y0, a[r]);
                b[r] = arch.vfma(arch.load_ptr(p[r].add(o + 4)), y1, b[r]);
            }
        }
        o += 8;
    }
    if o + 4 <= n {
        // SAFETY: o + 4 <= n.
        unsafe {
            let y0 = arch.load_ptr(py.add(o));
            for r in 0..4 {
                a[r] = arch.vfma(arch.load_ptr(p[r].add(o)), y0, a[r]);
            }
        }
        o += 4;
    }
    if o < n {
        // masked tail: the missing lanes are zero
        let y0 = arch.load_partial(&y[o..]);
        for r in 0..4 {
            b[r] = arch.vfma(arch.load_partial(&xs[r][o..]), y0, b[r]);
        }
    }
    arch.hsum4(
        arch.vadd(a[0], b[0]),
        arch.vadd(a[1], b[1]),
        arch.vadd(a[2], b[2]),
        arch.vadd(a[3], b[3]),
    )
}

/// $y \mathrel{+}= a x$ over `x.len()` entries.
#[inline(always)]
pub(crate) fn axpy<A: Arch>(arch: A, a: f64, x: &[f64], y: &mut [f64]) {
    let n = x.len();
    let y = &mut y[..n];
    let (px, py) = (x.as_ptr(), y.as_mut_ptr());
    let av = arch.splat(a);
    let mut o = 0;
    while o + 4 <= n {
        // SAFETY: o + 4 <= n = x.len() = y.len(); x and y do not overlap (& and &mut).
        unsafe {
            // y += a x
            let v = arch.vfma(av, arch.load_ptr(px.add(o)), arch.load_ptr(py.add(o)));
            arch.store_ptr(v, py.add(o));
        }
        o += 4;
    }
    if o < n {
        let v = arch.vfma(av, arch.load_partial(&x[o..]), arch.load_partial(&y[o..]));
        arch.store_partial(v, &mut y[o..]);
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
    let xs = [&x0[..n], &x1[..n], &x2[..n], &x3[..n]];
    let p = [
        xs[0].as_ptr(),
        xs[1].as_ptr(),
        xs[2].as_ptr(),
        xs[3].as_ptr(),
    ];
    let py = y.as_mut_ptr();
    let av = [
        arch.splat(a[0]),
        arch.splat(a[1]),
        arch.splat(a[2]),
        arch.splat(a[3]),
    ];
    let mut o = 0;
    while o + 4 <= n {
        // SAFETY: o + 4 <= n and every slice has length n; y does not overlap the x's.
        unsafe {
            // y += a_0 x0 + a_1 x1 + a_2 x2 + a_3 x3
            let mut v = arch.load_ptr(py.add(o));
            v = arch.vfma(av[0], arch.load_ptr(p[0].add(o)), v);
            v = arch.vfma(av[1], arch.load_ptr(p[1].add(o)), v);
            v = arch.vfma(av[2], arch.load_ptr(p[2].add(o)), v);
            v = arch.vfma(av[3], arch.load_ptr(p[3].add(o)), v);
            arch.store_ptr(v, py.add(o));
        }
        o += 4;
    }
    if o < n {
        let mut v = arch.load_partial(&y[o..]);
        for r in 0..4 {
            v = arch.vfma(av[r], arch.load_partial(&xs[r][o..]), v);
        }
        arch.store_partial(v, &mut y[o..]);
    }
}

/// $y = A x$ for the column-major `m×n` matrix `a` (`m = y.len()`, `n = x.len()`): rows in
/// blocks of 32 (eight independent accumulators over the columns), then of four, then a
/// masked tail. No horizontal sums, unlike a row-major product of dot products.
#[inline(always)]
pub(crate) fn gemv_col<A: Arch>(arch: A, a: &[f64], x: &[f64], y: &mut [f64]) {
    gemv_ld(arch, a, y.len(), x, y);
}

/// As [`gemv_col`] with leading dimension `lda` ≥ `y.len()`: column $j$ of $A$ is
/// `a[j*lda .. j*lda + m]`. Allocation: none.
#[inline(always)]
pub(crate) fn gemv_ld<A: Arch>(arch: A, a: &[f64], lda: usize, x: &[f64], y: &mut [f64]) {
    let (m, n) = (y.len(), x.len());
    assert!(lda >= m);
    let a = &a[..(n.max(1) - 1) * lda + if n > 0 { m } else { 0 }];
    let pa = a.as_ptr();
    let py = y.as_mut_ptr();
    let mut r = 0;
    while r + 32 <= m {
        let mut acc = [arch.zero(); 8];
        for (j, &xj) in x.iter().enumerate() {
            let xv = arch.splat(xj);
            for (q, acc) in acc.iter_mut().enumerate() {
                // SAFETY: j < n and r + 4q + 4 <= m, inside the m·n entries of `a`.
                *acc = arch.vfma(
                    xv,
                    unsafe { arch.load_ptr(pa.add(j * lda + r + 4 * q)) },
                    *acc,
                );
            }
        }
        for (q, acc) in acc.iter().enumerate() {
            // SAFETY: r + 4q + 4 <= m = y.len().
            unsafe { arch.store_ptr(*acc, py.add(r + 4 * q)) };
        }
        r += 32;
    }
    while r + 4 <= m {
        let (mut a0, mut a1) = (arch.zero(), arch.zero());
        let mut j = 0;
        while j + 2 <= n {
            // SAFETY: j + 1 < n and r + 4 <= m.
            unsafe {
                a0 = arch.vfma(arch.splat(x[j]), arch.load_ptr(pa.add(j * lda + r)), a0);
                a1 = arch.vfma(
                    arch.splat(x[j + 1]),
                    arch.load_ptr(pa.add((j + 1) * lda + r)),
                    a1,
                );
            }
            j += 2;
        }
        if j < n {
            // SAFETY: j < n and r + 4 <= m.
            a0 = arch.vfma(
                arch.splat(x[j]),
                unsafe { arch.load_ptr(pa.add(j * lda + r)) },
                a0,
            );
        }
        // SAFETY: r + 4 <= m.
        unsafe { arch.store_ptr(arch.vadd(a0, a1), py.add(r)) };
        r += 4;
    }
    if r < m {
        let mut acc = arch.zero();
        for (j, &xj) in x.iter().enumerate() {
            let col = &a[j * lda + r..j * lda + m];
            acc = arch.vfma(arch.splat(xj), arch.load_partial(col), acc);
        }
        arch.store_partial(acc, &mut y[r..]);
    }
}

/// $x \leftarrow a x$.
/// `acc[q] += Σ_{j ∈ cols} x_j · a[j·lda + r + 4q .. +4]` for the chunks `q ∈ Q0..Q1` of one
/// 32-row block (the others are known to be zero in these columns).
///
/// # Safety
/// Every column of `cols` must have the rows `r..r+32` inside `a` (`pa` its start).
#[inline(always)]
unsafe fn block_cols<A: Arch, const Q0: usize, const Q1: usize>(
    arch: A,
    acc: &mut [A::V; 8],
    pa: *const f64,
    lda: usize,
    r: usize,
    cols: std::ops::Range<usize>,
    x: &[f64],
) {
    for j in cols {
        let xv = arch.splat(x[j]);
        for q in Q0..Q1 {
            // SAFETY: the caller's contract.
            acc[q] = arch.vfma(
                xv,
                unsafe { arch.load_ptr(pa.add(j * lda + r + 4 * q)) },
                acc[q],
            );
        }
    }
}

/// The schedule of [`gemv_col_sched`] for an `m`-row column-major matrix whose column $j$ is
/// zero above row `first[j]`: for each block `b` of 32 rows (`m / 32` of them), the columns
/// with a non-zero entry in the block, ascending within groups of the same first non-zero
/// four-row chunk `q` of the block; group `q` is `sched[ptr[9 b + q] .. ptr[9 b + q + 1]]`.
/// `sched` holds `(m / 32) · n` entries and `ptr` `(m / 32) · 9`. Allocation: none.
pub(crate) fn col_schedule(first: &[usize], m: usize, sched: &mut [u32], ptr: &mut [usize]) {
    let mut len = 0;
    for b in 0..m / 32 {
        let r = 32 * b;
        for q in 0..8 {
            ptr[9 * b + q] = len;
            for (j, &f) in first.iter().enumerate() {
                if f < r + 32 && f.saturating_sub(r) / 4 == q {
                    sched[len] = j as u32;
                    len += 1;
                }
            }
        }
        ptr[9 * b + 8] = len;
    }
}

/// `acc[q] += x_j · a[j·lda + r + 4q .. +4]` for `q ∈ Q0..8` and every column `j` of `cols`.
///
/// # Safety
/// Every column of `cols` must be `< x.len()` and have the rows `r..r+32` inside `a` (`pa` its
/// start).
#[inline(always)]
unsafe fn sched_cols<A: Arch, const Q0: usize>(
    arch: A,
    acc: &mut [A::V; 8],
    pa: *const f64,
    lda: usize,
    r: usize,
    cols: &[u32],
    x: &[f64],
) {
    for &j in cols {
        let j = j as usize;
        // SAFETY: the caller's contract (j < x.len()).
        let xv = arch.splat(unsafe { *x.get_unchecked(j) });
        for q in Q0..8 {
            // SAFETY: the caller's contract.
            acc[q] = arch.vfma(
                xv,
                unsafe { arch.load_ptr(pa.add(j * lda + r + 4 * q)) },
                acc[q],
            );
        }
    }
}

/// $y = A x$ for a column-major `m×n` matrix whose column $j$ is zero above row `first[j]`,
/// with the column schedule of [`col_schedule`] built from those first non-zero rows: in each
/// block of 32 rows the columns go in groups of the same first chunk, each group a loop
/// without a per-column branch; the rows past the last whole block are dense. The skipped products are exact zeros. Allocation: none.
#[inline(always)]
pub(crate) fn gemv_col_sched<A: Arch>(
    arch: A,
    a: &[f64],
    sched: &[u32],
    ptr: &[usize],
    x: &[f64],
    y: &mut [f64],
) {
    let (m, n) = (y.len(), x.len());
    let a = &a[..m * n];
    let blocks = m / 32;
    let ptr = &ptr[..9 * blocks];
    let pa = a.as_ptr();
    for b in 0..blocks {
        let r = 32 * b;
        let p = &ptr[9 * b..9 * b + 9];
        let cols = |q: usize| &sched[p[q]..p[q + 1]];
        let mut acc = [arch.zero(); 8];
        // SAFETY: the schedule holds column indices < n (col_schedule over `first[..n]`), and
        // r + 32 <= m: the rows r..r+32 of every column lie inside a (m·n entries).
        unsafe {
            sched_cols::<A, 0>(arch, &mut acc, pa, m, r, cols(0), x);
            sched_cols::<A, 1>(arch, &mut acc, pa, m, r, cols(1), x);
            sched_cols::<A, 2>(arch, &mut acc, pa, m, r, cols(2), x);
            sched_cols::<A, 3>(arch, &mut acc, pa, m, r, cols(3), x);
            sched_cols::<A, 4>(arch, &mut acc, pa, m, r, cols(4), x);
            sched_cols::<A, 5>(arch, &mut acc, pa, m, r, cols(5), x);
            sched_cols::<A, 6>(arch, &mut acc, pa, m, r, cols(6), x);
            sched_cols::<A, 7>(arch, &mut acc, pa, m, r, cols(7), x);
        }
        for (q, acc) in acc.iter().enumerate() {
            // SAFETY: r + 4q + 4 <= m = y.len().
            unsafe { arch.store_ptr(*acc, y.as_mut_ptr().add(r + 4 * q)) };
        }
    }
    let r = 32 * blocks;
    if r < m {
        if n == 0 {
            y[r..].fill(0.0);
        } else {
            gemv_ld(arch, &a[r..], m, x, &mut y[r..]);
        }
    }
}

/// $y = T x$ for a triangular `n×n` matrix `a` stored column-major with leading dimension `lda`
/// ≥ n, **with exact zeros on the other side of the diagonal** (lower: above it; upper: below).
/// Rows in blocks of 32 skip the columns and the four-row chunks that are zero, about half of
/// the work and of the matrix read; the remaining rows use [`gemv_ld`] (the zeros make it
/// exact). Allocation: none.
#[inline(always)]
pub(crate) fn trmv<A: Arch>(arch: A, a: &[f64], lda: usize, lower: bool, x: &[f64], y: &mut [f64]) {
    let n = y.len();
    let x = &x[..n];
    assert!(lda >= n && a.len() >= lda * n);
    let pa = a.as_ptr();
    let mut r = 0;
    while r + 32 <= n {
        let mut acc = [arch.zero(); 8];
        // SAFETY: r + 32 <= n <= lda and every column index is < n, so each access
        // a[j·lda + r + 4q .. +4] lies inside a (len ≥ lda·n).
        unsafe {
            if lower {
                // columns left of the block: full; inside: chunk q from column group q on
                block_cols::<A, 0, 8>(arch, &mut acc, pa, lda, r, 0..r, x);
                block_cols::<A, 0, 8>(arch, &mut acc, pa, lda, r, r..r + 4, x);
                block_cols::<A, 1, 8>(arch, &mut acc, pa, lda, r, r + 4..r + 8, x);
                block_cols::<A, 2, 8>(arch, &mut acc, pa, lda, r, r + 8..r + 12, x);
                block_cols::<A, 3, 8>(arch, &mut acc, pa, lda, r, r + 12..r + 16, x);
                block_cols::<A, 4, 8>(arch, &mut acc, pa, lda, r, r + 16..r + 20, x);
                block_cols::<A, 5, 8>(arch, &mut acc, pa, lda, r, r + 20..r + 24, x);
                block_cols::<A, 6, 8>(arch, &mut acc, pa, lda, r, r + 24..r + 28, x);
                block_cols::<A, 7, 8>(arch, &mut acc, pa, lda, r, r + 28..r + 32, x);
            } else {
                // inside the block: chunk q up to column group q; columns right of it: full
                block_cols::<A, 0, 1>(arch, &mut acc, pa, lda, r, r..r + 4, x);
                block_cols::<A, 0, 2>(arch, &mut acc, pa, lda, r, r + 4..r + 8, x);
                block_cols::<A, 0, 3>(arch, &mut acc, pa, lda, r, r + 8..r + 12, x);
                block_cols::<A, 0, 4>(arch, &mut acc, pa, lda, r, r + 12..r + 16, x);
                block_cols::<A, 0, 5>(arch, &mut acc, pa, lda, r, r + 16..r + 20, x);
                block_cols::<A, 0, 6>(arch, &mut acc, pa, lda, r, r + 20..r + 24, x);
                block_cols::<A, 0, 7>(arch, &mut acc, pa, lda, r, r + 24..r + 28, x);
                block_cols::<A, 0, 8>(arch, &mut acc, pa, lda, r, r + 28..r + 32, x);
                block_cols::<A, 0, 8>(arch, &mut acc, pa, lda, r, r + 32..n, x);
            }
            for (q, acc) in acc.iter().enumerate() {
                arch.store_ptr(*acc, y.as_mut_ptr().add(r + 4 * q));
            }
        }
        r += 32;
    }
    if r < n {
        // the remaining rows, dense (the zeros of the other triangle make it exact)
        gemv_ld(arch, &a[r..], lda, x, &mut y[r..]);
    }
}

#[inline(always)]
pub(crate) fn scale(a: f64, x: &mut [f64]) {
    for v in x {
        *v *= a;
    }
}

/// $\|x\|_\infty$ (0 for an empty slice; NaN if an entry is NaN).
/// [`norm_inf`] four lanes at a time; a NaN or an overflowing sum of the entries sends it to
/// the scalar form, so that the result is the same. Allocation: none.
#[inline(always)]
pub(crate) fn norm_inf_v<A: Arch>(arch: A, x: &[f64]) -> f64 {
    let n = x.len();
    let px = x.as_ptr();
    let (mut m, mut s) = (arch.zero(), arch.zero());
    let mut o = 0;
    while o + 4 <= n {
        // SAFETY: o + 4 <= n.
        let v = unsafe { arch.load_ptr(px.add(o)) };
        m = arch.vmax_abs(m, v);
        s = arch.vadd(s, v);
        o += 4;
    }
    let mut r = arch.hmax(m);
    let mut sum = arch.hsum(s);
    for &v in &x[o..] {
        let a = v.abs();
        r = if a > r { a } else { r };
        sum += v;
    }
    if sum.is_finite() {
        r
    } else {
        norm_inf(x)
    }
}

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

    #[test]
    fn trmv_matches_the_dense_product() {
        for n in [0usize, 1, 5, 31, 32, 33, 40, 64, 70] {
            let lda = n.div_ceil(4) * 4 + 4;
            for lower in [true, false] {
                let mut a = vec![0.0; lda * n];
                for j in 0..n {
                    for i in 0..n {
                        if (lower && i >= j) || (!lower && i <= j) {
                            a[j * lda + i] = ((i * 7 + j * 3) as f64 * 0.37).sin();
                        }
                    }
                }
                let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.91).cos()).collect();
                let mut y = vec![f64::NAN; n];
                trmv(Portable, &a, lda, lower, &x, &mut y);
                for i in 0..n {
                    let naive: f64 = (0..n).map(|j| a[j * lda + i] * x[j]).sum();
                    assert!((y[i] - naive).abs() <= 1e-13, "n={n} lower={lower} i={i}");
                }
            }
        }
    }

    #[test]
    fn gemv_col_sched_matches_gemv_col() {
        for m in [0usize, 3, 32, 36, 64, 70, 96] {
            for n in [0usize, 1, 7, 32] {
                let mut a: Vec<f64> = (0..m * n).map(|i| (i as f64 * 0.37).sin()).collect();
                let mut first = vec![m; n];
                for j in 0..n {
                    let f = (j * 5) % (m + 1);
                    a[j * m..j * m + f].fill(0.0);
                    first[j] = a[j * m..(j + 1) * m]
                        .iter()
                        .position(|&v| v != 0.0)
                        .unwrap_or(m);
                }
                let (mut sched, mut ptr) = (vec![0u32; (m / 32) * n], vec![0; (m / 32) * 9]);
                col_schedule(&first, m, &mut sched, &mut ptr);
                let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.91).cos()).collect();
                let (mut y, mut z) = (vec![f64::NAN; m], vec![f64::NAN; m]);
                gemv_col_sched(Portable, &a, &sched, &ptr, &x, &mut y);
                gemv_col(Portable, &a, &x, &mut z);
                for i in 0..m {
                    assert!((y[i] - z[i]).abs() <= 1e-13, "m={m} n={n} i={i}");
                }
            }
        }
    }

    #[test]
    fn gemv_col_matches_naive_for_all_shapes() {
        for m in [0usize, 1, 3, 4, 5, 31, 32, 33, 36, 64, 70] {
            for n in [0usize, 1, 2, 3, 7, 32] {
                let a: Vec<f64> = (0..m * n).map(|i| (i as f64 * 0.37).sin()).collect();
                let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.91).cos()).collect();
                let mut y = vec![f64::NAN; m];
                gemv_col(Portable, &a, &x, &mut y);
                for i in 0..m {
                    let naive: f64 = (0..n).map(|j| a[j * m + i] * x[j]).sum();
                    assert!((y[i] - naive).abs() <= 1e-13, "m={m} n={n} i={i}");
                }
            }
        }
    }
}
