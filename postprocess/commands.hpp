// The computations behind the sedisph-post subcommands, as functions of a run folder that
// return CSV tables (so the tests can call them without the command line). Methods:
//  front:     the bed under each x is the walls' surface (c_wall rising through 0.5, or 0.25
//             for a wall of one layer) first met going down from the phase's highest particle
//             within 2h, so a slope or an obstacle's top is bed (a level y_bed instead if
//             --bed-y is given, the frame has no walls or none under the phase: the lowest
//             particle - dx/2); F_bed(x) = max over the band bed(x) + [0, 2h] ([dx/2, 2h] on a
//             level bed; a band because particles may hover about a spacing above a wall) of
//             min(F_fluid, c_phase / c_fluid) (= F_phase with one phase; where sediment is
//             mixed with water it must be the larger share); the front is where F_bed falls
//             through 0.5 at the end of the wet run along x that holds the most of F_bed,
//             bridging dry gaps <= max_gap (lines.hpp: main_wet_end). The height at the back
//             wall is the top of F_phase = 0.5 up the band x_back + [dx/2, 2h] (x_back =
//             leftmost particle - dx/2) above the band's lowest bed.
//  surface:   0.5 iso-line of F_phase on a grid of spacing dx/2 around the phase, as ordered
//             polylines, without the points inside walls (c_wall >= 0.5), on interfaces with
//             other fluid phases (fill of all fluid F_fluid >= 0.75), and without the
//             underside of fluid that hovers about a spacing over a wall (where c_wall > 0.01
//             and grad F, grad c_wall are more than 120 degrees apart: the fluid lies on the
//             far side of the wall).
//  interface: 0.5 iso-line of phi_A = c_A / max(c_A + c_B, (1 - c_wall)/2), kept where the two
//             phases together fill the kernel (F_{A+B} >= 0.5) and outside walls.
//  probe:     Shepard interpolation over fluid particles at fixed points, nan where dry (no
//             fluid within 2h or inside a wall, interpolate.hpp); gauge: the end of the first wet
//             run of F_fluid up the vertical line x (free-surface elevation y [m]), nan where dry.
// Frames without particles of the kind give nan rows (front, probe, gauge) or no line
// (surface, interface), with a note in Table::notes, or a warning in Table::warnings when the
// whole output holds no data or a probe lies outside the particles.
//  field:     Shepard velocity/pressure/density, plain colour sums and fill fractions on a grid.
// Lengths m, times s, pressures Pa, densities kg/m^3, velocities m/s.
#pragma once

#include "csv.hpp"
#include "interpolate.hpp"
#include "lines.hpp"
#include "run_reader.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sedisph::post {

/// Optional dimensionless columns: T = t / t_scale, Z = x / x_scale, H = height / x_scale.
struct Scaling {
    double x_scale = 0, t_scale = 0; ///< 0: not set
    bool active() const { return x_scale > 0 && t_scale > 0; }
    std::string description;
};

/// Martin & Moyce (1952): x_scale = a, t_scale = sqrt(a / (2 g)), i.e. T = t sqrt(2 g / a).
Scaling martin_moyce(double a, double g);

struct FrontOptions {
    std::string phase;
    double max_gap_dx = 2; ///< dry gaps up to max_gap_dx * dx are bridged
    std::optional<double> bed_y, back_x;
    Scaling scaling;
};

struct FrontResult {
    double time = 0, x_front = 0, height = 0, x_max = 0, y_bed = 0;
    bool level_bed = false; ///< the frame has walls, but none under the phase: a level bed
};

FrontResult front_of(const Frame& f, const FrontOptions& o);
Table front_table(const Run& run, const FrontOptions& o, bool progress);

/// Frames to use: nearest to each requested time (deduplicated), or all if times is empty.
std::vector<std::size_t> select_frames(const Run& run, const std::vector<double>& times,
                                       std::vector<std::string>* notes);

bool on_free_surface(const Sampler& s, int phase, double x, double y);
std::vector<Polyline> surface_of(const Frame& f, int phase);
Table surface_table(const Run& run, const std::string& phase, const std::vector<double>& times,
                    bool progress);

std::vector<Polyline> interface_of(const Frame& f, int phase_a, int phase_b);
Table interface_table(const Run& run, const std::string& a, const std::string& b,
                      const std::vector<double>& times, bool progress);

Table probe_table(const Run& run, const std::vector<std::array<double, 2>>& points,
                  const std::vector<std::string>& fields, bool progress);
double gauge_of(const Sampler& s, double x);
Table gauge_table(const Run& run, const std::vector<double>& xs, bool progress);

struct FieldOptions {
    double time = 0, spacing = 0;
    std::optional<std::array<double, 4>> box;
    bool quiet = false; ///< no "frame ... -> out" line on standard error
};
/// Writes out (.vti; another extension is a PostError) and the same data as CSV beside it (out
/// with extension .csv), both or neither. Returns the warnings (see Table::warnings): a box
/// outside the particles, a frame without particles.
std::vector<std::string> write_field(const Run& run, const FieldOptions& o,
                                     const std::filesystem::path& out);

/// A ParaView Python script showing the run (see docs/postprocess.md).
std::string paraview_script(const Run& run);

} // namespace sedisph::post
