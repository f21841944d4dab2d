// Reading scene files (TOML) into sedisph::SceneSpec, strictly: an unknown key, a wrong
// type, a missing required value, an out-of-range value or a contradiction is a
// SceneError naming the file, line, column and key. The format is docs/scene-format.md.
#pragma once

#include "solver/builder.hpp"
#include "solver/scene.hpp"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sedisph::io {

struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

struct SceneError : std::runtime_error {
    SceneError(SourceLocation where_, std::string key_, std::string message_);
    SourceLocation where;
    std::string key;
    std::string message;
};

struct LoadedScene {
    SceneSpec spec;
    std::string path;
    /// Where each item ("fluid[1]", "wall[0]", ...) and key path was written.
    std::map<std::string, SourceLocation> locations;
    /// The scene keys a builder key stands for where they differ: a region given as a
    /// box is built as a polygon, so "fluid[0].polygon" -> "fluid[0].box_min/box_max".
    std::map<std::string, std::string> key_names;
    /// Valid but doubtful settings, each "file:line:column: key: message" like an error;
    /// `sedisph run` and `check` print them to stderr and go on.
    std::vector<std::string> warnings;
};

/// Read and validate a scene. `overrides` are "key.path=value" strings (--set) applied
/// on top of the file; their errors name the --set argument.
LoadedScene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});

/// Build the particles, turning a GeometryError into a SceneError at the offending item,
/// and check the initial state against the scene's [limits] (check_initial_state).
BuiltScene build_checked(const LoadedScene& scene);

/// The builder's warnings (BuiltScene::warnings) as "file:line:column: key: message".
std::vector<std::string> geometry_warnings(const LoadedScene& scene, const BuiltScene& built);

/// The first fluid particle (in index order) whose rho/rho0 is outside the scene's
/// [limits]: the one test of the limits, at the start (check_initial_state) and during a
/// run (io/run.cpp).
struct DensityBreach {
    std::size_t index;
    bool above; // above limits.max_density_ratio, else below limits.min_density_ratio
    real ratio;
};
std::optional<DensityBreach> density_breach(const Particles& particles, const SceneSpec& spec);

/// A SceneError at limits.max/min_density_ratio if an initial fluid particle is outside it.
void check_initial_state(const LoadedScene& scene, const Particles& particles);

/// The resolved scene as TOML: every default filled in, readable by read_scene.
std::string resolved_toml(const SceneSpec& spec, const std::string& git_revision);

/// The valid names of the output fields (the rheology fields viscosity, strain_rate,
/// yield_stress, yielded exist only in scenes with a non-Newtonian phase or two phases;
/// concentration only in two-phase scenes).
std::vector<std::string> output_field_names(bool non_newtonian = false, bool multiphase = false,
                                            bool nonlocal = false);

} // namespace sedisph::io
