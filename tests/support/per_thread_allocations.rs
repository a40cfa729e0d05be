// A counting global allocator for the `no_alloc` test binaries (dynamics,
// fmi2-export, the controller), each of which `include!`s this file: every
// allocation and reallocation made by the calling thread is counted.
//
// Per thread: the test harness's own threads allocate while a test runs (seen:
// 4 allocations in 1 of ~10 runs on a loaded machine with a global counter),
// and those are not the code under test's. The counter is a const-initialised
// thread-local Cell without a destructor, so reading it from the allocator
// allocates nothing. Implementing `GlobalAlloc` needs `unsafe`; the libraries
// themselves forbid unsafe code.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // try_with: a thread being torn down may still free and allocate.
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

/// Allocations made by this thread so far.
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Asserts that the counter sees this thread's allocations (so that a count
/// of 0 means something).
fn assert_the_counter_counts() {
    let seen = allocations();
    drop(std::hint::black_box(vec![0u8; 64]));
    assert!(
        allocations() > seen,
        "the counter sees this thread's allocations"
    );
}

struct Counting;

// SAFETY: forwards every call unchanged to the system allocator; counting
// touches only the thread-local Cell above.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;
