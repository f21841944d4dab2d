"""results.md of the granular collapse study (stdout) and the static-core figure."""
import glob
import json
import os
import sys
import tomllib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sphrun  # noqa: E402

out = sys.argv[1]
# WALLS=particle of granular_study.sh: the study with boundary.wall_continuity = "particle"
# (its own figures; the archived l0/80 rows, of those walls, are shown only there).
suffix = os.environ.get("FIG_SUFFIX", "")
walls = os.environ.get("WALL_CONTINUITY", "wall_line")
l0, h0 = 0.053, 0.0318
a = h0 / l0
rows = sphrun.rows


def frames(run):
    """(t, ids, x, speed) of the fluid particles of every frame, in id order."""
    for _, path in sphrun.series(run):
        f = sphrun.frame(path)
        k = f.fluid
        ids = f["id"][k]
        v = f["velocity"][k]
        order = np.argsort(ids)
        yield f.t, ids[order], f.points[k][order], np.hypot(v[order, 0], v[order, 1])


def rate_sensitivity(run, ph, t0=0.05, t1=0.3, flowing=1.0):
    """Median over the flowing bead particles (|gd| > `flowing` 1/s, viscosity below the cap)
    of the frames in [t0, t1] s of nu = d ln|tau| / d ln|gd| at fixed pressure, the rate
    sensitivity of the phase's HBP law (solver/models/rheology.hpp), from each particle's
    strain_rate and yield_stress arrays:
      tau = tau_y (1 - exp(-m gd)) + mu0 gd^n
      gd dtau/dgd = [gd dtau_y/dgd] (1 - exp(-m gd)) + tau_y m gd exp(-m gd) + n mu0 gd^n
    with gd dtau_y/dgd = 0 for constant friction (eq. 14) and p I mu'(I) for mu(I); a capped
    particle (eta = eta_max, tau = eta_max gd; nu = 1) is left out. nu = 0 is rate-independent
    Coulomb friction, nu = 1 a Newtonian fluid. Each frame's nu is checked against a
    central difference of ln(tau) in ln(gd). ph: the bead phase of scene.resolved.toml."""
    mu0, n, m, eta_max = ph["mu0"], ph["n"], ph["m"], ph["eta_max"]
    mu_i = ph.get("friction_law") == "mu_i"
    if mu_i:
        ms, m2, i0 = ph["mu_s"], ph["mu_2"], ph["i0"]
        d, rs = ph["grain_diameter"], ph["grain_density"]
        c = ph["cohesion"] * np.cos(np.radians(ph["friction_angle"]))

    def mu_i_yield(gd, p):
        """(tau_y, gd dtau_y/dgd) of mu(I) at strain rate gd and pressure p."""
        i = gd * d * np.sqrt(rs / np.maximum(p, 1e-30))
        return (ms + (m2 - ms) * i / (i0 + i)) * p + c, p * (m2 - ms) * i * i0 / (i0 + i) ** 2

    def law(gd, ty, p):
        """(tau, gd dtau/dgd) at strain rate gd; tau_y = ty (constant friction) or from p."""
        reg = 1 - np.exp(-m * gd)
        ty, dty = mu_i_yield(gd, p) if mu_i else (ty, 0)
        tau = ty * reg + mu0 * gd**n
        return tau, dty * reg + ty * m * gd * np.exp(-m * gd) + n * mu0 * gd**n

    samples = []
    for t, path in sphrun.series(run):
        if not t0 <= t <= t1:
            continue
        f = sphrun.frame(path)
        k = f.fluid
        gd = np.maximum(f["strain_rate"][k].astype(float), 1e-30)
        ty = f["yield_stress"][k].astype(float)
        p = None
        if mu_i:  # tau_y = mu(I(p)) p + c rises with p: recover p by bisection
            lo, hi = np.zeros_like(ty), np.maximum(ty - c, 0) / ms + 1e-12
            for _ in range(80):
                p = (lo + hi) / 2
                over = mu_i_yield(gd, p)[0] > ty
                hi, lo = np.where(over, p, hi), np.where(over, lo, p)
            p = (lo + hi) / 2
        tau, dtau = law(gd, ty, p)
        nu = dtau / tau
        keep = (gd > flowing) & (tau / gd < eta_max)  # capped particles (nu = 1) left out
        g, y, q, e = gd[keep], ty[keep], None if p is None else p[keep], 1e-5
        fd = np.log(law(g * np.exp(e), y, q)[0] / law(g * np.exp(-e), y, q)[0]) / (2 * e)
        if keep.any() and np.max(np.abs(fd - nu[keep])) > 1e-4:
            raise RuntimeError(f"{path}: rate sensitivity differs from its finite difference "
                               f"by {np.max(np.abs(fd - nu[keep])):.2g}")
        samples.append(nu[keep])
    return float(np.median(np.concatenate(samples))) if samples else float("nan")


def mass_quantile_x(run, q, dx):
    """x of the bead particle at cumulative mass fraction q (particles sorted by x) in the
    last frame, plus dx/2 (the particle's own extent, as for the front)."""
    f = sphrun.frame(sphrun.series(run)[-1][1])
    k = f.fluid
    x, m = f.x[k], f["mass"][k]
    order = np.argsort(x, kind="stable")
    cum = np.cumsum(m[order]) / m.sum()
    return float(x[order][np.searchsorted(cum, q)] + dx / 2)


def gate_wall(scene):
    """How the gate (the moving wall) meets the beads: free-slip, or the walls' Coulomb friction
    (docs/stability.md, "Wall friction")."""
    gate = [w for w in scene["wall"] if "motion" in w]
    return "free-slip" if gate and gate[0]["free_slip"] else "Coulomb"


TAIL_X = 0.104  # [m]: 1.60a, just behind the edge of the l0/20-l0/40 mu(I) deposits (1.68-1.70a)


def tail_origin(run, dx, lift_until=0.11):
    """(particles, of them from the gate column, their mass fraction, rise) of the bead
    particles ending beyond TAIL_X in the last frame; the gate column is the column of
    particles that touched the gate at t = 0 (initial x within one spacing of l0), and rise
    [m] the highest any of them climbed above its initial height up to `lift_until` s (while
    the gate rises past the column: a gate with friction drags that layer up)."""
    rise, gate_ids, y0 = 0.0, None, None
    for t, ids, pts, _ in frames(run):
        if gate_ids is None:  # the first frame, t = 0: initial heights by id
            gate_ids = ids[pts[:, 0] > l0 - dx]
            y0 = np.full(ids.max() + 1, np.nan)
            y0[ids] = pts[:, 1]
        if t > lift_until:
            break
        g = np.isin(ids, gate_ids)
        rise = max(rise, float(np.max(pts[g, 1] - y0[ids[g]])))
    last = sphrun.frame(sphrun.series(run)[-1][1])
    k = last.fluid
    beyond = k & (last.x > TAIL_X)
    gate = int(np.isin(last["id"][beyond], gate_ids).sum())
    return (int(beyond.sum()), gate, float(last["mass"][beyond].sum() / last["mass"][k].sum()),
            rise)


D_BEAD = 1.15e-3  # [m]: the beads' diameter d


def deposit_thickness(run, step=2.5e-4):
    """(x_d, x_2d, h_max) from the deposit's free surface in the last frame (RUN/surface_final.csv,
    `sedisph-post surface`, its longest line, the deposit's outline): the largest x [m] at
    which the surface is at least one and two bead diameters above the bed (y = 0), on an
    x grid of `step`, and the surface's highest point beyond TAIL_X [m]; None without the file."""
    path = f"{run}/surface_final.csv"
    if not os.path.exists(path):
        return None
    names, t = sphrun.table(path)
    m = t[:, names.index("line")] == 0
    x, y = t[m, names.index("x_m")], t[m, names.index("y_m")]
    bins = np.arange(0.0, x.max() + step, step)
    top = np.full(len(bins), -np.inf)
    np.maximum.at(top, np.clip(((x - bins[0]) / step).astype(int), 0, len(bins) - 1), y)

    def last_at(level):
        k = np.nonzero(top >= level)[0]
        return float(bins[k.max()] + step) if len(k) else float("nan")

    beyond = top[bins >= TAIL_X]
    return last_at(D_BEAD), last_at(2 * D_BEAD), float(max(beyond.max(), 0.0)) if len(beyond) else 0.0


print("# Granular collapse: results" + ("" if walls == "wall_line" else
                                         f" with boundary.wall_continuity = \"{walls}\"") + "\n")
if walls != "wall_line":
    print(f"Every run of the study with `--set boundary.wall_continuity={walls}` (`WALLS={walls} "
          "scripts/granular_study.sh`): the earlier mDBC continuity term, which takes the normal "
          "velocity to vanish at the wall particle and lets front beads sink into the bed "
          "(docs/stability.md, \"Front beads that sank below the wall "
          "line\"). The case's default walls are in [results.md](results.md). A run made before "
          "scene_mu_i.toml's mu_s became tan 22 deg (2026-12-24) keeps the mu_s it was run with "
          "(the mu_s column).\n")
print("Generated by `scripts/granular_study.sh` (do not edit). Run-out L = front position "
      "(`sedisph-post front`, fill fraction 0.5 along the bed), H = height at the back wall, "
      "both at the last frame (0.5 s; 0.4 s for the l0/80 runs but the nonlocal one); stop time: first frame after "
      "which the kinetic energy stays below 1 % of its peak; nu: the median rate sensitivity "
      "d ln(tau)/d ln(gd) of the bead law over the flowing particles (|gd| > 1/s) of the "
      "frames from 0.05 to 0.3 s (0: rate-independent Coulomb friction, 1: Newtonian; "
      "README). Published band for a = 0.6: (L - l0)/l0 = 1.2a (Lube et al. 2005) to 1.8a "
      "(Lajeunesse et al. 2005), i.e. L = 0.091 to 0.110 m, and H = h0.\n")
print("L99: the x behind which 99 % of the bead mass lies in the same frame (the particle at "
      "that cumulative mass, sorted by x, plus dx/2). It is not the experiments' run-out (a "
      "deposit's edge, which L measures): it leaves out the last 1 % of the mass, and shows "
      "whether a change of L with the spacing is in the body of the deposit or in a thin "
      "trail ahead of it (README).\n")
print("| run | dx [mm] | friction law | mu_s, mu_2 | mu0 [Pa s] | m [s] | eta_max [Pa s] | "
      "phi [deg] | rheology_form | pair mean | gate [m/s] | gate wall | L [m] | (L - l0)/(l0 a) | "
      "H/h0 | (L99 - l0)/(l0 a) | stop time [s] | nu | steps | wall time [s] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
tails = []
for run in sorted(glob.glob(f"{out}/*/")):
    name = os.path.basename(run.rstrip("/"))
    if not os.path.exists(f"{run}/summary.json"):  # a run still going, or killed: not a row
        print(f"granular_results: {run} has no summary.json, left out", file=sys.stderr)
        continue
    fr = rows(f"{run}/front.csv")
    s = json.load(open(f"{run}/summary.json"))
    scene = tomllib.load(open(f"{run}/scene.resolved.toml", "rb"))
    ph, phys = scene["phase"][0], scene["physics"]
    log = rows(f"{run}/log.csv")
    ke = np.array([float(r["kinetic_energy"]) for r in log])
    t = np.array([float(r["time"]) for r in log])
    above = np.nonzero(ke >= 0.01 * ke.max())[0]
    stop = t[above[-1] + 1] if above[-1] + 1 < len(t) else float("nan")
    L, H = float(fr[-1]["x_front_m"]), float(fr[-1]["height_back_m"])
    L99 = mass_quantile_x(run, 0.99, scene["discretisation"]["dx"])
    if ph["friction_law"] in ("mu_i", "nonlocal"):
        dx = scene["discretisation"]["dx"]
        tails.append((name, dx, gate_wall(scene), tail_origin(run, dx), deposit_thickness(run)))
    mus = f"{ph['mu_s']:g}, {ph['mu_2']:g}" if ph["friction_law"] in ("mu_i", "nonlocal") else "-"
    # The nonlocal law's stress is not a function of |gd| and p alone: no nu for it.
    nu = "-" if ph["friction_law"] == "nonlocal" else f"{rate_sensitivity(run, ph):.2g}"
    law = ph["friction_law"]
    if law == "nonlocal":
        law += f", A = {ph['nonlocal_amplitude']:g}"
    print(f"| {name} | {1e3 * scene['discretisation']['dx']:.3g} | {law} | "
          f"{mus} | {ph['mu0']:g} | {ph['m']:g} | {ph['eta_max']:g} | {ph['friction_angle']:g} | "
          f"{phys['rheology_form']} | {phys['viscosity_average']} | "
          f"{scene['motion'][0]['velocity'][1]:g} | {gate_wall(scene)} | {L:.4f} | "
          f"{(L - l0) / l0 / a:.2f} | {H / h0:.2f} | {(L99 - l0) / l0 / a:.2f} | {stop:.2f} | "
          f"{nu} | {s['steps']} | {s['wall_seconds']:.0f} |")

# The l0/80 runs take 1-1.5 hours each (--finest); where their folders are not here, their
# rows as measured from 2026-12-21 to 2026-12-24 with the solver of 1b19d14 (every solver
# result since is bitwise the same), marked, so the table keeps the fourth spacing. Their tail rows likewise.
ARCHIVED = {
    "finest_mu0_1.5": ("| finest_mu0_1.5* | 0.662 | mohr_coulomb | - | 1.5 | 50 | 1000 | 22 | morris | "
                       "harmonic | 1 | free-slip | 0.1245 | 2.25 | 0.98 | 1.88 | 0.34 | 0.014 | "
                       "1294563 | 5082 |"),
    "finest_mu_i": ("| finest_mu_i* | 0.662 | mu_i | 0.38, 0.64 | 0.15 | 50 | 1000 | 22 | morris | harmonic | 1 | "
                    "free-slip | 0.1184 | 2.06 | 0.98 | 1.54 | 0.31 | 0.085 | 1294542 | 4302 |"),
    "finest_mu_i_gate_friction": ("| finest_mu_i_gate_friction* | 0.662 | mu_i | 0.38, 0.64 | 0.15 | 50 | 1000 | "
                                  "22 | morris | harmonic | 1 | Coulomb | 0.1208 | 2.13 | 0.98 | "
                                  "1.71 | 0.31 | 0.081 | 1294512 | 4128 |"),
}
archived = [name for name in ARCHIVED
            if walls == "particle" and not os.path.exists(f"{out}/{name}/summary.json")]
for name in archived:
    print(ARCHIVED[name])
if archived:
    print("\n\\* Not re-run here: measured from 2026-12-21 to 2026-12-24 with the solver of "
          "1b19d14 (`scripts/granular_study.sh --finest`) and the measures of the rows above, "
          "with the mu(I) parameters of Jop et al.'s beads (mu_s = 0.38) the case had then.")

print(f"\nThe tail of the mu(I) runs: bead particles that end beyond x = {TAIL_X} m (1.60a, just "
      "behind the edge of the l0/20 to l0/40 deposits), and how many of them started in the column of "
      "particles touching the gate; and how high that column was carried up while the gate rose "
      "past it; and how thick the deposit's front part is: how far out the deposit's free "
      "surface (`sedisph-post surface`, last frame) stays at least one and two bead diameters "
      "d = 1.15 mm above the bed, as (x - l0)/(l0 a) like L, and its highest point beyond "
      f"{TAIL_X} m, in d (README, \"The l0/80 tail\"; -: not measured on the archived run).\n")
print("| run | dx [mm] | gate wall | particles beyond | of them from the gate column | "
      "mass fraction | highest rise of the gate column to 0.11 s [mm] | surface >= d to | "
      "surface >= 2d to | highest beyond [d] |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name, dx, wall, (n, gate, frac, rise), thick in tails:
    th = ("| - | - | -" if thick is None else
          f"| {(thick[0] - l0) / l0 / a:.2f} | {(thick[1] - l0) / l0 / a:.2f} | {thick[2] / D_BEAD:.2f}")
    print(f"| {name} | {1e3 * dx:.3g} | {wall} | {n} | {gate} | {100 * frac:.2f} % | "
          f"{1e3 * rise:.2f} {th} |")
ARCHIVED_TAILS = {
    "finest_mu_i": "| finest_mu_i* | 0.662 | free-slip | 31 | 24 | 0.81 % | - | - | - | - |",
    "finest_mu_i_gate_friction": ("| finest_mu_i_gate_friction* | 0.662 | Coulomb | 46 | 21 | "
                                  "1.20 % | 11.03 | - | - | - |"),
}
for name in archived:
    if name in ARCHIVED_TAILS:
        print(ARCHIVED_TAILS[name])

# The deposits' front parts: final free surfaces of the mu(I) runs at each spacing.
prof = [(name, dx, wall) for name, dx, wall, _, thick in tails
        if thick is not None and name.split("_", 1)[1] in ("mu_i", "mu_i_gate_friction", "nonlocal")]
if prof:
    fig, ax = plt.subplots(figsize=(8, 3.0))
    spacings = sorted({dx for _, dx, _ in prof}, reverse=True)
    colours = dict(zip(spacings, ["tab:blue", "tab:orange", "tab:green", "tab:red"]))
    for name, dx, wall in sorted(prof, key=lambda p: (-p[1], p[2])):
        names, t = sphrun.table(f"{out}/{name}/surface_final.csv")
        m = t[:, names.index("line")] == 0
        ax.plot(1e3 * t[m, names.index("x_m")], 1e3 * t[m, names.index("y_m")], lw=1,
                color=colours[dx],
                ls="-." if "nonlocal" in name else "-" if wall == "free-slip" else "--",
                label=f"l0/{l0 / dx:.0f}, {wall} gate" + (", nonlocal" if "nonlocal" in name else ""))
    for k in (1, 2):
        ax.axhline(1e3 * k * D_BEAD, color="0.4", ls=":", lw=0.8)
    ax.axvline(1e3 * l0 * (1 + 1.8 * a), color="k", lw=0.8)
    ax.text(1e3 * l0 * (1 + 1.8 * a) + 0.5, 5, "1.8a", fontsize=8)
    ax.set_xlim(60, 1e3 * max(0.125, l0 * (1 + 2.2 * a)))
    ax.set_ylim(-0.5, 12)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("mu(I) and nonlocal deposits, last frame: the front part (dotted: d and 2d above the bed)",
                 fontsize=9)
    ax.legend(fontsize=7, ncol=2, loc="upper right")
    fig.tight_layout()
    fig.savefig(f"docs/figures/granular_tail_profiles{suffix}.png", dpi=110)
    plt.close(fig)
    print(f"\n![deposit fronts](../../docs/figures/granular_tail_profiles{suffix}.png)\n\n"
          "*The deposits' free surfaces near the front, last frame (`sedisph-post surface`), "
          "mu(I) runs at each spacing here; solid: free-slip gate (the case), dashed: Coulomb gate, "
          "dash-dotted: the nonlocal law (free-slip gate).*")

# Static core: initial positions coloured by the largest speed each particle reached.
best = "fine" if os.path.exists(f"{out}/fine/summary.json") else "coarse"
vmax, x0, last = None, None, None
for t, ids, x, sp in frames(f"{out}/{best}"):
    if vmax is None:
        vmax, x0 = np.zeros(ids.max() + 1), np.zeros((ids.max() + 1, 2))
        x0[ids] = x[:, :2]
    vmax[ids] = np.maximum(vmax[ids], sp)
    last = (t, x)
fig, ax = plt.subplots(figsize=(7, 2.8))
m = vmax > 0
sc = ax.scatter(x0[m, 0], x0[m, 1], c=np.log10(np.maximum(vmax[m], 1e-4)), s=6, cmap="viridis")
static = m & (vmax < 0.01)
ax.scatter(x0[static, 0], x0[static, 1], s=8, facecolors="none", edgecolors="r", lw=0.5,
           label="never faster than 1 cm/s")
ax.plot(last[1][:, 0], last[1][:, 1], ".", color="0.6", ms=1.5, label=f"deposit at t = {last[0]:.2f} s")
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
fig.colorbar(sc, ax=ax, label="log10 max speed [m/s]")
ax.legend(fontsize=7, loc="upper right")
ax.set_title(f"static core ({best}): initial positions coloured by the largest speed reached",
             fontsize=8)
fig.tight_layout()
fig.savefig(f"docs/figures/granular_static_core{suffix}.png", dpi=120)
print(f"\n![static core](../../docs/figures/granular_static_core{suffix}.png)\n\n"
      f"{static.sum()} of {m.sum()} bead particles ({best} run) never exceed 1 cm/s.")

# Velocity maps (u, v, |V|) at 0.1 s and 0.2 s from `sedisph-post field` (the paper shows
# such maps for its cases), where the field CSVs exist.
fields = [(t, f"{out}/coarse/field_{t}.csv") for t in ("0.1", "0.2")]
fields = [(t, p) for t, p in fields if os.path.exists(p)]
if fields:
    fig, axes = plt.subplots(len(fields), 3, figsize=(11, 1.9 * len(fields)), squeeze=False)
    for row, (t, path) in enumerate(fields):
        data = rows(path)
        x = np.array([float(r["x_m"]) for r in data])
        y = np.array([float(r["y_m"]) for r in data])
        frac = np.array([float(r["fraction_beads"]) for r in data])
        nx, ny = len(np.unique(x)), len(np.unique(y))
        for col, (key, label) in enumerate([("u_m_s", "u"), ("v_m_s", "v"), ("speed_m_s", "|V|")]):
            v = np.array([float(r[key]) for r in data])
            v[frac < 0.5] = np.nan
            ax = axes[row][col]
            im = ax.imshow(v.reshape(ny, nx), origin="lower", aspect="equal", cmap="viridis",
                           extent=[x.min(), x.max(), y.min(), y.max()])
            ax.set_title(f"{label} [m/s], t = {t} s", fontsize=8)
            ax.tick_params(labelsize=6)
            fig.colorbar(im, ax=ax, shrink=0.8).ax.tick_params(labelsize=6)
    fig.tight_layout()
    fig.savefig(f"docs/figures/granular_velocity{suffix}.png", dpi=110)
    print(f"\n![velocity maps](../../docs/figures/granular_velocity{suffix}.png)\n\n"
          "u, v and |V| at 0.1 s and 0.2 s (`sedisph-post field --grid 0.001`, coarse run), "
          "where the bead fraction is above 0.5.")
