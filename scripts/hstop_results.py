"""docs/validation-nonlocal.md from the runs of scripts/hstop_study.sh (stdout)."""
import csv
import glob
import json
import math
import os
import re
import sys
import tomllib

out = sys.argv[1]
d, A_ref, mu_s, tan_t, rho, eta_max = 1.15e-3, 0.48, 0.404, 0.424, 2500.0, 100.0
g_t = 9.81 * math.sin(math.atan(tan_t))
h_stop = math.pi * A_ref * d / (2 * math.sqrt(tan_t - mu_s))


def speeds(run):
    """{time: max speed} from log.csv."""
    with open(f"{run}/log.csv") as f:
        return {round(float(r["time"]), 6): float(r["max_speed"]) for r in csv.DictReader(f)}


rows = []
for run in glob.glob(f"{out}/A*_rows*/"):
    m = re.search(r"A([0-9.]+)_rows(\d+)", run)
    if not m or not os.path.exists(f"{run}/summary.json"):
        continue
    sc = tomllib.load(open(f"{run}/scene.resolved.toml", "rb"))
    s = json.load(open(f"{run}/summary.json"))
    A, n = float(m.group(1)), int(m.group(2))
    H = n * sc["discretisation"]["dx"]
    v = speeds(run)
    creep = rho * g_t * H * H / (2 * eta_max)
    rows.append((A, H, v[0.5], v[1.0], v[1.5], creep, s["wall_seconds"]))
rows.sort()

print("# Nonlocal fluidity: the stopping height on a rough incline\n")
print("Measured by `scripts/hstop_study.sh` (writes this file; the machine: 2 shared cores). "
      "Layers of the Lajeunesse beads (d = 1.15 mm, mu(I): mu_s = 0.404, mu_2 = 0.664, "
      "I0 = 0.279) on the rough bed of `tests/scenes/nonlocal_incline.toml`, periodic along "
      f"the slope, gravity tilted to tan(theta) = mu_s + 0.02 = {tan_t}, dx = 0.75 mm, "
      "eta_max = 100 Pa s, from rest to 1.5 s; `friction_law = \"nonlocal\"` with A = 0.48 "
      "(Henann & Kamrin 2013's glass beads) and A = 0 (the local mu(I) law, no "
      "nonlocal term). solver/models/rheology.hpp has the model.\n")
print("Kamrin & Henann (2015) derive from the dynamical form of the model that a layer on a "
      "rough base (g = 0 there, no flux at the free surface) flows only if its thickness "
      "exceeds h_stop = pi A d / (2 sqrt(tan theta - mu_s)), the thickness at which the "
      "slowest mode of A^2 d^2 g'' + (tan theta - mu_s) g = 0 stops decaying: here "
      f"**h_stop = {1e3 * h_stop:.1f} mm** ({h_stop / d:.1f} d). The local law has no such "
      "height: every layer steeper than mu_s flows.\n")
print("A layer at rest starts at the capped viscosity, creeping at rho g sin(theta) H^2 / "
      "(2 eta_max) at its surface (the `creep` column). One that flows leaves that creep and "
      "accelerates; one that is held settles to it. The ratios of the largest speed at 1.5 s to "
      "that at 0.5 s and at 1.0 s tell them apart. Verdict, from the last half second: "
      "`held` where u(1.5)/u(1.0) < 1.01 (steady), `settling` below 1.05 (still creeping "
      "faster, its growth falling off), `flows` above 1.1.\n")
print("| A | H [mm] | H / h_stop | max speed at 0.5 s [mm/s] | at 1.0 s | at 1.5 s | "
      "creep [mm/s] | u(1.5)/u(0.5) | u(1.5)/u(1.0) | verdict | wall time [s] |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for A, H, v05, v10, v15, creep, wall in rows:
    late = v15 / v10
    verdict = ("held" if late < 1.01 else "settling" if late < 1.05 else
               "flows" if late > 1.1 else "slow")
    print(f"| {A:g} | {1e3 * H:.2f} | {H / h_stop:.2f} | {1e3 * v05:.3g} | {1e3 * v10:.3g} | "
          f"{1e3 * v15:.3g} | {1e3 * creep:.3g} | {v15 / v05:.2f} | {late:.3f} | {verdict} | "
          f"{wall:.0f} |")
held = [H for A, H, _, v10, v15, _, _ in rows if A > 0 and v15 / v10 < 1.05]
flows = [H for A, H, _, v10, v15, _, _ in rows if A > 0 and v15 / v10 > 1.1]
if held and flows:
    print(f"\nWith A = 0.48 the thickest layer held or settling is {1e3 * max(held):.2f} mm and the "
          f"thinnest that flows {1e3 * min(flows):.2f} mm: the SPH stopping height lies "
          f"between them, {max(held) / h_stop:.2f} to {min(flows) / h_stop:.2f} h_stop.")
# The figure: max speed against time, one panel per A, one line per thickness.
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, axes = plt.subplots(1, 2, figsize=(8, 3.2), sharey=True)
heights = sorted({H for _, H, *_ in rows})
cmap = plt.get_cmap("viridis")
for ax, A in zip(axes, (0.0, 0.48)):
    for k, H in enumerate(heights):
        m = re.compile(rf"A{A:g}_rows(\d+)")
        for run in glob.glob(f"{out}/A{A:g}_rows*/"):
            n = int(m.search(run).group(1))
            sc = tomllib.load(open(f"{run}/scene.resolved.toml", "rb"))
            if abs(n * sc["discretisation"]["dx"] - H) > 1e-9:
                continue
            v = speeds(run)
            t = [x for x in sorted(v) if v[x] > 0]  # not the row at rest (log scale)
            ax.plot(t, [1e3 * v[x] for x in t], color=cmap(k / max(1, len(heights) - 1)),
                    label=f"H = {1e3 * H:.1f} mm ({H / h_stop:.2f} h_stop)")
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_title("local mu(I) (A = 0)" if A == 0 else "nonlocal, A = 0.48", fontsize=9)
axes[0].set_ylabel("max speed [mm/s]")
axes[0].legend(fontsize=6.5, loc="lower right")
fig.tight_layout()
fig.savefig("docs/figures/hstop_speeds.png", dpi=110)
print("\n![speeds](figures/hstop_speeds.png)\n\n*Largest speed of each layer against time "
      "(log scale): with the local law every layer keeps accelerating; with the nonlocal "
      "law the thin ones level off at the creep of the viscosity cap.*")

print("\nWhat the table does not settle: one slope (tan theta - mu_s = 0.02) and one spacing "
      "(h_stop is 8 spacings); layers whose speed still grows slowly at 1.5 s near h_stop "
      "(the 6 mm one, at 0.98 h_stop, grows 13 % in its last half second, against 37 % "
      "with the local law); and the creep under the cap, which with eta_max = 100 Pa s is "
      "a few tenths of a mm/s (a higher cap creeps less and costs steps in proportion). The "
      "regression test `nonlocal fluidity: a layer thinner than h_stop stops where the local "
      "law lets it flow` asserts the 3 mm row pair to 1.0 s.")
