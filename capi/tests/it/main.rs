//! hylo-capi's integration tests, one binary with a module per behaviour: the C example against
//! the Rust controller (`c_example`), refused calls and their messages (`errors`), the committed
//! header against cbindgen's output (`header`, x86 only) and the allocation-free tick
//! (`no_alloc`). Fixture: `common` (a Rust handle on the C API). The binary's global allocator
//! counts each test thread's allocations.

#[global_allocator]
static ALLOCATOR: hylo_testkit::CountingAllocator = hylo_testkit::CountingAllocator;

mod common;

mod c_example;
mod errors;
mod header;
mod no_alloc;
