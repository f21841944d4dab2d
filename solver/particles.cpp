#include "particles.hpp"

#include "parallel.hpp"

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
    for (auto* a : {&x, &y, &vx, &vy, &rho, &p, &m, &nx, &ny, &x_ref, &y_ref, &eps_z, &wall_dist})
        permute_array(*a, order, sr);
    std::vector<Kind> sk;
    permute_array(kind, order, sk);
    std::vector<std::uint8_t> s8;
    permute_array(phase, order, s8);
    permute_array(free_slip, order, s8);
    std::vector<std::uint32_t> s32;
    permute_array(id, order, s32);
    std::vector<std::int16_t> s16;
    permute_array(motion, order, s16);
}

void Particles::resize(std::size_t n) {
    for (auto* a : {&x, &y, &vx, &vy, &rho, &p, &m, &nx, &ny, &x_ref, &y_ref, &eps_z, &wall_dist})
        a->resize(n);
    kind.resize(n);
    phase.resize(n);
    free_slip.resize(n);
    id.resize(n);
    motion.resize(n);
}

void Particles::push_back_fluid(Vec2 r, real rho_i, real m_i, std::uint8_t phase_i) {
    const auto n = static_cast<std::uint32_t>(size());
    resize(n + 1);
    x[n] = r.x;
    y[n] = r.y;
    x_ref[n] = r.x;
    y_ref[n] = r.y;
    rho[n] = rho_i;
    m[n] = m_i;
    kind[n] = Kind::fluid;
    phase[n] = phase_i;
    id[n] = n;
    motion[n] = -1;
    eps_z[n] = 0;
    wall_dist[n] = 0;
}

void Particles::push_back_wall(Vec2 r, Vec2 normal, real rho_i, real m_i, std::int16_t motion_i) {
    const auto n = static_cast<std::uint32_t>(size());
    resize(n + 1);
    x[n] = r.x;
    y[n] = r.y;
    x_ref[n] = r.x;
    y_ref[n] = r.y;
    nx[n] = normal.x;
    ny[n] = normal.y;
    rho[n] = rho_i;
    m[n] = m_i;
    kind[n] = Kind::wall;
    phase[n] = 0;
    id[n] = n;
    motion[n] = motion_i;
}

} // namespace sedisph
