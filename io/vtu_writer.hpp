// One output frame as a VTK XML unstructured grid (.vtu): particles as points with one
// vertex cell each (so ParaView shows them as points and glyphs them), the selected
// point arrays, and field data describing the run (time, spacing, kernel) that
// sedisph-post reads to interpolate with the run's own kernel.
//
// Point arrays (docs/output-format.md): velocity (3 components, z = 0), pressure [Pa],
// density [kg/m^3], mass [kg/m], phase (uint8, index into the scene's phases), kind
// (uint8: 0 fluid, 1 wall), id (uint32, stable through the run).
// Field data: TimeValue [s], dx [m], h [m], kernel (string), phase_names (strings),
// phase_rho0 [kg/m^3].
#pragma once

#include "atomic_file.hpp"
#include "solver/particles.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sedisph::io {

struct FrameInfo {
    double time = 0;
    std::vector<std::string> fields; // which point arrays
    bool compress = true;
    /// Rheology fields (viscosity, strain_rate, yield_stress, yielded) of a
    /// non-Newtonian scene, from Simulation::compute_rates() on this state.
    const Rates* rheology = nullptr;
};

/// Write a frame atomically (temporary name, then rename; with a queue, the flush and
/// the rename are the queue's). Throws WriteError.
void write_vtu(const std::filesystem::path& path, const Particles& P, const SceneSpec& scene,
               const FrameInfo& info, CommitQueue* queue = nullptr);

/// A ParaView collection (.pvd) of frames (time, file relative to the .pvd), written
/// atomically so that it always lists complete frames only.
void write_pvd(const std::filesystem::path& path,
               const std::vector<std::pair<double, std::string>>& frames,
               CommitQueue* queue = nullptr);

} // namespace sedisph::io
