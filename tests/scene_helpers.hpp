// Small scenes built in code for the operator and physics tests.
#pragma once

#include "solver/scene.hpp"

namespace sedisph::test {

/// A box of one phase on a lattice, no walls, no gravity, no viscosity, no diffusion.
inline SceneSpec box_scene(real width, real height, real dx, KernelKind kernel,
                           real h_over_dx = 1.5) {
    SceneSpec s;
    s.domain_min = {-0.5 * width, -0.5 * height};
    s.domain_max = {1.5 * width, 1.5 * height};
    s.dx = dx;
    s.h_over_dx = h_over_dx;
    s.kernel = kernel;
    s.end_time = 1;
    s.output_interval = 1;
    s.gravity = {0, 0};
    s.viscosity = ViscosityKind::none;
    s.density_diffusion = DensityDiffusionKind::none;
    s.boundary = BoundaryKind::dynamic;
    s.phases.push_back({"water", 1000, 20, 1e-6, 7});
    FluidRegion r;
    r.polygon = {{0, 0}, {width, 0}, {width, height}, {0, height}};
    r.phase = "water";
    r.label = "fluid[0]";
    s.fluids.push_back(r);
    return s;
}

} // namespace sedisph::test
