// Kernel properties, for every kernel type (a new kernel joins the TEMPLATE_TEST_CASE list).
#include "solver/kernels.hpp"

#include <catch2/catch.hpp>

using namespace sedisph;

TEMPLATE_TEST_CASE("kernel is normalised, compact and smooth", "[kernel]", CubicSpline,
                   WendlandC2) {
    const real h = 0.013;
    const TestType W(h);

    SECTION("integral over the plane is 1") {
        // Midpoint rule on a fine lattice (h/50): quadrature error O((dx/h)^2) ~ 1e-4.
        const real d = h / 50;
        real sum = 0;
        for (int i = -120; i < 120; ++i)
            for (int j = -120; j < 120; ++j) {
                const real x = (i + 0.5) * d, y = (j + 0.5) * d;
                sum += W.value(std::hypot(x, y)) * d * d;
            }
        CHECK(sum == Approx(1.0).margin(1e-4));
    }
    SECTION("zero at and beyond the support") {
        // At r = 2h exactly, q = r (1/h) may round to just below 2: W there is ~1e-64.
        CHECK(std::abs(W.value(2 * h)) < 1e-12 * W.value(0));
        for (real r : {2.0001 * h, 3 * h, 100 * h}) {
            CHECK(W.value(r) == 0);
            CHECK(W.grad_factor(r) == 0);
        }
        CHECK(W.support() == Approx(2 * h));
        CHECK(W.value(1.999 * h) > 0);
    }
    SECTION("gradient factor matches a central finite difference of W") {
        // (1/r) dW/dr against (W(r+e) - W(r-e)) / (2 e r); e = 1e-6 h gives ~1e-8 relative
        // truncation error, so 1e-5 leaves room for round-off.
        for (real q = 0.05; q < 1.99; q += 0.07) {
            const real r = q * h, e = 1e-6 * h;
            if (std::abs(q - 1) < 0.01)
                continue; // the cubic spline's second derivative jumps at q = 1
            const real fd = (W.value(r + e) - W.value(r - e)) / (2 * e) / r;
            CHECK(W.grad_factor(r) == Approx(fd).epsilon(1e-5));
        }
    }
    SECTION("gradient is antisymmetric and points inwards") {
        // grad_i W_ij = F(r) r_ij: swapping i and j flips r_ij and keeps F.
        const Vec2 ri{0.3, 0.1}, rj{0.305, 0.108};
        const Vec2 rij = ri - rj;
        const real F = W.grad_factor(norm(rij));
        const Vec2 gi = F * rij, gj = F * (rj - ri);
        CHECK(gi.x == -gj.x);
        CHECK(gi.y == -gj.y);
        CHECK(F < 0); // W decreases outwards, so grad_i W points from i to j
    }
    SECTION("lattice sums: sum_j V W_ij ~ 1 and sum_j V grad W_ij = 0 at h/dx = 1.3") {
        const real dx = h / 1.3;
        real s = 0, gx = 0, gy = 0;
        for (int i = -5; i <= 5; ++i)
            for (int j = -5; j <= 5; ++j) {
                const Vec2 r{i * dx, j * dx};
                const real rr = norm(r);
                s += W.value(rr) * dx * dx;
                if (rr > 0) {
                    gx += W.grad_factor(rr) * r.x * dx * dx;
                    gy += W.grad_factor(rr) * r.y * dx * dx;
                }
            }
        // The lattice sum of W deviates from 1 by a few per cent at this h/dx (this is
        // why the solver integrates the continuity equation instead of summing density).
        CHECK(s == Approx(1.0).margin(0.05));
        CHECK(std::abs(gx) < 1e-9 / (h * h * h));
        CHECK(std::abs(gy) < 1e-9 / (h * h * h));
    }
}
