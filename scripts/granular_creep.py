"""How fast a granular column answers the gate's opening: the beads' median strain rate
|gd|, fluidity g (nonlocal law) and speed |v| in the frame at t (default 0.01 s, when the
gate has risen 10 mm of the column's 31.8 mm), and the median downward speed of the beads
within 13 mm of the gate (x >= 40 mm; the column ends at l0 = 53 mm), one row per run.

    /usr/bin/python3 scripts/granular_creep.py [--time T] RUN...

cases/granular_collapse_lajeunesse/README.md ("A resolved length") reads these rows: how
fast the column gives after the gate opens is what moves with the spacing.
"""
import argparse
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sphrun  # noqa: E402


FACE_X = 0.040  # [m]: the beads within 13 mm of the gate's side of the column


def creep(run, t):
    """(frame time, median |gd| [1/s], median g [1/s] or None, median |v| [m/s], median
    -v_y of the beads at x >= FACE_X [m/s]) of the fluid particles in run's frame nearest t."""
    f = sphrun.frame_at(run, t)
    m = f.fluid
    g = float(np.median(f["fluidity"][m])) if "fluidity" in f else None
    vx, vy = f["velocity"][m, 0], f["velocity"][m, 1]
    face = f.x[m] >= FACE_X
    return (f.t, float(np.median(np.abs(f["strain_rate"][m]))), g,
            float(np.median(np.hypot(vx, vy))), float(np.median(-vy[face])))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--time", type=float, default=0.01, help="frame time [s] (default 0.01)")
    ap.add_argument("runs", nargs="+", help="run folders (sedisph run -o)")
    a = ap.parse_args()
    print("| run | dx [mm] | frame [s] | median abs(gd) [1/s] | median g [1/s] | median speed [mm/s] "
          "| median downward speed, x >= 40 mm [mm/s] |")
    print("|---|---|---|---|---|---|---|")
    for run in a.runs:
        with open(os.path.join(run, "scene.resolved.toml"), "rb") as f:
            dx = tomllib.load(f)["discretisation"]["dx"]
        t, gd, g, v, down = creep(run, a.time)
        print(f"| {run} | {1e3 * dx:.3g} | {t:g} | {gd:.3g} | {'-' if g is None else '%.3g' % g} "
              f"| {1e3 * v:.3g} | {1e3 * down:.3g} |")


if __name__ == "__main__":
    main()
