# The wall traction of a viscoplastic layer on dynamic no-slip walls, on a lattice
# (dx = 1, rho = 1, Wendland C2; fluid rows at y = k + 1/2, wall rows at -(k + 1/2)), with
# the solver's wall-pair formulas (solver/rates.hpp: the Morris wall term with the no-slip
# factor beta = min(3, 1 + d_w/d_i), eta_wall = tau_y / |gd| with |gd| from the velocity
# gradient pass). Prints, per unit wall length:
#   a plug sliding at U (a velocity jump at the wall line): traction / tau_y (right: 1)
#   the particles' shares of the wall, 2 |sum_w V_w grad W| summed over the rows (1 when
#   the rows within 2h cover the wall)
#   a linear shear u = G y: the wall traction / (eta G) (right: 1)
# docs/stability.md, "Wall friction" (why the wall pairs alone over-hold a slipping layer).
# Usage: /usr/bin/python3 scripts/wall_traction_lattice.py
import numpy as np
def F_w(r, h):
    aD = 7/(4*np.pi*h*h); q = r/h; t = np.clip(1-0.5*q, 0, None)
    return np.where(q < 2, -5*aD/h**2*t**3, 0.0)
for hdx in (1.3, 1.5, 2.0):
    h = hdx; sup = 2*h; eta2 = 0.01*h*h; layers = int(np.ceil(sup))
    xs = np.arange(-30, 31)*1.0
    rows = [(k+0.5) for k in range(int(np.ceil(sup))+1)]
    walls = [-(k+0.5) for k in range(layers)]
    cap_tot = 0; plug_tot = 0; lin_tot = 0; per_row = []
    for yi in rows:
        Gy = 0; Mp = 0; gp = 0; Ml = 0; gl_w = 0
        for yw in walls:
            dy = yi-yw; r = np.sqrt(xs**2+dy**2); f = F_w(r, h); m = (r < sup) & (r > 0)
            beta = min(3.0, 1+(-yw)/yi)
            Gy += np.sum((f*dy)[m])
            coef = (4*f*r**2/(2*(r**2+eta2)))[m]   # m_j 4 nu F r.r /((rho_i+rho_j)(r2+e2)) per unit nu... (r.grad W = F r^2)
            # Morris: a_i = sum m_j (4 nu_ij/(rho_i+rho_j)) (r.gradW/(r2+e2)) v_ij, nu_ij = 2 eta/(rho_i+rho_j)=eta
            Mp += np.sum(coef*beta*1.0)            # v_ij = beta U, U = 1
            gp += np.sum((beta*1.0*f*dy)[m])       # du/dy from walls (plug: fluid part 0)
        # plug: eta = tau/|gd|, tau = 1
        row = abs(Mp/abs(gp)) if gp != 0 else 0
        plug_tot += row
        if row > 0:
            per_row.append(f"{row:.2f} (share {2*abs(Gy):.3f})")
        cap_tot += 2*abs(Gy)
    # linear shear u = G y (G = 1): strain rate from gradient pass with fluid + wall; Morris total
    # traction on the rows near wall: sum over all fluid rows of wall contributions only
    for yi in rows:
        Ml = 0
        for yw in walls:
            dy = yi-yw; r = np.sqrt(xs**2+dy**2); f = F_w(r, h); m = (r < sup) & (r > 0)
            beta = min(3.0, 1+(-yw)/yi)
            Ml += np.sum((4*f*r**2/(2*(r**2+eta2)))[m]*beta*yi)   # v_ij = beta (u_i - 0) = beta G y_i
        lin_tot += abs(Ml)   # eta = 1
    print(f"h/dx {hdx}: sliding plug traction / tau_y = {plug_tot:.3f}; sum of wall shares = {cap_tot:.3f}; linear shear traction / (eta G) = {lin_tot:.3f}")
    print("    sliding plug, row by row from the wall:", ", ".join(per_row))
