"""The hump measure of the submerged landslide (scripts/heinrich_results.py humps(), used
by results.md and humps.md) on synthetic gravel-water interfaces whose answer is known by
construction, over the case's slope y = 1.6 - x (dx = 0.02 m, so the prominence threshold
is 1.5 dx = 0.03 m):

  * one smooth mound, 0.4 m high, gives 1 hump at its top;
  * two mounds 0.4 m apart, the lower top 0.10 m above the saddle between them, give 2,
    at both tops;
  * the same with the lower top 0.02 m above the saddle (under the threshold) gives 1;
  * one mound plus a closed contour 0.3 m up in the water (a cluster of grains a lifted
    gate carried up; it spans more than 3 dx) gives 1: it is not on the sediment surface;
  * one mound plus a contour of a single grain resting on the slope (spanning < 3 dx)
    gives 1.

Usage: /usr/bin/python3 humps_check.py SOURCE_DIR
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "scripts"))
import heinrich_results as H  # noqa: E402

DX = 0.02


def surface(height, line=0, x0=0.3, x1=1.5, n=600):
    """An interface line 'line' at height(x) above the slope/bed, sampled densely."""
    pts = []
    for k in range(n + 1):
        x = x0 + (x1 - x0) * k / n
        pts.append((line, x, float(H.bed(x)) + height(x)))
    return pts


def mound(c, h, w):
    return lambda x: h * math.exp(-((x - c) / w) ** 2)


def ring(line, cx, cy, r, n=40):
    return [(line, cx + r * math.cos(2 * math.pi * k / n), cy + r * math.sin(2 * math.pi * k / n))
            for k in range(n)]


failures = []


def check(name, pts, want_n, want_x=()):
    n, info = H.humps(pts, DX)
    xs = [p[0] for p in info[2]] if info else []
    ok = n == want_n and all(any(abs(x - w) <= 2 * DX for x in xs) for w in want_x)
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {n} hump(s) at {[round(x, 2) for x in xs]}, "
          f"expected {want_n} at {list(want_x)}")
    if not ok:
        failures.append(name)


one = mound(0.9, 0.4, 0.15)
check("one mound", surface(one), 1, (0.9,))


def two(dip):
    """Tops 0.40 m at x = 0.8 and 0.38 m at 1.2, straight down to a saddle 'dip' below the
    lower top at x = 1.0, Gaussian flanks outside: the lower top's prominence is 'dip'."""
    def h(x):
        if x < 0.8:
            return mound(0.8, 0.40, 0.15)(x)
        if x > 1.2:
            return mound(1.2, 0.38, 0.15)(x)
        lo = 0.38 - dip
        return 0.40 + (lo - 0.40) * (x - 0.8) / 0.2 if x <= 1.0 else lo + (0.38 - lo) * (x - 1.0) / 0.2
    return h


check("two mounds, 0.10 m dip", surface(two(0.10)), 2, (0.8, 1.2))
check("two mounds, 0.02 m dip (below 1.5 dx)", surface(two(0.02)), 1)
cluster = ring(1, 0.6, float(H.bed(0.6)) + 0.3 + one(0.6), 0.04)  # 0.08 m across, 0.3 m up
check("one mound and a cluster in the water", surface(one) + cluster, 1, (0.9,))
grain = ring(2, 1.35, float(H.bed(1.35)) + 0.012, 0.01)  # one grain resting on the slope
check("one mound and a grain on the slope", surface(one) + grain, 1, (0.9,))
if failures:
    sys.exit(f"humps_check: {len(failures)} case(s) failed: {', '.join(failures)}")
print("humps_check: all cases passed")
