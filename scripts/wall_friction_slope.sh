#!/usr/bin/env bash
# The frictional slope of `regression: frictional slope` (tests/test_regression.cpp):
# cases/static_slope_hbp as a purely frictional layer, phi = 40 deg inside, on an infinite
# 30-degree slope (H = 0.16 m, dx = 0.02 m, 1 s, one thread), once per bed friction angle
# delta. Prints the bottom and top rows' mean displacement along the slope after 1 s, in
# spacings; Coulomb says the layer slips on the bed where sin(delta) < tan 30 = 0.577
# (delta < 35.3 deg). docs/stability.md, "Wall friction".
#   scripts/wall_friction_slope.sh [DELTA ...]     (default: 15 20 22.5 25 30 34 38)
# SETS="--set key=value ..." adds settings (e.g. the case's Bingham mu0 = 10 Pa s, which
# drags a slipping layer too: SETS="--set phase[0].mu0=0.1").
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin
OUT=${OUT:-runs/wall_friction_slope}
deltas=("$@")
[[ ${#deltas[@]} -gt 0 ]] || deltas=(15 20 22.5 25 30 34 38)
mkdir -p "$OUT"
g=$(/usr/bin/python3 -c "import math; t = math.radians(30); print(f'[{9.81 * math.sin(t)},{-9.81 * math.cos(t)}]')")
echo "delta_deg,sin_delta,bottom_row_dx,top_row_dx"
for d in "${deltas[@]}"; do
    $BIN/sedisph run cases/static_slope_hbp/scene.toml -o "$OUT/delta_$d" --overwrite -q \
        --threads 1 --set "physics.gravity=$g" --set "phase[0].cohesion=0.0" \
        --set "phase[0].friction_angle=40.0" --set "phase[0].bed_friction_angle=$d" \
        --set "phase[0].m=1000.0" --set "phase[0].eta_max=20000.0" \
        --set "phase[0].max_speed=2.0" --set discretisation.dx=0.02 \
        --set "domain.min=[0.0,-0.1]" --set "domain.max=[0.24,0.4]" \
        --set "fluid[0].box_max=[0.24,0.16]" --set "wall[0].points=[[0.0,0.0],[0.24,0.0]]" \
        --set time.end=1.0 --set time.output_interval=0.01 ${SETS:-}
    /usr/bin/python3 - "$OUT/delta_$d" "$d" << 'PY'
import math, sys
sys.path.insert(0, "scripts")
import numpy as np
import sphrun
run, d = sys.argv[1], float(sys.argv[2])
dx, L = 0.02, 0.24  # spacing, periodic length
series = sphrun.series(run)
f0 = sphrun.frame(series[0][1])
order0 = np.argsort(f0["id"][f0.fluid])
prev = f0.x[f0.fluid][order0]
disp = np.zeros_like(prev)
for _, path in series[1:]:
    f = sphrun.frame(path)
    x = f.x[f.fluid][np.argsort(f["id"][f.fluid])]
    step = (x - prev + L / 2) % L - L / 2  # unwrap: a frame moves a particle < L/2
    disp += step
    prev = x
y = f.y[f.fluid][np.argsort(f["id"][f.fluid])]
bottom, top = disp[y < 1.5 * dx].mean() / dx, disp[y > 0.16 - 1.5 * dx].mean() / dx
print(f"{d:g},{math.sin(math.radians(d)):.3f},{bottom:.2f},{top:.2f}")
PY
done
