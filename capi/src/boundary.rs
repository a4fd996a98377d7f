//! The boundary's rules in one place: no unwind crosses it, and raw pointers become slices only
//! after their null and length checks.

use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::types::HyloError;

/// Runs `body`, turning a panic into [`HyloError::Panic`] (the panic does not unwind further).
///
/// `AssertUnwindSafe`: after a panic the caller marks the controller poisoned and never touches
/// its state again, so no broken invariant can be observed.
pub(crate) fn guarded(body: impl FnOnce() -> HyloError) -> HyloError {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(HyloError::Panic)
}

/// A slice of `len` numbers at `ptr`, or why not: [`HyloError::NullPointer`] when `ptr` is null
/// and `len` is not 0 (an empty array may be null).
///
/// # Safety
/// `ptr`, when not null, must be valid for `len` reads for the lifetime `'a`.
pub(crate) unsafe fn input<'a, T>(ptr: *const T, len: usize) -> Result<&'a [T], HyloError> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(HyloError::NullPointer);
    }
    // SAFETY: non-null, and valid for `len` reads by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// The mutable counterpart of [`input`].
///
/// # Safety
/// `ptr`, when not null, must be valid for `len` writes for `'a` and alias nothing else in use.
pub(crate) unsafe fn output<'a, T>(ptr: *mut T, len: usize) -> Result<&'a mut [T], HyloError> {
    if len == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(HyloError::NullPointer);
    }
    // SAFETY: non-null, valid and unaliased for `len` writes by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
}

/// A NUL-terminated UTF-8 string argument.
///
/// # Safety
/// `ptr`, when not null, must point to a NUL-terminated string valid for `'a`.
pub(crate) unsafe fn string<'a>(ptr: *const c_char) -> Result<&'a str, HyloError> {
    if ptr.is_null() {
        return Err(HyloError::NullPointer);
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(ptr) }
        .to_str()
        .map_err(|_| HyloError::InvalidUtf8)
}
