//! A counting allocator: the bytes each thread holds and its peak since the last reset, so that
//! the fuzzer can check that one input never needs more than a bounded amount of memory. A
//! thread that asks for more than [`HARD_LIMIT`] gets no memory (the process then aborts, and the
//! input being run is left in the fuzzer's `current` file).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Largest amount of memory one thread may hold.
pub const HARD_LIMIT: usize = 4 << 30;

thread_local! {
    static HELD: Cell<usize> = const { Cell::new(0) };
    static PEAK: Cell<usize> = const { Cell::new(0) };
}

/// The system allocator, counting.
pub struct Counting;

fn add(bytes: usize) -> bool {
    HELD.try_with(|h| {
        let now = h.get().saturating_add(bytes);
        if now > HARD_LIMIT {
            return false;
        }
        h.set(now);
        PEAK.try_with(|p| p.set(p.get().max(now))).ok();
        true
    })
    .unwrap_or(true)
}

fn sub(bytes: usize) {
    HELD.try_with(|h| h.set(h.get().saturating_sub(bytes))).ok();
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !add(layout.size()) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        sub(layout.size());
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > layout.size() && !add(new_size - layout.size()) {
            return std::ptr::null_mut();
        }
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if new_size < layout.size() {
            sub(layout.size() - new_size);
        }
        p
    }
}

/// Starts measuring this thread's peak from what it holds now.
pub fn reset_peak() {
    let held = HELD.with(Cell::get);
    PEAK.with(|p| p.set(held));
}

/// This thread's peak since [`reset_peak`], above what it held then.
pub fn peak_above(base: usize) -> usize {
    PEAK.with(Cell::get).saturating_sub(base)
}

/// What this thread holds now.
pub fn held() -> usize {
    HELD.with(Cell::get)
}
