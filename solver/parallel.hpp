// The only place the solver talks to TBB. Every loop is a gather (each index writes its
// own slot), and every reduction is tbb::parallel_deterministic_reduce over a fixed
// grain, so results do not depend on the number of threads.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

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
