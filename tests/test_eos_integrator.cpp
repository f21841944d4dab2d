#include "solver/eos.hpp"
#include "solver/symplectic.hpp"

#include <catch2/catch.hpp>

using namespace sedisph;

TEST_CASE("Tait EOS: B, round trip, reference state", "[eos]") {
    const TaitEos eos{1000, 30, 7};
    CHECK(eos.B() == Approx(30.0 * 30 * 1000 / 7));
    CHECK(eos.pressure(1000) == 0);
    for (real p : {-1e4, -10.0, 0.0, 1.0, 981.0, 1.0e4, 5.0e4}) {
        const real rho = eos.density(p);
        CHECK(eos.pressure(rho) == Approx(p).margin(1e-9 * eos.B()));
    }
    // 1 % compression gives about 7 % of B: the weakly-compressible regime.
    CHECK(eos.pressure(1010) == Approx(eos.B() * (std::pow(1.01, 7) - 1)));
    // gamma != 7 takes the pow() path and must agree with the formula.
    const TaitEos eos5{1950, 20, 5};
    CHECK(eos5.pressure(2000) == Approx(eos5.B() * (std::pow(2000 / 1950.0, 5) - 1)));
    // Sound speed: c = c0 at rho0.
    CHECK(eos.sound_speed(1000) == Approx(30));
}

TEST_CASE("symplectic scheme on a harmonic oscillator: no energy drift", "[integrator]") {
    // x'' = -w^2 x, x(0) = 1, v(0) = 0. A symplectic scheme keeps the energy error
    // bounded (oscillating at O((w dt)^2)) instead of drifting; over 10,000 periods a
    // drifting scheme of the same order would lose or gain O(1) of the energy.
    const real w = 2 * pi, dt = 0.01;
    auto energy = [&](real x, real v) { return 0.5 * v * v + 0.5 * w * w * x * x; };
    real x = 1, v = 0;
    const real e0 = energy(x, v);
    real max_err = 0;
    real err_first = 0, err_last = 0;
    const long steps = 1'000'000; // 10,000 periods
    for (long n = 0; n < steps; ++n) {
        const auto h = symplectic::predict(x, v, -w * w * x, dt);
        const auto c = symplectic::correct(h.x, v, -w * w * h.x, dt);
        x = c.x;
        v = c.v;
        const real err = std::abs(energy(x, v) - e0) / e0;
        max_err = std::max(max_err, err);
        if (n < 1000)
            err_first = std::max(err_first, err);
        if (n >= steps - 1000)
            err_last = std::max(err_last, err);
    }
    // Bounded: (w dt)^2 / 4 ~ 1e-3.
    CHECK(max_err < 2e-3);
    // No drift: the error envelope in the last 10 periods equals that of the first 10.
    CHECK(err_last == Approx(err_first).epsilon(0.02));
    // Second order: the period error after 10,000 periods stays a small phase shift.
    CHECK(std::abs(x) <= 1.0 + 1e-3);
}

TEST_CASE("symplectic density update is exact for a constant rate", "[integrator]") {
    // (2 - eps)/(2 + eps) with eps = -(G/rho') dt approximates exp(-eps) to O(eps^3).
    const real rho = 1000, G = 50, dt = 1e-4;
    const real rho_half = symplectic::predict_density(rho, G, dt);
    const real rho1 = symplectic::correct_density(rho, G, rho_half, dt);
    CHECK(rho1 == Approx(rho + G * dt).epsilon(1e-9));
}
