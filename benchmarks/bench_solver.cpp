// Timings of the solver's hot paths on a still water box, at 10k, 100k and 1M fluid
// particles (docs/performance.md):
//   CellGridBuild  the counting-sort cell grid over all particle positions
//   Rates          Simulation::compute_rates(): one grid build + one neighbour loop
//                  (the force evaluation; a step does two)
//   Step           Simulation::step(): sort/reorder, two force evaluations, integration
// Rates and Step take a second argument: 1 = the pair-once loop (the solver's own for
// Newtonian scenes), 0 = the gather loop (each pair evaluated twice), for comparison.
// Counters: time_per_particle (wall time per particle per iteration, printed with an SI
// prefix: 150n = 150 ns) and items_per_second (particles/s).
// Threads: --threads=N (default: all cores), parsed before Google Benchmark's flags.
//
// The scene is the dam-break physics (Wendland C2, h = 1.5 dx, artificial viscosity,
// Fourtakas diffusion, dynamic walls, gravity) on a box of water twice as wide as deep,
// hydrostatic at rest, so the particles stay where they are and the timing is steady.
#include "io/allocator.hpp"
#include "solver/parallel.hpp"
#include "solver/simulation.hpp"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace sedisph;

namespace {

SceneSpec water_box(long fluid_particles) {
    const real dx = 0.01;
    // width = 2 depth, fluid = width depth / dx^2
    const real depth = dx * std::round(std::sqrt(static_cast<real>(fluid_particles) / 2));
    const real width = 2 * depth;
    SceneSpec s;
    s.name = "bench_water_box";
    s.domain_min = {-0.1 * width - 0.1, -0.1 * depth - 0.1};
    s.domain_max = {1.1 * width + 0.1, 1.5 * depth + 0.1};
    s.dx = dx;
    s.h_over_dx = 1.5;
    s.kernel = KernelKind::wendland_c2;
    s.end_time = 1e9;
    s.output_interval = 1e9;
    s.alpha = 0.02;
    s.phases.push_back({"water", 1000, 10 * std::sqrt(9.81 * depth), 1e-6, 7});
    FluidRegion r;
    r.polygon = {{0, 0}, {width, 0}, {width, depth}, {0, depth}};
    r.phase = "water";
    r.label = "fluid[0]";
    s.fluids.push_back(r);
    WallSpec w;
    w.points = {{0, 1.2 * depth}, {0, 0}, {width, 0}, {width, 1.2 * depth}};
    w.label = "wall[0]";
    s.walls.push_back(w);
    return s;
}

/// One simulation per size and pair loop, built once (the 1M-particle build takes
/// seconds). pair_once = 0: the gather loop (each pair evaluated twice), 1: pair-once.
Simulation& sim_of(long n, long pair_once = 1) {
    static std::map<std::pair<long, long>, std::unique_ptr<Simulation>> cache;
    auto& p = cache[{n, pair_once}];
    if (!p) {
        SceneSpec spec = water_box(n);
        spec.pair_once = pair_once != 0;
        p = std::make_unique<Simulation>(spec);
        p->step(1e9); // sorts the particles by cell, as every later step finds them
    }
    return *p;
}

void counters(benchmark::State& state, std::size_t n, const Simulation& sim) {
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(n));
    state.counters["particles"] = static_cast<double>(n);
    // Seconds per particle per iteration; Google Benchmark prints it with an SI prefix
    // ("150n" = 150 ns per particle).
    state.counters["time_per_particle"] =
        benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
    state.counters["mean_neighbours"] = sim.mean_neighbours();
}

void BM_CellGridBuild(benchmark::State& state) {
    Simulation& sim = sim_of(state.range(0));
    const Particles& P = sim.particles();
    CellGrid grid(sim.scene().domain_min, sim.scene().domain_max, 2 * sim.scene().h());
    for (auto _ : state) {
        grid.build(P.x, P.y);
        benchmark::DoNotOptimize(grid.sorted().data());
    }
    counters(state, P.size(), sim);
}

/// The neighbour search alone, as the rates loop does it, with a trivial body: what the
/// force loop pays before any physics. Arguments: N, and the grid's reach (cells of side
/// >= 2h / reach searched as (2 reach + 1)^2 cells: 2 is the solver's, 1 the 3 x 3 cells
/// of side 2h). Counters: candidates (distance tests) and neighbours per particle.
void BM_NeighbourSearch(benchmark::State& state) {
    Simulation& sim = sim_of(state.range(0));
    const int reach = static_cast<int>(state.range(1));
    const Particles& P = sim.particles();
    const real support = 2 * sim.scene().h();
    CellGrid grid(sim.scene().domain_min, sim.scene().domain_max, support, reach);
    grid.build(P.x, P.y);
    const std::size_t n = P.size();
    std::vector<std::uint32_t> count(n);
    for (auto _ : state) {
        parallel_for_each(n, [&](std::size_t i) {
            std::uint32_t c = 0;
            grid.for_each_neighbor(i, P.x, P.y, support,
                                   [&](std::size_t, real, real, real) { ++c; });
            count[i] = c;
        });
        benchmark::DoNotOptimize(count.data());
    }
    double nb = 0;
    for (auto c : count)
        nb += c;
    counters(state, n, sim);
    state.counters["neighbours_found"] = nb / static_cast<double>(n);
    // Candidates: the particles in the (2 reach + 1)^2 cells around each particle.
    const double cell = std::max(
        (sim.scene().domain_max.x - sim.scene().domain_min.x) / static_cast<double>(grid.ncx()),
        (sim.scene().domain_max.y - sim.scene().domain_min.y) / static_cast<double>(grid.ncy()));
    const double side = 2 * reach + 1;
    state.counters["candidates_interior"] =
        side * side * cell * cell / (sim.scene().dx * sim.scene().dx);
}

void BM_Rates(benchmark::State& state) {
    Simulation& sim = sim_of(state.range(0), state.range(1));
    for (auto _ : state) {
        const Rates& r = sim.compute_rates();
        benchmark::DoNotOptimize(r.ax.data());
    }
    counters(state, sim.particles().size(), sim);
}

void BM_Step(benchmark::State& state) {
    Simulation& sim = sim_of(state.range(0), state.range(1));
    for (auto _ : state)
        sim.step(1e9);
    counters(state, sim.particles().size(), sim);
    state.counters["dt"] = sim.last_dt();
}

} // namespace

BENCHMARK(BM_CellGridBuild)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_NeighbourSearch)
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Rates)
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Step)
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

int main(int argc, char** argv) {
    io::configure_allocator(); // as sedisph does
    int threads = static_cast<int>(tbb::info::default_concurrency());
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--threads=", 10) == 0)
            threads = std::atoi(argv[i] + 10);
        else
            args.push_back(argv[i]);
    }
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(std::max(1, threads)));
    benchmark::AddCustomContext("tbb_threads", std::to_string(threads));
    int n = static_cast<int>(args.size());
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data()))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
