// The rheology models over a table of strain rates, against their limits.
#include "solver/models/rheology.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sedisph;

namespace {
const std::vector<real> rates{0, 1e-9, 1e-6, 1e-4, 1e-2, 0.1, 1, 10, 100, 1e3, 1e4};
}

TEST_CASE("HBP: n = 1 and tau_y = 0 is Newtonian", "[rheology]") {
    const HerschelBulkleyPapanastasiou law{0.5, 1.0, 50.0, 1e6};
    for (real gd : rates)
        CHECK(law.eta(gd, 0) == Approx(0.5));
}

TEST_CASE("HBP: finite limit tau_y m + mu0 at rest", "[rheology]") {
    const HerschelBulkleyPapanastasiou law{0.15, 1.0, 50.0, 1e9};
    const real tau_y = 200;
    CHECK(law.eta(0, tau_y) == Approx(tau_y * 50 + 0.15));
    CHECK(law.eta(1e-9, tau_y) == Approx(tau_y * 50 + 0.15).epsilon(1e-6));
    // Continuous across the series/exact switch at m gd = 1e-6.
    const real a = law.eta(0.99e-6 / 50, tau_y), b = law.eta(1.01e-6 / 50, tau_y);
    // eta changes by ~m gd / 2 x 2 % = 1e-8 between the two points; the series error
    // is O((m gd)^2) = 1e-12.
    CHECK(a == Approx(b).epsilon(1e-7));
}

TEST_CASE("HBP: large strain rates give Herschel-Bulkley", "[rheology]") {
    // m gd >> 1: eta -> tau_y / gd + mu0 gd^(n-1).
    for (real n : {0.25, 0.5, 1.0, 1.5}) {
        const HerschelBulkleyPapanastasiou law{1.5, n, 50.0, 1e12};
        for (real gd : {10.0, 100.0, 1e3}) {
            const real hb = 100 / gd + 1.5 * std::pow(gd, n - 1);
            CHECK(law.eta(gd, 100) == Approx(hb).epsilon(1e-12));
        }
    }
}

TEST_CASE("HBP: stress increases with strain rate and the cap holds", "[rheology]") {
    for (real n : {0.25, 1.0, 1.5})
        for (real m : {1.0, 50.0, 1000.0}) {
            const HerschelBulkleyPapanastasiou law{0.15, n, m, 1e4};
            real last = -1;
            for (real gd : rates) {
                const real eta = law.eta(gd, 300);
                CHECK(eta <= 1e4);
                CHECK(eta > 0);
                const real tau = eta * gd;
                CHECK(tau >= last);
                last = tau;
            }
        }
    // n < 1 at rest: mu0 gd^(n-1) diverges; the cap bounds it.
    const HerschelBulkleyPapanastasiou shear_thinning{1.0, 0.25, 50.0, 500.0};
    CHECK(shear_thinning.eta(0, 0) == 500);
}

TEST_CASE("Mohr-Coulomb yield stress", "[rheology]") {
    const real phi = 22 * pi / 180;
    const MohrCoulombYield y{std::sin(phi), 10 * std::cos(phi)};
    CHECK(y.tau_y(1000) == Approx(1000 * std::sin(phi) + 10 * std::cos(phi)));
    CHECK(y.tau_y(-500) == Approx(10 * std::cos(phi))); // tension: no frictional strength
    CHECK(y.tau_y(0) == Approx(10 * std::cos(phi)));
}

TEST_CASE("mu(I) friction: limits, monotonic, against the paper's formula", "[rheology]") {
    // Glass beads of Jop, Forterre & Pouliquen (2006).
    MohrCoulombYield y;
    y.rate_dependent = true;
    y.c_cos_phi = 5;
    y.mu_i = {0.38, 0.64, 0.279, 1.15e-3, 2500};
    const real p = 250; // [Pa]
    // The slow, obvious route: I = gd d / sqrt(p / rho_s), mu = mu_s + dmu / (I0 / I + 1).
    for (real gd : rates) {
        INFO("gd = " << gd);
        const real I = gd * 1.15e-3 / std::sqrt(p / 2500);
        const real mu = I > 0 ? 0.38 + (0.64 - 0.38) / (0.279 / I + 1) : 0.38;
        CHECK(y.tau_y(p, gd) == Approx(mu * p + 5).epsilon(1e-12));
    }
    CHECK(y.tau_y(p, 0) == Approx(0.38 * p + 5));    // I -> 0: mu_s
    CHECK(y.tau_y(p, 1e12) == Approx(0.64 * p + 5)); // I -> inf: mu_2
    CHECK(y.tau_y(-100, 10) == Approx(5));           // tension: cohesion only
    CHECK(y.tau_y(0, 10) == Approx(5));
    real last = 0;
    for (real gd : rates) { // strengthens with the strain rate
        CHECK(y.tau_y(p, gd) >= last);
        last = y.tau_y(p, gd);
    }
    // At a fixed strain rate, deeper (higher p) means smaller I, so mu falls towards mu_s
    // while tau_y still grows.
    CHECK(y.tau_y(1e4, 10) / 1e4 < y.tau_y(100, 10) / 100);
    CHECK(y.tau_y(1e4, 10) > y.tau_y(100, 10));
    // Off, the same struct is eq. 14.
    y.rate_dependent = false;
    y.sin_phi = 0.375;
    CHECK(y.tau_y(p, 100) == Approx(0.375 * p + 5));
}

TEST_CASE("pair viscosity means", "[rheology]") {
    CHECK(harmonic_mean(2, 2) == 2);
    CHECK(harmonic_mean(1, 3) == Approx(1.5));
    CHECK(harmonic_mean(3, 1) == harmonic_mean(1, 3)); // symmetric
    CHECK(harmonic_mean(1, 1e6) < 2.0);                // dominated by the weaker
    CHECK(harmonic_mean(0, 5) == 0);
    for (real a : {0.1, 1.0, 10.0})
        for (real b : {0.5, 5.0, 5e3})
            CHECK(harmonic_mean(a, b) <= 0.5 * (a + b)); // harmonic <= arithmetic
}

TEST_CASE("strain-rate magnitude of simple shear and pure strain", "[rheology]") {
    // u = (g y, 0): |gd| = g (eq. 13). u = (e x, -e y): |gd| = 2 e.
    CHECK(strain_rate_magnitude(0, 3, 0, 0) == Approx(3));
    CHECK(strain_rate_magnitude(2, 0, 0, -2) == Approx(4));
    // Rigid rotation has no strain rate.
    CHECK(strain_rate_magnitude(0, 1, -1, 0) == Approx(0).margin(1e-15));
}
