#!/usr/bin/env bash
# ctest "regression: mDBC walls keep a sliding block's thin edge out of the wall": the
# 44-bead block of docs/stability.md, setup (a) (the mu(I) granular scene at dx = 2.5 mm,
# its geometry replaced by --set: a 45-degree slope onto a bed, the block released near its
# top), run to 0.5 s with the default boundary.wall_continuity ("wall_line"). Asserted: over
# every frame, no bead centre is below the wall line (signed distance from the
# slope-and-bed polyline > 0). A bead resting on a wall sits at 0.5 dx; measured: lowest
# +0.132 dx (2026-12-24, the case's mu_s = 0.404; +0.225 dx when the wall_line term acted at
# every distance, not only inside dx/2); with wall_continuity = "particle", the earlier
# formulation, the same block goes to -0.47 dx (-0.36 dx with mu_s = 0.38), the known
# limitation the default is for. The threshold is the wall line itself: a centre below it
# is inside the wall's particles' half-row, which no physical reading allows.
# Usage: wall_line_continuity.sh SEDISPH SOURCE_DIR WORK_DIR
set -euo pipefail
SEDISPH=$1
SRC=$2
WORK=$3
PY=/usr/bin/python3
if ! $PY -c "import numpy, vtkmodules" 2> /dev/null; then
    echo "SKIPPED: /usr/bin/python3 has no numpy or vtk"
    exit 0
fi
rm -rf "$WORK"
mkdir -p "$WORK"
"$SEDISPH" run "$SRC/cases/granular_collapse_lajeunesse/scene_mu_i.toml" -o "$WORK/run" -q \
    --set discretisation.dx=0.0025 --set time.end=0.5 --set time.output_interval=0.01 \
    --set "domain.max=[0.30, 0.15]" \
    --set "wall[0].points=[[0.0, 0.1], [0.1, 0.0], [0.29, 0.0]]" \
    --set "wall[1].points=[[0.289, 0.0], [0.289, 0.045]]" \
    --set "fluid[0].box_min=[0.0, 0.08]" --set "fluid[0].box_max=[0.025, 0.1]" \
    --set 'output.fields=["velocity","pressure","density","mass","kind","id"]'
PYTHONPATH="$SRC/scripts" $PY - "$WORK/run" << 'PY'
import sys

import numpy as np

import sphrun

run = sys.argv[1]
dx = 0.0025
wall = np.array([[0.0, 0.1], [0.1, 0.0], [0.29, 0.0]])


def signed_distance(p):
    """Signed distance of points p (N x 2) from the wall polyline, positive on the fluid side
    (the left of its direction), taken on the segment nearest to each point."""
    best = np.full(len(p), np.inf)
    signed = np.zeros(len(p))
    for a, b in zip(wall[:-1], wall[1:]):
        t = b - a
        length = np.hypot(*t)
        u = t / length
        n = np.array([-u[1], u[0]])
        s = np.clip((p - a) @ u, 0, length)
        near = a + s[:, None] * u
        d = np.hypot(*(p - near).T)
        take = d < best
        best[take] = d[take]
        signed[take] = ((p - a) @ n)[take]
    return signed


lowest, at = np.inf, None
frames = sphrun.series(run)
for t, path in frames:
    f = sphrun.frame(path)
    d = signed_distance(f.points[f.fluid][:, :2]) / dx
    if d.min() < lowest:
        lowest, at = float(d.min()), t
print("lowest bead centre over %d frames: %+.3f dx from the wall line (t = %.2f s)" % (len(frames), lowest, at))
if len(frames) < 40:
    sys.exit("FAIL: the run wrote %d frames, fewer than 40 (0.5 s at 0.01 s is 51)" % len(frames))
if lowest <= 0:
    sys.exit("FAIL: a bead centre went below the wall line")
print("PASS")
PY
