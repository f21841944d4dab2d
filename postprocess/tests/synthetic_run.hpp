// Synthetic run folders for the tests, written with VTK in exactly the solver's format
// (run.pvd + frames/particles_NNNNNN.vtu, appended zlib-compressed binary, same arrays and
// field data), so sedisph-post is tested on files, never on solver memory.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace synth {

struct P {
    double x = 0, y = 0, vx = 0, vy = 0, p = 0, rho = 1000, m = 0;
    std::uint8_t phase = 0, kind = 0;
};

struct Frame {
    double time = 0;
    std::vector<P> particles;
};

struct Run {
    double dx = 0.01, h = 0.013;
    std::string kernel = "wendland_c2";
    std::vector<std::string> phases{"water"};
    std::vector<double> rho0{1000};
    std::vector<Frame> frames;
    bool write_mass = true, write_phase = true;
};

/// Fluid on the lattice ((i + 1/2) dx, (j + 1/2) dx), i < nx, kept where inside(x, y);
/// mass rho dx^2, velocity and pressure from the given functions of position.
std::vector<P> lattice(double dx, int nx, int ny, const std::function<bool(double, double)>& inside,
                       std::uint8_t phase = 0,
                       const std::function<std::array<double, 3>(double, double)>& uvp = {});

/// Three wall layers below y = 0 (x in [-3 dx, x1]) and left of x = 0 (y in [0, y1]).
std::vector<P> tank_walls(double dx, double x1, double y1);

void write(const std::filesystem::path& dir, const Run& run);

} // namespace synth
