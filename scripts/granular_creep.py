"""How fast a granular column creeps before it gives: the beads' median strain rate |gd|,
fluidity g (nonlocal law) and speed |v| in the frame at t (default 0.01 s, when the gate
has risen 10 mm of the column's 31.8 mm), one row per run folder.

    /usr/bin/python3 scripts/granular_creep.py [--time T] RUN...

cases/granular_collapse_lajeunesse/README.md ("A resolved length") reads these rows: in a
column at rest the deviatoric stress, and so |gd|, vanish, so a creep that falls with dx
is the discretisation's, and it is what seeds the nonlocal law's fluidity.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sphrun  # noqa: E402


def creep(run, t):
    """(frame time, median |gd| [1/s], median g [1/s] or None, median |v| [m/s]) of the
    fluid particles in run's frame nearest t."""
    f = sphrun.frame_at(run, t)
    m = f.fluid
    g = float(np.median(f["fluidity"][m])) if "fluidity" in f else None
    v = np.hypot(f["velocity"][m, 0], f["velocity"][m, 1])
    return f.t, float(np.median(np.abs(f["strain_rate"][m]))), g, float(np.median(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--time", type=float, default=0.01, help="frame time [s] (default 0.01)")
    ap.add_argument("runs", nargs="+", help="run folders (sedisph run -o)")
    a = ap.parse_args()
    print("| run | dx [mm] | frame [s] | median abs(gd) [1/s] | median g [1/s] | median speed [mm/s] |")
    print("|---|---|---|---|---|---|")
    for run in a.runs:
        dx = None
        for line in open(os.path.join(run, "scene.resolved.toml")):
            if line.strip().startswith("dx ="):
                dx = float(line.split("=")[1].split("#")[0])
                break
        t, gd, g, v = creep(run, a.time)
        print(f"| {run} | {1e3 * dx:.3g} | {t:g} | {gd:.3g} | {'-' if g is None else '%.3g' % g} "
              f"| {1e3 * v:.3g} |")


if __name__ == "__main__":
    main()
