//! [`AVec`]: a fixed-length `f64` buffer whose first element is on a 64-byte boundary.
//!
//! The kernels load four (or eight) consecutive entries at a time. With the 16-byte alignment of
//! an ordinary `Vec<f64>`, such a load can straddle two cache lines, or two pages, and a load
//! that straddles what an earlier store wrote cannot take the stored data directly: the hot
//! store-then-load chains of the solves (a triangular substitution rewrites the vector it
//! reads) then run several times slower, and *which* buffers are hit depends on where the
//! allocator happened to put them (measured: the warm MPC tick went from 1.19 to 1.36 µs when
//! one scratch vector landed across a page boundary). Buffers built on 64-byte lines make
//! every four-entry chunk at an index that is a multiple of four lie inside one cache line.
use std::ops::{Deref, DerefMut};

/// One cache line of `f64`s (the allocation unit of [`AVec`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(64))]
struct Line([f64; 8]);

/// A heap buffer of `len` `f64`s starting on a 64-byte boundary; derefs to `[f64]`. Cloning
/// keeps the alignment (the lines are the elements of the `Vec`). Allocates only in
/// [`AVec::filled`] and [`Clone::clone`].
#[derive(Clone, Default, PartialEq)]
pub(crate) struct AVec {
    lines: Vec<Line>,
    len: usize,
}

impl AVec {
    /// `len` copies of `v`.
    pub(crate) fn filled(v: f64, len: usize) -> Self {
        Self {
            lines: vec![Line([v; 8]); len.div_ceil(8)],
            len,
        }
    }

    /// A copy of `s`.
    pub(crate) fn from_slice(s: &[f64]) -> Self {
        let mut a = Self::filled(0.0, s.len());
        a.copy_from_slice(s);
        a
    }
}

impl Deref for AVec {
    type Target = [f64];
    #[inline(always)]
    fn deref(&self) -> &[f64] {
        // SAFETY: `lines` holds `8 · lines.len() >= len` initialised, contiguous f64s
        // (`Line` is `repr(C)` over `[f64; 8]`, size 64, no padding).
        unsafe { std::slice::from_raw_parts(self.lines.as_ptr() as *const f64, self.len) }
    }
}

impl DerefMut for AVec {
    #[inline(always)]
    fn deref_mut(&mut self) -> &mut [f64] {
        // SAFETY: as in `deref`, and `&mut self` makes the borrow unique.
        unsafe { std::slice::from_raw_parts_mut(self.lines.as_mut_ptr() as *mut f64, self.len) }
    }
}

impl std::fmt::Debug for AVec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl<'a> IntoIterator for &'a AVec {
    type Item = &'a f64;
    type IntoIter = std::slice::Iter<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<'a> IntoIterator for &'a mut AVec {
    type Item = &'a mut f64;
    type IntoIter = std::slice::IterMut<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter_mut()
    }
}

#[cfg(test)]
mod tests {
    use super::AVec;

    #[test]
    fn aligned_and_sized() {
        for len in [0usize, 1, 7, 8, 9, 47, 64] {
            let mut a = AVec::filled(1.5, len);
            assert_eq!(a.len(), len);
            assert!(a.iter().all(|&v| v == 1.5));
            assert_eq!(a.as_ptr() as usize % 64, 0);
            a.fill(2.0);
            let b = a.clone();
            assert_eq!(b.as_ptr() as usize % 64, 0);
            assert_eq!(&b[..], &a[..]);
        }
    }
}
