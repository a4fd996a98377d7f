//! A counting global allocator for the allocation-freedom tests.
//!
//! Install it in a test binary with
//!
//! ```ignore
//! #[global_allocator]
//! static ALLOCATOR: hylo_testkit::CountingAllocator = hylo_testkit::CountingAllocator;
//! ```
//!
//! and wrap the code under test in [`allocations_during`]. It counts the calls to `alloc`,
//! `alloc_zeroed` and `realloc` made **on the calling thread**: the other tests of the binary,
//! which the harness runs on other threads at the same time, do not change the count. Fresh
//! blocks from `alloc` are filled with `0x7F` (as faer's tests do), so that a buffer read before
//! it is written shows up as garbage rather than as a lucky zero.
//!
//! Keep printing out of the counted closure: the test harness captures a test's output in a
//! buffer that grows on the test's own thread.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    /// Allocations made on this thread so far (`const`: reading it never allocates).
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_one() {
    // `try_with`: the counter may already be gone while the thread is torn down.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

/// The system allocator, counting each thread's allocations and filling fresh memory with `0x7F`.
#[derive(Clone, Copy, Debug, Default)]
pub struct CountingAllocator;

// SAFETY: forwards every call to the system allocator; it only counts and fills the fresh block
// (of the size the caller asked for) before handing it out.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_one();
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            unsafe { std::ptr::write_bytes(p, 0x7F, layout.size()) };
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count_one();
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_one();
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Allocations made on the calling thread since it started.
pub fn thread_allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Runs `f` and returns its result with the number of heap allocations it made on this thread.
///
/// # Panics
/// If [`CountingAllocator`] is not the binary's global allocator: a count of zero would then
/// mean nothing.
pub fn allocations_during<R>(f: impl FnOnce() -> R) -> (R, usize) {
    assert_counting();
    let before = thread_allocations();
    let r = f();
    (r, thread_allocations() - before)
}

/// Panics unless [`CountingAllocator`] counts this thread's allocations.
pub fn assert_counting() {
    let before = thread_allocations();
    drop(std::hint::black_box(Box::new(0u64)));
    assert!(
        thread_allocations() > before,
        "hylo_testkit::CountingAllocator is not this binary's #[global_allocator]"
    );
}
