// Particle data as structure of arrays: one contiguous array per quantity, so the
// neighbour loop streams through memory and the compiler can vectorise it.
// Fluid and wall particles live in one set, told apart by `kind`.
#pragma once

#include "types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace sedisph {

enum class Kind : std::uint8_t { fluid = 0, wall = 1 };

struct Particles {
    // State at time level n (what is written to disk).
    std::vector<real> x, y;   // position [m]
    std::vector<real> vx, vy; // velocity [m/s]
    std::vector<real> rho;    // density [kg/m^3]
    std::vector<real> p;      // pressure [Pa]
    std::vector<real> m;      // mass [kg] (2D: per unit depth, kg/m)
    std::vector<Kind> kind;
    std::vector<std::uint8_t> phase; // index into SceneSpec::phases
    std::vector<std::uint32_t> id;   // stable through reordering and removal
    // Granular fluidity g [1/s] (models/rheology.hpp NonlocalFluidity): sized only in a
    // scene with a friction_law = "nonlocal" phase, empty otherwise (and then not counted
    // by bytes_per_particle, which is the fixed arrays').
    std::vector<real> fluidity;

    // Wall data: one entry per wall particle, in build order, never permuted (the walls
    // of the 1M-particle dam break are 2 % of it: per-particle wall arrays were 51 of its
    // ~400 bytes/particle, twice with the fault checkpoint's copy). Wall particle i has
    // the entry wall_index(i): the builder places every wall after every fluid particle,
    // so wall ids run from wall_id0 up, and ids are stable through reordering and removal.
    struct Walls {
        std::vector<real> nx, ny;            // unit normal, towards the fluid
        std::vector<real> x_ref, y_ref;      // position at t = 0 (motions are offsets of it)
        std::vector<real> eps_z;             // repulsive walls: depth factor eps(z), method §5
        std::vector<real> wall_dist;         // dynamic walls: distance behind the wall line [m]
        std::vector<std::uint8_t> free_slip; // 1 = no viscous stress (a smooth gate)
        std::vector<std::int16_t> motion;    // index into SceneSpec::motions, -1 fixed
        std::size_t size() const { return nx.size(); }
        void resize(std::size_t n);
    } walls;
    std::uint32_t wall_id0 = 0; // id of the first wall particle (= the number of fluid ones)

    std::size_t size() const { return x.size(); }
    /// The walls entry of wall particle i (meaningless for a fluid particle).
    std::size_t wall_index(std::size_t i) const { return id[i] - wall_id0; }

    /// Apply a permutation: new[k] = old[order[k]], for k < order.size(). A shorter
    /// order drops the particles it does not name (used to remove escaped particles; only
    /// fluid particles are ever removed, so the walls entries stay valid).
    void permute(std::span<const std::uint32_t> order);

    void resize(std::size_t n);
    /// Fluid particles first: throws std::logic_error once a wall has been added.
    void push_back_fluid(Vec2 r, real rho_i, real m_i, std::uint8_t phase_i);
    void push_back_wall(Vec2 r, Vec2 n, real rho_i, real m_i, std::int16_t motion_i);

    /// Bytes held per particle by the per-particle arrays and per wall particle by the
    /// walls arrays (for the memory report).
    static constexpr std::size_t bytes_per_particle() {
        return 7 * sizeof(real) + sizeof(Kind) + sizeof(std::uint8_t) + sizeof(std::uint32_t);
    }
    static constexpr std::size_t bytes_per_wall() {
        return 6 * sizeof(real) + sizeof(std::uint8_t) + sizeof(std::int16_t);
    }
    /// Bytes of state per particle of this set (walls included).
    double state_bytes_per_particle() const {
        return size() ? static_cast<double>(bytes_per_particle() * size() +
                                            sizeof(real) * fluidity.size() +
                                            bytes_per_wall() * walls.size()) /
                            static_cast<double>(size())
                      : 0.0;
    }
};

} // namespace sedisph
