//! In-place dense kernels (column-major storage, no allocation).
//!
//! Every kernel is generic over an [`Arch`], a zero-sized token that says how a fused
//! multiply-add is evaluated, and is `#[inline(always)]`: the solver calls them from one
//! entry point per instruction set (see [`Isa`]), so that the whole solve is compiled with the
//! vector extensions the CPU has (AVX2+FMA on x86-64, NEON+FMA on aarch64) while the crate
//! itself is built for the baseline target. Loops are written with independent accumulators so
//! that the compiler vectorises them without re-associating floating-point sums.
#![allow(non_snake_case)]
// Numeric kernels index several arrays in lockstep; iterator chains would hide the formulas.
#![allow(clippy::needless_range_loop)]

pub(crate) mod aligned;
pub(crate) mod cholesky;
pub use cholesky::{padded_ld, NotPositiveDefinite};
pub(crate) mod triangular;
pub(crate) mod vecops;

/// How the kernels do arithmetic: a scalar fused multiply-add and a four-lane vector type
/// `V` with the few operations the kernels need.
pub(crate) trait Arch: Copy {
    /// Four `f64` lanes.
    type V: Copy;
    /// `a * b + c`.
    fn fma(self, a: f64, b: f64, c: f64) -> f64;
    /// All lanes zero.
    fn zero(self) -> Self::V;
    /// All lanes `a`.
    fn splat(self, a: f64) -> Self::V;
    /// Lanes `p[0..4]`.
    ///
    /// # Safety
    /// `p..p+4` must be valid for reads.
    unsafe fn load_ptr(self, p: *const f64) -> Self::V;
    /// Writes the lanes to `p[0..4]`.
    ///
    /// # Safety
    /// `p..p+4` must be valid for writes.
    unsafe fn store_ptr(self, v: Self::V, p: *mut f64);
    /// Lanes `s[0..s.len()]`, the rest zero (`s.len() < 4`).
    fn load_partial(self, s: &[f64]) -> Self::V;
    /// Writes the first `s.len()` lanes to `s` (`s.len() < 4`).
    fn store_partial(self, v: Self::V, s: &mut [f64]);
    /// `a * b + c` lane-wise.
    fn vfma(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// `a + b` lane-wise.
    fn vadd(self, a: Self::V, b: Self::V) -> Self::V;
    /// `a - b` lane-wise.
    fn vsub(self, a: Self::V, b: Self::V) -> Self::V;
    /// `max(acc, |v|)` lane-wise (for finite lanes).
    fn vmax_abs(self, acc: Self::V, v: Self::V) -> Self::V;
    /// Largest lane.
    fn hmax(self, v: Self::V) -> f64;
    /// The transpose of the 4×4 block whose rows are `r`.
    fn transpose4(self, r: [Self::V; 4]) -> [Self::V; 4];
    /// Sum of the lanes.
    fn hsum(self, v: Self::V) -> f64;
    /// Sums of the lanes of four vectors.
    fn hsum4(self, a: Self::V, b: Self::V, c: Self::V, d: Self::V) -> [f64; 4];
    /// `a * b` lane-wise.
    fn vmul(self, a: Self::V, b: Self::V) -> Self::V;
    /// `if a > b { a } else { b }` lane-wise (so a NaN in `a` yields `b`).
    fn vmax(self, a: Self::V, b: Self::V) -> Self::V;
    /// `|v|` lane-wise.
    fn vabs(self, v: Self::V) -> Self::V;
    /// `if a > b { x } else { y }` lane-wise.
    fn vsel_gt(self, a: Self::V, b: Self::V, x: Self::V, y: Self::V) -> Self::V;
    /// Bit `q` set iff `a[q] > b[q]`.
    fn mask_gt(self, a: Self::V, b: Self::V) -> u32;
}

macro_rules! array_lanes {
    () => {
        type V = [f64; 4];
        #[inline(always)]
        fn zero(self) -> [f64; 4] {
            [0.0; 4]
        }
        #[inline(always)]
        fn splat(self, a: f64) -> [f64; 4] {
            [a; 4]
        }
        #[inline(always)]
        unsafe fn load_ptr(self, p: *const f64) -> [f64; 4] {
            // SAFETY: the caller guarantees four readable elements.
            unsafe { [*p, *p.add(1), *p.add(2), *p.add(3)] }
        }
        #[inline(always)]
        unsafe fn store_ptr(self, v: [f64; 4], p: *mut f64) {
            // SAFETY: the caller guarantees four writable elements.
            unsafe {
                *p = v[0];
                *p.add(1) = v[1];
                *p.add(2) = v[2];
                *p.add(3) = v[3];
            }
        }
        #[inline(always)]
        fn load_partial(self, s: &[f64]) -> [f64; 4] {
            let mut v = [0.0; 4];
            for (d, x) in v.iter_mut().zip(s) {
                *d = *x;
            }
            v
        }
        #[inline(always)]
        fn store_partial(self, v: [f64; 4], s: &mut [f64]) {
            for (d, x) in s.iter_mut().zip(&v) {
                *d = *x;
            }
        }
        #[inline(always)]
        fn vfma(self, a: [f64; 4], b: [f64; 4], c: [f64; 4]) -> [f64; 4] {
            [
                self.fma(a[0], b[0], c[0]),
                self.fma(a[1], b[1], c[1]),
                self.fma(a[2], b[2], c[2]),
                self.fma(a[3], b[3], c[3]),
            ]
        }
        #[inline(always)]
        fn vadd(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
            [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
        }
        #[inline(always)]
        fn vsub(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
            [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
        }
        #[inline(always)]
        fn vmax_abs(self, acc: [f64; 4], v: [f64; 4]) -> [f64; 4] {
            let m = |a: f64, b: f64| if b.abs() > a { b.abs() } else { a };
            [
                m(acc[0], v[0]),
                m(acc[1], v[1]),
                m(acc[2], v[2]),
                m(acc[3], v[3]),
            ]
        }
        #[inline(always)]
        fn hmax(self, v: [f64; 4]) -> f64 {
            let m = |a: f64, b: f64| if b > a { b } else { a };
            m(m(v[0], v[1]), m(v[2], v[3]))
        }
        #[inline(always)]
        fn transpose4(self, r: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
            let mut t = [[0.0; 4]; 4];
            for i in 0..4 {
                for j in 0..4 {
                    t[i][j] = r[j][i];
                }
            }
            t
        }
        #[inline(always)]
        fn hsum(self, v: [f64; 4]) -> f64 {
            (v[0] + v[2]) + (v[1] + v[3])
        }
        #[inline(always)]
        fn hsum4(self, a: [f64; 4], b: [f64; 4], c: [f64; 4], d: [f64; 4]) -> [f64; 4] {
            [self.hsum(a), self.hsum(b), self.hsum(c), self.hsum(d)]
        }
        #[inline(always)]
        fn vmul(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
            [a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]]
        }
        #[inline(always)]
        fn vmax(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
            let m = |a: f64, b: f64| if a > b { a } else { b };
            [m(a[0], b[0]), m(a[1], b[1]), m(a[2], b[2]), m(a[3], b[3])]
        }
        #[inline(always)]
        fn vabs(self, v: [f64; 4]) -> [f64; 4] {
            [v[0].abs(), v[1].abs(), v[2].abs(), v[3].abs()]
        }
        #[inline(always)]
        fn vsel_gt(self, a: [f64; 4], b: [f64; 4], x: [f64; 4], y: [f64; 4]) -> [f64; 4] {
            let s = |q: usize| if a[q] > b[q] { x[q] } else { y[q] };
            [s(0), s(1), s(2), s(3)]
        }
        #[inline(always)]
        fn mask_gt(self, a: [f64; 4], b: [f64; 4]) -> u32 {
            (a[0] > b[0]) as u32
                | ((a[1] > b[1]) as u32) << 1
                | ((a[2] > b[2]) as u32) << 2
                | ((a[3] > b[3]) as u32) << 3
        }
    };
}

/// Two roundings, `a * b + c`, four-element arrays as vectors: the portable path (x86-64
/// without AVX2/FMA, and any other target).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Portable;

impl Arch for Portable {
    array_lanes!();
    #[inline(always)]
    fn fma(self, a: f64, b: f64, c: f64) -> f64 {
        a * b + c
    }
}

/// One rounding, `f64::mul_add`, four-element arrays as vectors (the compiler maps them to
/// NEON pairs): only constructed where the CPU has a fused multiply-add and the calling
/// function is compiled for it (aarch64).
#[derive(Clone, Copy, Debug)]
#[cfg_attr(not(target_arch = "aarch64"), allow(dead_code))]
pub(crate) struct Fused;

impl Arch for Fused {
    array_lanes!();
    #[inline(always)]
    fn fma(self, a: f64, b: f64, c: f64) -> f64 {
        a.mul_add(b, c)
    }
}

/// AVX2 + FMA with explicit 256-bit vectors. Only constructed by [`dispatch!`] after
/// [`Isa::detect`] saw both features, inside a function compiled for them (not in this crate's
/// unit tests, see [`dispatch!`]).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, Debug)]
#[cfg_attr(test, allow(dead_code))]
pub(crate) struct Avx2 {
    _private: (),
}

#[cfg(target_arch = "x86_64")]
impl Avx2 {
    /// # Safety
    /// The CPU must support AVX2 and FMA.
    #[inline(always)]
    #[cfg_attr(test, allow(dead_code))]
    pub(crate) unsafe fn new_unchecked() -> Self {
        Avx2 { _private: () }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2_impl {
    use super::{Arch, Avx2};
    use std::arch::x86_64::*;

    /// Lane mask selecting the first `len` (0..=3) lanes.
    #[inline(always)]
    fn mask(len: usize) -> __m256i {
        const MASKS: [[i64; 4]; 4] = [[0, 0, 0, 0], [-1, 0, 0, 0], [-1, -1, 0, 0], [-1, -1, -1, 0]];
        // SAFETY: an unaligned load of four i64 from a constant.
        unsafe { _mm256_loadu_si256(MASKS[len].as_ptr() as *const __m256i) }
    }

    // SAFETY (every method): an `Avx2` token exists only when the CPU has AVX2 and FMA; pointer
    // loads and stores rely on their callers' contracts, masked ones touch only the `s.len()`
    // (< 4) lanes the mask selects.
    impl Arch for Avx2 {
        type V = __m256d;
        #[inline(always)]
        fn fma(self, a: f64, b: f64, c: f64) -> f64 {
            a.mul_add(b, c)
        }
        #[inline(always)]
        fn zero(self) -> __m256d {
            unsafe { _mm256_setzero_pd() }
        }
        #[inline(always)]
        fn splat(self, a: f64) -> __m256d {
            unsafe { _mm256_set1_pd(a) }
        }
        #[inline(always)]
        unsafe fn load_ptr(self, p: *const f64) -> __m256d {
            // SAFETY: the caller guarantees four readable elements.
            unsafe { _mm256_loadu_pd(p) }
        }
        #[inline(always)]
        unsafe fn store_ptr(self, v: __m256d, p: *mut f64) {
            // SAFETY: the caller guarantees four writable elements.
            unsafe { _mm256_storeu_pd(p, v) }
        }
        #[inline(always)]
        fn load_partial(self, s: &[f64]) -> __m256d {
            let len = s.len().min(3);
            unsafe { _mm256_maskload_pd(s.as_ptr(), mask(len)) }
        }
        #[inline(always)]
        fn store_partial(self, v: __m256d, s: &mut [f64]) {
            let len = s.len().min(3);
            unsafe { _mm256_maskstore_pd(s.as_mut_ptr(), mask(len), v) }
        }
        #[inline(always)]
        fn vfma(self, a: __m256d, b: __m256d, c: __m256d) -> __m256d {
            unsafe { _mm256_fmadd_pd(a, b, c) }
        }
        #[inline(always)]
        fn vadd(self, a: __m256d, b: __m256d) -> __m256d {
            unsafe { _mm256_add_pd(a, b) }
        }
        #[inline(always)]
        fn vsub(self, a: __m256d, b: __m256d) -> __m256d {
            unsafe { _mm256_sub_pd(a, b) }
        }
        #[inline(always)]
        fn vmax_abs(self, acc: __m256d, v: __m256d) -> __m256d {
            unsafe { _mm256_max_pd(acc, _mm256_andnot_pd(_mm256_set1_pd(-0.0), v)) }
        }
        #[inline(always)]
        fn hmax(self, v: __m256d) -> f64 {
            unsafe {
                let m = _mm_max_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
                _mm_cvtsd_f64(_mm_max_sd(m, _mm_unpackhi_pd(m, m)))
            }
        }
        #[inline(always)]
        fn transpose4(self, r: [__m256d; 4]) -> [__m256d; 4] {
            unsafe {
                let t0 = _mm256_unpacklo_pd(r[0], r[1]);
                let t1 = _mm256_unpackhi_pd(r[0], r[1]);
                let t2 = _mm256_unpacklo_pd(r[2], r[3]);
                let t3 = _mm256_unpackhi_pd(r[2], r[3]);
                [
                    _mm256_permute2f128_pd(t0, t2, 0x20),
                    _mm256_permute2f128_pd(t1, t3, 0x20),
                    _mm256_permute2f128_pd(t0, t2, 0x31),
                    _mm256_permute2f128_pd(t1, t3, 0x31),
                ]
            }
        }
        #[inline(always)]
        fn hsum(self, v: __m256d) -> f64 {
            unsafe {
                let lo = _mm256_castpd256_pd128(v);
                let hi = _mm256_extractf128_pd(v, 1);
                let s = _mm_add_pd(lo, hi);
                _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)))
            }
        }
        #[inline(always)]
        fn hsum4(self, a: __m256d, b: __m256d, c: __m256d, d: __m256d) -> [f64; 4] {
            unsafe {
                // [a0+a1, b0+b1, a2+a3, b2+b3] and [c0+c1, d0+d1, c2+c3, d2+d3]
                let ab = _mm256_hadd_pd(a, b);
                let cd = _mm256_hadd_pd(c, d);
                let lo = _mm256_permute2f128_pd(ab, cd, 0x20);
                let hi = _mm256_permute2f128_pd(ab, cd, 0x31);
                let mut out = [0.0; 4];
                _mm256_storeu_pd(out.as_mut_ptr(), _mm256_add_pd(lo, hi));
                out
            }
        }
        #[inline(always)]
        fn vmul(self, a: __m256d, b: __m256d) -> __m256d {
            unsafe { _mm256_mul_pd(a, b) }
        }
        #[inline(always)]
        fn vmax(self, a: __m256d, b: __m256d) -> __m256d {
            // MAXPD returns the second operand unless the first is greater (also for NaN).
            unsafe { _mm256_max_pd(a, b) }
        }
        #[inline(always)]
        fn vabs(self, v: __m256d) -> __m256d {
            unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), v) }
        }
        #[inline(always)]
        fn vsel_gt(self, a: __m256d, b: __m256d, x: __m256d, y: __m256d) -> __m256d {
            unsafe { _mm256_blendv_pd(y, x, _mm256_cmp_pd::<_CMP_GT_OQ>(a, b)) }
        }
        #[inline(always)]
        fn mask_gt(self, a: __m256d, b: __m256d) -> u32 {
            unsafe { _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_GT_OQ>(a, b)) as u32 }
        }
    }
}

/// The instruction set the solver's kernels run with, detected once at set-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Isa {
    /// Baseline target features only, no fused multiply-add.
    Portable,
    /// x86-64 with AVX2 and FMA (the kernels are compiled for them and dispatched at run time).
    #[cfg(target_arch = "x86_64")]
    Avx2Fma,
    /// aarch64: NEON and FMA are part of the baseline.
    #[cfg(target_arch = "aarch64")]
    Neon,
}

impl Isa {
    /// The best instruction set this CPU supports.
    pub(crate) fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                return Isa::Avx2Fma;
            }
        }
        #[cfg(target_arch = "aarch64")]
        {
            return Isa::Neon;
        }
        #[allow(unreachable_code)]
        Isa::Portable
    }
}

/// Runs `$body` with `$arch` bound to the best [`Arch`] for `$isa`, inside a function compiled
/// for that instruction set. `$body` must only call `#[inline(always)]` kernels for the vector
/// instructions to reach them. The captured variables are passed as a tuple `$args`.
///
/// In this crate's own unit tests (`cfg(test)`) an x86-64 CPU with AVX2 runs the portable
/// kernels: those tests call the portable kernels by name anyway, and the detected kernels are
/// compared with the portable ones in `tests/it/kernels.rs`, against the crate as it ships. The
/// unit-test build then instantiates the whole solve once, not twice (it is the longest compile
/// of the workspace).
macro_rules! dispatch {
    ($isa:expr, ($($arg:ident : $ty:ty),* $(,)?) -> $ret:ty, |$arch:ident| $body:block) => {{
        #[inline(always)]
        fn body<A: $crate::linalg::Arch>($arch: A, $($arg: $ty),*) -> $ret $body
        #[cfg(all(target_arch = "x86_64", not(test)))]
        #[target_feature(enable = "avx2,fma")]
        fn avx2($($arg: $ty),*) -> $ret {
            // SAFETY: this function is compiled for, and only called on, CPUs with AVX2 and FMA.
            body(unsafe { $crate::linalg::Avx2::new_unchecked() }, $($arg),*)
        }
        match $isa {
            #[cfg(all(target_arch = "x86_64", not(test)))]
            // SAFETY: `Isa::Avx2Fma` is only constructed by `Isa::detect` after the CPU reported
            // both AVX2 and FMA.
            $crate::linalg::Isa::Avx2Fma => unsafe { avx2($($arg),*) },
            #[cfg(all(target_arch = "x86_64", test))]
            $crate::linalg::Isa::Avx2Fma => body($crate::linalg::Portable, $($arg),*),
            #[cfg(target_arch = "aarch64")]
            $crate::linalg::Isa::Neon => body($crate::linalg::Fused, $($arg),*),
            $crate::linalg::Isa::Portable => body($crate::linalg::Portable, $($arg),*),
        }
    }};
}
pub(crate) use dispatch;

/// Public entry to the in-place Cholesky kernel (used by the benchmark that compares it with
/// faer, and available to callers that need one): factorises the lower triangle of the
/// column-major `n×n` matrix `a` (leading dimension `ld`, see [`padded_ld`]) as $L L^\top$ in
/// place, writes $1/L_{jj}$ to `inv_diag`, and returns the smallest pivot $L_{jj}^2$. Rows
/// `n..ld` of each column must be zero.
///
/// # Errors
/// [`NotPositiveDefinite`] at the first pivot that is not positive (or NaN).
///
/// # Panics
/// If `a.len() < padded_ld(n) * n` or `inv_diag.len() < n`.
///
/// # Allocation
/// None.
pub fn cholesky_in_place(
    a: &mut [f64],
    n: usize,
    inv_diag: &mut [f64],
) -> Result<f64, NotPositiveDefinite> {
    assert!(
        a.len() >= padded_ld(n) * n && inv_diag.len() >= n,
        "cholesky_in_place: buffers too short"
    );
    let isa = Isa::detect();
    dispatch!(isa, (a: &mut [f64], n: usize, inv_diag: &mut [f64]) -> Result<f64, NotPositiveDefinite>, |arch| {
        cholesky::cholesky_in_place(arch, a, n, inv_diag, 0.0)
    })
}
