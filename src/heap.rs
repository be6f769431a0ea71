//! The browser build's heap: every allocation counted, for the soak test's leak check, and a
//! reserve taken at start, so that how far the wasm memory grows does not hang on a run's timing.
//!
//! The wasm memory only ever grows, and the allocator grows it whenever no free block fits. A
//! kiosk left running settled at 13 MiB in some runs and at 21-22 MiB in others, in one step,
//! sometimes minutes in, while the app held 5-7 MB: a high-water mark whose moment depends on the
//! run. One such moment is known: egui's glyph atlas doubles its height when new glyphs fill it
//! (2 to 4 MiB here), and for a frame the app then held a copy of the new image beside it (a soak
//! sample caught it). With the reserve the allocator has room from the start, and the soak can
//! ask the memory not to grow at all once warm.

use std::alloc::System;

use cap::Cap;

#[global_allocator]
static ALLOCATOR: Cap<System> = Cap::new(System, usize::MAX);

/// What the reserve hands the allocator, taken before the app allocates anything: above the
/// 22 MiB high-water mark of the runs that grew, with room to spare. The app itself holds 5-7 MB
/// (`live_bytes` in a kiosk soak).
const RESERVE_BYTES: usize = 32 << 20;

/// The bytes allocated and not yet freed.
pub fn live_bytes() -> usize {
    ALLOCATOR.allocated()
}

/// Grows the wasm memory by the reserve once and hands it straight back to the allocator, which
/// keeps it as free space (a wasm memory cannot shrink).
pub fn reserve() {
    // black_box: an allocation nothing reads could otherwise be optimised away with its free.
    let block = Vec::<u8>::with_capacity(RESERVE_BYTES);
    drop(std::hint::black_box(block));
}
