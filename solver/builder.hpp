// From geometry to particles: lattice fill of fluid regions, wall polylines as boundary
// particles, and a hydrostatic initial density so that a tank at rest starts at rest.
//
// Lattice: each fluid region is filled with points (x0 + (i+1/2) dx, y0 + (j+1/2) dx)
// from the corner (x0, y0) of its bounding box, kept where they fall inside the polygon.
// Nodes on the far side of their nearest wall (inside an obstacle the region was drawn
// across, or beyond a wall traced the wrong way) are left empty, with a warning.
// Walls: repulsive walls get one row of particles on the wall line, spacing
// wall_spacing (default dx/2); dynamic walls get `wall_layers` rows at (k + 1/2) dx
// behind the wall line, spacing dx, so fluid and wall particles sit on one lattice
// (the wall surface is then half a spacing in front of the first wall row, as in
// DualSPHysics). A layer particle that comes within dx/2 of a wall line (the two faces
// of a solid thinner than the layers) or onto another wall particle is left out, with a
// warning; the particles at a polyline's two ends (a gate's foot on the bed) are kept.
//
// Initial density: in each vertical column of fluid particles the pressure is summed
// from the top down, p_k = sum over particles above (rho0_j g dx) + rho0_k g dx / 2, and
// rho = EOS^-1(p). This holds for several stacked phases too. Dynamic wall particles
// take the pressure of the nearest fluid column, extended hydrostatically below it.
// Masses: m = rho dx^2 (rho the initial density), so that every particle starts with
// volume dx^2 and the SPH sums are exact quadratures of the hydrostatic field.
#pragma once

#include "particles.hpp"
#include "scene.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace sedisph {

/// A geometry problem found while making particles, named by the scene item (label,
/// e.g. "fluid[1]") and key, so the reader can point at the line in the scene file.
struct GeometryError : std::runtime_error {
    GeometryError(std::string label_, std::string key_, const std::string& what)
        : std::runtime_error(what), label(std::move(label_)), key(std::move(key_)) {}
    std::string label, key;
};

struct BuiltScene {
    Particles particles;
    std::size_t fluid_count = 0;
    std::size_t wall_count = 0;
    real wall_spacing = 0;                 // resolved spacing of wall particles
    int wall_layers = 0;                   // resolved number of dynamic wall layers
    real still_water_level = 0;            // h_SWL, depth of still water above y_bottom
    real y_bottom = 0;                     // bottom of the fluid at t = 0
    std::vector<real> region_area;         // polygon area of each fluid region
    std::vector<std::size_t> region_count; // particles in each fluid region
    /// Geometry that was built but is probably not what the scene meant (lattice nodes
    /// behind a wall, wall layers clipped in a thin solid), named like a GeometryError.
    struct Warning {
        std::string label, key, message;
    };
    std::vector<Warning> warnings;
};

bool point_in_polygon(Vec2 p, const std::vector<Vec2>& polygon);
real polygon_area(const std::vector<Vec2>& polygon);

/// Throws GeometryError for a region with no particles, overlapping regions, or
/// geometry outside the domain.
BuiltScene build_particles(const SceneSpec& scene);

} // namespace sedisph
