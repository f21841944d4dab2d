#include "particles.hpp"

#include "parallel.hpp"

#include <stdexcept>

namespace sedisph {

namespace {
template <class T>
void permute_array(std::vector<T>& a, std::span<const std::uint32_t> order,
                   std::vector<T>& scratch) {
    scratch.resize(order.size());
    parallel_for_each(order.size(), [&](std::size_t k) { scratch[k] = a[order[k]]; });
    a.swap(scratch);
}
} // namespace

void Particles::permute(std::span<const std::uint32_t> order) {
    std::vector<real> sr;
    for (auto* a : {&x, &y, &vx, &vy, &rho, &p, &m})
        permute_array(*a, order, sr);
    if (!fluidity.empty())
        permute_array(fluidity, order, sr);
    std::vector<Kind> sk;
    permute_array(kind, order, sk);
    std::vector<std::uint8_t> s8;
    permute_array(phase, order, s8);
    std::vector<std::uint32_t> s32;
    permute_array(id, order, s32);
}

void Particles::Walls::resize(std::size_t n) {
    for (auto* a : {&nx, &ny, &x_ref, &y_ref, &eps_z, &wall_dist})
        a->resize(n);
    free_slip.resize(n);
    motion.resize(n, -1);
}

void Particles::resize(std::size_t n) {
    for (auto* a : {&x, &y, &vx, &vy, &rho, &p, &m})
        a->resize(n);
    if (!fluidity.empty())
        fluidity.resize(n);
    kind.resize(n);
    phase.resize(n);
    id.resize(n);
}

void Particles::push_back_fluid(Vec2 r, real rho_i, real m_i, std::uint8_t phase_i) {
    if (!walls.nx.empty())
        throw std::logic_error("Particles: a fluid particle added after the walls");
    const auto n = static_cast<std::uint32_t>(size());
    resize(n + 1);
    x[n] = r.x;
    y[n] = r.y;
    rho[n] = rho_i;
    m[n] = m_i;
    kind[n] = Kind::fluid;
    phase[n] = phase_i;
    id[n] = n;
    wall_id0 = n + 1;
}

void Particles::push_back_wall(Vec2 r, Vec2 normal, real rho_i, real m_i, std::int16_t motion_i) {
    const auto n = static_cast<std::uint32_t>(size());
    if (walls.nx.empty())
        wall_id0 = n;
    resize(n + 1);
    x[n] = r.x;
    y[n] = r.y;
    rho[n] = rho_i;
    m[n] = m_i;
    kind[n] = Kind::wall;
    phase[n] = 0;
    id[n] = n;
    const std::size_t w = walls.size();
    walls.resize(w + 1);
    walls.x_ref[w] = r.x;
    walls.y_ref[w] = r.y;
    walls.nx[w] = normal.x;
    walls.ny[w] = normal.y;
    walls.motion[w] = motion_i;
}

} // namespace sedisph
