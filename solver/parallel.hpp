// The only place the solver talks to TBB (with the cell grid's chunked sort). Every loop
// is a gather (each index writes its own slot) or, for the pair-once neighbour loop, runs
// over blocks coloured so that concurrent tasks write disjoint particles
// (CellGrid::for_each_block_coloured); every reduction is tbb::parallel_deterministic_reduce
// over a fixed grain. No atomics anywhere, and results do not depend on the thread count.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "types.hpp"

#include <cstddef>

namespace sedisph {

/// Grain of the parallel loops and reductions. Fixed, so that the reduction tree (and
/// hence a floating-point sum) is the same for 1 or N threads.
inline constexpr std::size_t parallel_grain = 512;

/// f(i) for i in [0, n), in parallel.
template <class F> void parallel_for_each(std::size_t n, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, parallel_grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                              f(i);
                      });
}

/// f(i) for i in [b, e), compiled once per instruction set (SEDISPH_ISA_CLONES).
template <class F> SEDISPH_ISA_CLONES void for_each_in_range(std::size_t b, std::size_t e, F& f) {
    for (std::size_t i = b; i != e; ++i)
        f(i);
}

/// parallel_for_each for the neighbour loops: the same partition, with the loop body
/// (which must be always_inline) compiled for each instruction set.
template <class F>
void parallel_for_each_hot(std::size_t n, F&& f, std::size_t grain = parallel_grain) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for_each_in_range(r.begin(), r.end(), f);
                      });
}

/// The instruction set the neighbour loops run with on this CPU (summary.json).
inline const char* loop_instruction_set() {
#if defined(SEDISPH_HAVE_ISA_CLONES)
    // The same tests, in the same order, as the clones' resolver.
    if (__builtin_cpu_supports("x86-64-v4"))
        return "x86-64-v4";
    if (__builtin_cpu_supports("x86-64-v3"))
        return "x86-64-v3";
    return "x86-64";
#elif defined(SEDISPH_NATIVE)
    return "native (-march=native)";
#else
    return "default";
#endif
}

/// Deterministic reduction: combine(init, map(i)) over [0, n). `combine` must be
/// associative; the tree shape depends only on n and the fixed grain.
template <class T, class Map, class Combine>
T parallel_reduce_det(std::size_t n, T init, Map&& map, Combine&& combine) {
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, n, parallel_grain), init,
        [&](const tbb::blocked_range<std::size_t>& r, T acc) {
            for (std::size_t i = r.begin(); i != r.end(); ++i)
                acc = combine(acc, map(i));
            return acc;
        },
        combine);
}

} // namespace sedisph
