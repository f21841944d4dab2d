// The cell grid against a brute-force N^2 neighbour search, and its thread independence.
#include "solver/cell_grid.hpp"

#include <catch2/catch.hpp>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sedisph;

namespace {
struct Cloud {
    std::vector<real> x, y;
};
Cloud random_cloud(std::size_t n, unsigned seed, Vec2 lo, Vec2 hi) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<real> ux(lo.x, hi.x), uy(lo.y, hi.y);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        c.x.push_back(ux(gen));
        c.y.push_back(uy(gen));
    }
    // A few outside the domain and one NaN: they must never be anyone's neighbour.
    c.x.push_back(hi.x + 0.01);
    c.y.push_back(0.5 * (lo.y + hi.y));
    c.x.push_back(lo.x - 1);
    c.y.push_back(lo.y - 1);
    c.x.push_back(std::numeric_limits<real>::quiet_NaN());
    c.y.push_back(0.3);
    return c;
}
} // namespace

TEST_CASE("cell grid finds exactly the brute-force neighbours", "[grid]") {
    const Vec2 lo{-0.1, 0.0}, hi{0.9, 0.5};
    const real radius = 0.037;
    const Cloud c = random_cloud(3000, 42, lo, hi);
    const int reach = GENERATE(1, 2, 3); // cells of side radius, radius/2, radius/3
    CAPTURE(reach);
    CellGrid grid(lo, hi, radius, reach);
    grid.build(c.x, c.y);
    CHECK(grid.inside() == 3000);
    CHECK(grid.outside().size() == 3);

    for (std::size_t i = 0; i < c.x.size(); ++i) {
        std::vector<std::size_t> fast, slow;
        grid.for_each_neighbor(i, c.x, c.y, radius, [&](std::size_t j, real dx, real dy, real r2) {
            fast.push_back(j);
            REQUIRE(dx == c.x[i] - c.x[j]);
            REQUIRE(dy == c.y[i] - c.y[j]);
            REQUIRE(r2 == dx * dx + dy * dy);
        });
        if (i < 3000)
            for (std::size_t j = 0; j < 3000; ++j) {
                const real dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j];
                if (j != i && dx * dx + dy * dy < radius * radius)
                    slow.push_back(j);
            }
        std::sort(fast.begin(), fast.end());
        REQUIRE(fast == slow);
    }
}

TEST_CASE("pair-once traversal sees every brute-force pair exactly once", "[grid]") {
    // Random particles (with the three outside or NaN ones) in a domain of 27 x 13 cells of
    // side radius: with blocks of 8 x 8 cells of side radius/reach, blocks are partly
    // filled at the right and top edges.
    const Vec2 lo{-0.1, 0.0}, hi{0.9, 0.5};
    const real radius = 0.037;
    const Cloud c = random_cloud(3000, 11, lo, hi);
    const int reach = GENERATE(1, 2, 3);
    CAPTURE(reach);
    CellGrid grid(lo, hi, radius, reach);
    grid.build(c.x, c.y);
    std::vector<std::pair<std::size_t, std::size_t>> fast, slow;
    std::vector<int> visits(c.x.size(), 0);
    // One thread: the test's own bookkeeping is not thread-safe; the parallel order is
    // checked by the 1-vs-2-thread tests of the solver.
    tbb::task_arena arena(1);
    arena.execute([&] {
        grid.for_each_block_coloured([&](std::int64_t bx, std::int64_t by) {
            grid.for_each_half_in_block(bx, by, c.x, c.y, radius, [&](std::size_t i, auto&& half) {
                ++visits[i];
                half([&](std::size_t j, real dx, real dy, real r2) {
                    REQUIRE(dx == c.x[i] - c.x[j]);
                    REQUIRE(dy == c.y[i] - c.y[j]);
                    REQUIRE(r2 == dx * dx + dy * dy);
                    fast.emplace_back(std::min(i, j), std::max(i, j));
                });
            });
        });
    });
    for (std::size_t i = 0; i < 3000; ++i) {
        REQUIRE(visits[i] == 1);
        for (std::size_t j = i + 1; j < 3000; ++j) {
            const real dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j];
            if (dx * dx + dy * dy < radius * radius)
                slow.emplace_back(i, j);
        }
    }
    for (std::size_t i = 3000; i < c.x.size(); ++i)
        REQUIRE(visits[i] == 0);
    std::sort(fast.begin(), fast.end());
    CHECK(std::adjacent_find(fast.begin(), fast.end()) == fast.end()); // no pair twice
    CHECK(fast == slow);
}

TEST_CASE("blocks of one colour never write the same particle", "[grid]") {
    // What makes the pair-once loop race-free: within a colour phase, the particles a
    // block touches (its own and their half neighbours) belong to no other block.
    const Vec2 lo{0, 0}, hi{2, 1};
    const real radius = 0.02;
    const Cloud c = random_cloud(20000, 5, lo, hi);
    const int reach = GENERATE(1, 2, 3);
    CAPTURE(reach);
    CellGrid grid(lo, hi, radius, reach);
    grid.build(c.x, c.y);
    REQUIRE(grid.blocks_x() >= 6);
    REQUIRE(grid.blocks_y() >= 4);
    // writer[colour][particle]: the block that touched it in that colour, or -1.
    std::vector<std::vector<std::int64_t>> writer(6, std::vector<std::int64_t>(c.x.size(), -1));
    std::size_t conflicts = 0, touched = 0;
    tbb::task_arena arena(1);
    arena.execute([&] {
        grid.for_each_block_coloured([&](std::int64_t bx, std::int64_t by) {
            const std::int64_t colour = bx % 3 + 3 * (by % 2), id = by * grid.blocks_x() + bx;
            auto touch = [&](std::size_t p) {
                std::int64_t& w = writer[static_cast<std::size_t>(colour)][p];
                conflicts += w != -1 && w != id;
                w = id;
                ++touched;
            };
            grid.for_each_half_in_block(bx, by, c.x, c.y, radius, [&](std::size_t i, auto&& half) {
                touch(i);
                half([&](std::size_t j, real, real, real) { touch(j); });
            });
        });
    });
    CHECK(touched > 100000);
    CHECK(conflicts == 0);
}

TEST_CASE("periodic cell grid finds the brute-force neighbours across the period", "[grid]") {
    // A narrow domain: with reach 2 it has 5 to 7 cells across, so the search block wraps
    // at both ends and a wrong wrap would count a particle twice or miss it.
    const Vec2 lo{0.0, 0.0}, hi{0.2, 0.3};
    const real radius = GENERATE(0.04, 0.066);
    const int reach = GENERATE(1, 2);
    CAPTURE(radius, reach);
    const Cloud c = random_cloud(1500, 3, lo, hi);
    CellGrid grid;
    grid.reset(lo, hi, radius, true, reach);
    REQUIRE(grid.periodic_x());
    grid.build(c.x, c.y);
    const real period = hi.x - lo.x;
    for (std::size_t i = 0; i < 1500; ++i) {
        std::vector<std::size_t> fast, slow;
        grid.for_each_neighbor(i, c.x, c.y, radius, [&](std::size_t j, real dx, real, real) {
            fast.push_back(j);
            REQUIRE(std::abs(dx) <= 0.5 * period);
        });
        for (std::size_t j = 0; j < 1500; ++j) {
            real dx = c.x[i] - c.x[j];
            dx -= period * std::round(dx / period); // the nearest image
            const real dy = c.y[i] - c.y[j];
            if (j != i && dx * dx + dy * dy < radius * radius)
                slow.push_back(j);
        }
        std::sort(fast.begin(), fast.end());
        REQUIRE(fast == slow);
    }
}

TEST_CASE("cell grid order is the same for 1 and 2 threads", "[grid][determinism]") {
    // 200k particles: several sort chunks, so the parallel path is exercised.
    const Vec2 lo{0, 0}, hi{2, 1};
    const Cloud c = random_cloud(200000, 7, lo, hi);
    auto run = [&](int threads) {
        tbb::task_arena arena(threads);
        std::vector<CellGrid::index> sorted;
        std::vector<std::size_t> neighbours;
        arena.execute([&] {
            CellGrid g(lo, hi, 0.01);
            g.build(c.x, c.y);
            sorted.assign(g.sorted().begin(), g.sorted().end());
            for (std::size_t i = 0; i < c.x.size(); i += 97)
                g.for_each_neighbor(i, c.x, c.y, 0.01, [&](std::size_t j, real, real, real) {
                    neighbours.push_back(j);
                });
        });
        return std::make_pair(sorted, neighbours);
    };
    const auto one = run(1), two = run(2);
    CHECK(one.first == two.first);
    CHECK(one.second == two.second);
    // Stable: within each cell, indices ascend.
    CellGrid g(lo, hi, 0.01);
    g.build(c.x, c.y);
    const auto s = g.sorted();
    for (std::size_t k = 1; k < g.inside(); ++k)
        if (g.cell_of_particle(s[k]) == g.cell_of_particle(s[k - 1]))
            REQUIRE(s[k] > s[k - 1]);
}
