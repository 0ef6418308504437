//! The test binary's global allocator: it counts, for each thread, the
//! bytes live now and the most live at once since the last reset, so that
//! a test measures the peak of its own work while the other tests of the
//! binary allocate on their threads beside it (the fuzz crate's
//! `tests/fuzz/src/alloc.rs` counts the whole process, which is one input
//! at a time there).
//!
//! A thread's count is what it allocated less what it freed, whoever
//! allocated it, so it may go below zero; a peak is read as a difference.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts every thread's allocations on its own; see the module docs.
pub struct PerThread;

thread_local! {
    // Const-initialised and without a destructor: reading them never
    // allocates, which an allocator may not.
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

impl PerThread {
    /// This thread's bytes allocated less those it freed.
    pub fn live() -> isize {
        LIVE.with(Cell::get)
    }

    /// The most [`PerThread::live`] was since [`PerThread::reset_peak`].
    pub fn peak() -> isize {
        PEAK.with(Cell::get)
    }

    /// Starts measuring this thread's peak afresh from what is live now.
    pub fn reset_peak() {
        PEAK.with(|peak| peak.set(Self::live()));
    }

    fn grew(size: usize) {
        // `try_with`: a thread's last frees may come after its slots are
        // gone; they are not counted.
        let _ = LIVE.try_with(|live| {
            let now = live.get() + size as isize;
            live.set(now);
            let _ = PEAK.try_with(|peak| peak.set(peak.get().max(now)));
        });
    }

    fn shrank(size: usize) {
        let _ = LIVE.try_with(|live| live.set(live.get() - size as isize));
    }
}

// SAFETY: every call is passed on to the system allocator unchanged; the
// counters only watch, and touching them allocates nothing.
unsafe impl GlobalAlloc for PerThread {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        Self::grew(layout.size());
        // SAFETY: the caller's layout, passed on.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        Self::grew(layout.size());
        // SAFETY: the caller's layout, passed on.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        Self::shrank(layout.size());
        // SAFETY: `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // Counted as the new block before the old one is freed, as realloc
        // may have to hold both.
        Self::grew(new_size);
        // SAFETY: the caller's pointer and layout, passed on.
        let moved = unsafe { System.realloc(ptr, layout, new_size) };
        Self::shrank(layout.size());
        moved
    }
}
