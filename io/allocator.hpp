// The process's allocator settings, shared by `sedisph` and `sedisph_bench` so that the
// benchmarks time the solver with the memory layout the program runs with (a setting
// that slowed every run by up to a third went unseen by them: docs/performance.md,
// "The allocator regression").
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sedisph::io {

inline void configure_allocator() {
#if defined(__GLIBC__)
    // Keep up to 256 MiB of freed heap instead of returning it to the kernel after every
    // frame: each frame's VTK arrays and zlib buffers are freed and allocated again, and
    // glibc's default (trim above 128 KiB) shrank the heap each time, a brk() whose TLB
    // shoot-down costs more than the frame itself on a small run. Martin & Moyce at a/20:
    // output 1.0-1.1 s -> 0.35 s of a 5.3-5.6 s run (docs/performance.md, "Output share").
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    // Setting the trim threshold also switches off glibc's dynamic mmap threshold, so
    // every block above 128 KiB (each particle array of a run of more than ~16,000
    // particles) would get its own mapping: page-aligned, every array at the same offset
    // in its page, so that the force loop's dozen same-index streams (x[j], y[j], ... and
    // the sums it writes to j) alias in the L1 sets and the 4 KiB store-to-load check
    // (the likely mechanism; measured: the time, not the cause).
    // The Lobovsky dam break (54,545 particles, 1 thread) ran 32 % slower so (and as slow
    // with glibc's static 128 KiB threshold alone, no trim setting), with the same
    // instructions and no more mmap calls per step. Blocks up to 32 MiB (glibc's ceiling
    // for this threshold: 4M particles of doubles) come from the kept heap instead.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

} // namespace sedisph::io
