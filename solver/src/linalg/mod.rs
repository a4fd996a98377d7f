//! In-place dense kernels (column-major storage, no allocation).
//!
//! Every kernel is generic over an [`Arch`], a zero-sized token that says how a fused
//! multiply-add is evaluated, and is `#[inline(always)]`: the solver calls them from one
//! entry point per instruction set (see [`Isa`]), so that the whole solve is compiled with the
//! vector extensions the CPU has (AVX2+FMA on x86-64, NEON+FMA on aarch64) while the crate
//! itself is built for the baseline target. Loops are written with independent accumulators so
//! that the compiler vectorises them without re-associating floating-point sums.
#![allow(non_snake_case)]

pub(crate) mod cholesky;
pub use cholesky::{padded_ld, NotPositiveDefinite};
pub(crate) mod triangular;
pub(crate) mod vecops;

/// How `a * b + c` is evaluated inside the kernels.
pub(crate) trait Arch: Copy {
    /// `a * b + c`.
    fn fma(self, a: f64, b: f64, c: f64) -> f64;
}

/// Two roundings, `a * b + c`: the portable path (x86-64 without FMA).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Portable;

impl Arch for Portable {
    #[inline(always)]
    fn fma(self, a: f64, b: f64, c: f64) -> f64 {
        a * b + c
    }
}

/// One rounding, `f64::mul_add`: only constructed where the CPU has a fused multiply-add
/// instruction and the calling function is compiled for it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fused;

impl Arch for Fused {
    #[inline(always)]
    fn fma(self, a: f64, b: f64, c: f64) -> f64 {
        a.mul_add(b, c)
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
macro_rules! dispatch {
    ($isa:expr, ($($arg:ident : $ty:ty),* $(,)?) -> $ret:ty, |$arch:ident| $body:block) => {{
        #[inline(always)]
        fn body<A: $crate::linalg::Arch>($arch: A, $($arg: $ty),*) -> $ret $body
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2,fma")]
        fn avx2($($arg: $ty),*) -> $ret {
            body($crate::linalg::Fused, $($arg),*)
        }
        match $isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `Isa::Avx2Fma` is only constructed by `Isa::detect` after the CPU reported
            // both AVX2 and FMA.
            $crate::linalg::Isa::Avx2Fma => unsafe { avx2($($arg),*) },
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
