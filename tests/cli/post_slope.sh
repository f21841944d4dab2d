#!/usr/bin/env bash
# A slide down a slope through `sedisph-post front` (tests/scenes/subaerial_slide.toml: soil
# on a 45-degree slope y = 1.6 - x sliding into a reservoir, dx = 0.02 m, to 0.8 s). The
# front is measured along the slope:
#  - the bed it reports is the slope under it, within half a spacing;
#  - while the slide runs as one body (to 0.6 s), against the slow, obvious measure, the
#    largest x of a soil particle within 2 dx of the slope, it is never more than a spacing
#    behind (the 0.5 fill level lies half a spacing beyond a full layer's last particle) nor
#    3 spacings ahead (its band reaches 2h = 3 dx above the bed, so grains further off the
#    slope than the raw measure's 2 dx count; measured: +0.3 to +2.1 dx);
#  - it never steps back by more than 1.5 spacings (once the nose mixes with the water,
#    after 0.6 s, the raw measure itself jumps by several spacings either way).
# A level bed through the slide's lowest particle, as before, put the front 5 to 15
# spacings ahead of the toe and stepped it back by 5.
set -euo pipefail
bin=$1 post=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$bin" run "$src/tests/scenes/subaerial_slide.toml" -o "$work/run" -q \
    --set discretisation.dx=0.02 --set time.end=0.8 --set time.output_interval=0.1
"$post" -q front "$work/run" --phase soil -o "$work/front.csv"
/usr/bin/python3 - "$src/scripts" "$work/run" "$work/front.csv" << 'PY'
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import sphrun
dx = 0.02
names, rows = sphrun.table(sys.argv[3])
col = {n: i for i, n in enumerate(names)}
frames = sphrun.series(sys.argv[2])
assert len(frames) == len(rows) == 9, (len(frames), len(rows))
previous = -1.0
for (t, path), r in zip(frames, rows):
    f = sphrun.frame(path)
    soil = f.fluid & (f["phase"] == 1)
    dist = np.where(f.x < 1.6, (f.x + f.y - 1.6) / np.sqrt(2), f.y)  # to the slope or bed
    raw = f.x[soil & (dist < 2 * dx)].max()
    x, yb = r[col["x_front_m"]], r[col["y_bed_m"]]
    print(f"t = {t:.1f} s: front {x:.3f} m, lowest grains to {raw:.3f} m ({(x - raw) / dx:+.1f} dx), bed {yb:.3f} m")
    assert abs(yb - (1.6 - x)) < 0.5 * dx, "bed is not the slope under the front"
    if t <= 0.6 + 1e-9:
        assert -1.0 * dx <= x - raw <= 3.0 * dx, "front off the slide's toe"
    assert x >= previous - 1.5 * dx, "front stepped back"
    previous = x
PY
echo "front along the slope OK"
