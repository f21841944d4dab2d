// Reading SediSPH run folders, from disk only (never from solver memory).
//
// RUN/run.pvd lists the frames (<DataSet timestep="T" file="frames/particles_NNNNNN.vtu"/>,
// files relative to the .pvd). Each frame is a vtkUnstructuredGrid (.vtu) with one vertex per
// particle and the point arrays velocity [m/s], pressure [Pa], density [kg/m^3], mass [kg per
// metre of depth], phase (uint8 index into phase_names), kind (uint8: 0 fluid, 1 wall) and id;
// field data TimeValue [s], dx [m], h [m], kernel, phase_names, phase_rho0 [kg/m^3],
// wall_particles (how many points are walls).
// Any array may be missing: volumes then fall back to dx^2, a missing kind makes every
// particle fluid (an error when wall_particles says there are walls), a missing phase puts
// every particle in the only phase (an error with several).
//
// Every problem (missing, foreign or truncated file, bad array) is a PostError naming the file.
#pragma once

#include "post_error.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sedisph::post {

struct FrameRef {
    double time = 0;            ///< timestep attribute of run.pvd [s]
    std::filesystem::path file; ///< absolute or relative to the working directory
};

struct Run {
    std::filesystem::path dir;
    std::vector<FrameRef> frames; ///< in file order (the solver writes them in time order)
};

/// Parse DIR/run.pvd; every frame it lists must exist.
Run open_run(const std::filesystem::path& dir);

/// Index of the frame whose pvd time is nearest to t (the first of equally near ones).
/// PostError (naming the run, t and the run's time range) if t is not finite or lies more than
/// half the largest interval between consecutive frames before the first frame or after the
/// last (plus a rounding allowance of 1e-9 s per second of the largest |time|, at least 1e-9 s).
std::size_t nearest_frame(const Run& run, double t);

struct Frame {
    std::filesystem::path file;
    double time = 0, dx = 0, h = 0;
    std::string kernel;
    std::vector<std::string> phase_names;
    std::vector<double> phase_rho0;

    std::vector<double> x, y, vx, vy, p, rho, m;
    std::vector<std::uint8_t> phase, kind;
    std::vector<std::uint32_t> id;
    bool has_velocity = false, has_pressure = false, has_density = false, has_mass = false,
         has_phase = false, has_kind = false, has_id = false;

    std::size_t size() const { return x.size(); }
    bool is_wall(std::size_t i) const { return has_kind && kind[i] == 1; }
    bool is_fluid(std::size_t i) const { return !is_wall(i); }
    /// Particle volume V = m / rho [m^2 per metre of depth]; dx^2 if mass or density is absent.
    double volume(std::size_t i) const;
    /// Phase index of fluid particle i (0 if there is no phase array).
    int phase_of(std::size_t i) const { return has_phase ? phase[i] : 0; }
    /// Index of the phase called name; PostError (listing the known names) if there is none.
    int phase_index(const std::string& name) const;
};

/// Read and validate one frame.
Frame read_frame(const std::filesystem::path& file);

} // namespace sedisph::post
