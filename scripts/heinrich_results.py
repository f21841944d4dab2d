#!/usr/bin/env python3
"""Tables and figures of cases/submerged_landslide_heinrich from its run folders.

Usage: heinrich_results.py OUT_DIR RUN [RUN ...]   (RUN: a folder name under OUT_DIR)
Writes Markdown to standard output and PNG figures to docs/figures/. The first RUN is
the reference one (the figures and the detailed tables); every RUN enters the
resolution table. Each RUN folder holds the run (run.pvd, frames/, summary.json) and
the sedisph-post outputs of scripts/heinrich_study.sh: surface.csv (water free surface)
and interface.csv (gravel-water interface), both for every frame.

Definitions (the case README repeats them):
  eta(x)      water surface elevation above the still level 1.6 m: the highest vertex of
              the water surface polylines in each x bin of width dx;
  trough      min eta over the tank, and its x; crest: max eta ahead of the trough;
  slide front the largest x of a gravel particle within 2 dx of the slope or bed (the
              toe; grains thrown up into the water do not count);
  slide speed the speed of the gravel's centre of mass;
  stop time   the first time after the speed peak at which the centre-of-mass speed is
              below 5 % of its peak and stays below it;
  repose heap the deposit of least run-out a material of friction angle phi can form from
              the gravel's area A (sum of m/rho0): a triangle between the 45-degree slope,
              the bed and a surface at phi through the foot's corner region. Height H on
              the slope from A = H^2 (cot phi - cot 45)/2; toe H (cot phi - 1) beyond the
              foot; centre of mass H (cot phi - 2)/3 beyond it. Any deposit whose surface
              is nowhere steeper than phi reaches at least that toe.
"""
import json
import math
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import sphrun  # noqa: E402

STILL = 1.6  # still-water level [m]
SLOPE_TOP = (0.0, 1.6)  # the slope is y = 1.6 - x for 0 <= x <= 1.6, then the bed y = 0
FOOT_X = 1.6
TOE = (0.75, 0.85)  # the wedge's lowest point at t = 0


def bed(x):
    return np.maximum(1.6 - x, 0.0)


def frames(run):
    return sphrun.series(run)


def read(path):
    f = sphrun.frame(path)
    return f.x, f.y, f["velocity"], f["phase"], f["kind"], f["mass"], f["id"]


def read_lines(path):
    by_t = {}
    for r in sphrun.rows(path):
        by_t.setdefault(float(r["time_s"]), []).append(
            (int(r["line"]), float(r["x_m"]), float(r["y_m"])))
    return by_t


def elevation(points, dx, x0=0.0, x1=4.0):
    """eta(x) on bins of width dx from surface polyline vertices."""
    nb = int(round((x1 - x0) / dx))
    eta = np.full(nb, np.nan)
    for _, x, y in points:
        b = int((x - x0) / dx)
        if 0 <= b < nb and (np.isnan(eta[b]) or y > eta[b]):
            eta[b] = y
    xc = x0 + (np.arange(nb) + 0.5) * dx
    return xc, eta - STILL


def nearest(series, t):
    return min(series, key=lambda tt: abs(tt - t))


def analyse(run):
    summ = json.load(open(os.path.join(run, "summary.json")))
    fr = frames(run)
    x, y, v, ph, kind, m, pid = read(fr[0][1])
    dx = float(summ.get("dx", 0)) if "dx" in summ else None
    if not dx:
        # spacing from the lattice: the smallest distinct x step of the fluid at t = 0
        xs = np.unique(np.round(x[kind == 0], 6))
        dx = float(np.min(np.diff(xs)))
    g0 = (kind == 0) & (ph == 1)
    # Toe and top groups of the wedge at t = 0 (for "motion starts at the toe").
    ids0 = pid[g0]
    ys0 = y[g0]
    toe_ids = set(ids0[ys0 < np.percentile(ys0, 20)])
    top_ids = set(ids0[ys0 > np.percentile(ys0, 80)])
    start = {i: (a, b) for i, a, b in zip(pid[g0], x[g0], y[g0])}
    # along-slope coordinate, downslope positive, from the wedge's top corner (0.1, 1.5)
    s_of = {i: ((a - 0.1) - (b - 1.5)) / math.sqrt(2) for i, (a, b) in start.items()}
    s_all = float(np.mean(list(s_of.values())))
    rows = []
    for t, f in fr:
        x, y, v, ph, kind, m, pid = read(f)
        g = (kind == 0) & (ph == 1)
        near_bed = g & (y - bed(x) < 2 * dx + 0.5 * dx * math.sqrt(2))
        front = float(x[near_bed].max()) if near_bed.any() else float("nan")
        mg = m[g]
        vcm = (v[g] * mg[:, None]).sum(0) / mg.sum()
        disp = {}
        for i, a, b in zip(pid[g], x[g], y[g]):
            if i in start:
                disp[i] = math.hypot(a - start[i][0], b - start[i][1])
        toe = np.mean([disp[i] for i in toe_ids if i in disp])
        top = np.mean([disp[i] for i in top_ids if i in disp])
        sp = np.hypot(v[g, 0], v[g, 1])
        fast = pid[g][sp >= np.percentile(sp, 80)]
        s_fast = float(np.mean([s_of[i] for i in fast if i in s_of]))
        rows.append(dict(t=t, front=front, speed=float(np.hypot(vcm[0], vcm[1])), toe=toe, top=top,
                         s_fast=s_fast, s_all=s_all,
                         vmax=float(np.hypot(v[g, 0], v[g, 1]).max())))
    surf = read_lines(os.path.join(run, "surface.csv"))
    iface = read_lines(os.path.join(run, "interface.csv"))
    waves = []
    for t in sorted(surf):
        xc, eta = elevation(surf[t], dx)
        ok = ~np.isnan(eta)
        k = np.nanargmin(eta)
        ahead = ok & (xc > xc[k])
        kc = np.where(ahead)[0][np.argmax(eta[ahead])] if ahead.any() else k
        waves.append(dict(t=t, trough=float(eta[k]), x_trough=float(xc[k]), crest=float(eta[kc]),
                          x_crest=float(xc[kc])))
    speeds = np.array([r["speed"] for r in rows])
    kpk = int(np.argmax(speeds))
    stop = None
    for k in range(kpk, len(rows)):
        if all(s < 0.05 * speeds[kpk] for s in speeds[k:]):
            stop = rows[k]["t"]
            break
    # The deposit: the gravel's centre of mass at the end, and the repose heap (docstring).
    x, y, v, ph, kind, m, pid = read(fr[-1][1])
    g = (kind == 0) & (ph == 1)
    rho_g, phi = gravel_material(run)
    area = float(m[g].sum()) / rho_g
    cot = 1 / math.tan(math.radians(phi))
    h_heap = math.sqrt(2 * area / (cot - 1))
    heap = dict(phi=phi, area=area, height=h_heap, toe=FOOT_X + h_heap * (cot - 1),
                com=FOOT_X + h_heap * (cot - 2) / 3)
    com_end = float((x[g] * m[g]).sum() / m[g].sum())
    return dict(run=run, dx=dx, summary=summ, rows=rows, waves=waves, surf=surf, iface=iface,
                peak=rows[kpk], stop=stop, heap=heap, com_end=com_end)


def gravel_material(run):
    """rho0 and friction angle [deg] of the second phase (the gravel) of a run's
    scene.resolved.toml."""
    with open(os.path.join(run, "scene.resolved.toml"), "rb") as f:
        gravel = tomllib.load(f)["phase"][1]
    return float(gravel["rho0"]), float(gravel["friction_angle"])


def humps(iface_pts, dx):
    """Local maxima of the sediment's height above the slope/bed (vertical, y - bed(x))
    along the gravel-water interface (upper side), with a prominence of at least 1.5 dx.
    Only the sediment surface counts: an interface line that spans less than 3 dx (a grain
    or two thrown up into the water: a closed contour around them), or that comes no
    closer to the slope/bed than 2 dx (a cluster of grains carried up into the water, such
    as a lifted gate drags along; it had counted as a hump), is left out."""
    extent, lowest = {}, {}
    for line, x, y in iface_pts:
        lo, hi = extent.get(line, ((x, y), (x, y)))
        extent[line] = ((min(lo[0], x), min(lo[1], y)), (max(hi[0], x), max(hi[1], y)))
        lowest[line] = min(lowest.get(line, math.inf), y - float(bed(x)))
    keep = {line for line, (lo, hi) in extent.items()
            if math.hypot(hi[0] - lo[0], hi[1] - lo[1]) >= 3 * dx and lowest[line] < 2 * dx}
    pts = np.array([(x, y) for line, x, y in iface_pts if line in keep])
    if len(pts) == 0:
        return 0, None
    h = pts[:, 1] - bed(pts[:, 0])
    nb = int(4.0 / (2 * dx))
    top = np.full(nb, np.nan)
    for (x, _), hh in zip(pts, h):
        b = int(x / (2 * dx))
        if 0 <= b < nb and (np.isnan(top[b]) or hh > top[b]):
            top[b] = hh
    xs = (np.arange(nb) + 0.5) * 2 * dx
    ok = ~np.isnan(top)
    xs, top = xs[ok], top[ok]
    peaks = []
    for k in range(len(top)):
        left = top[:k + 1][::-1]
        right = top[k:]
        if top[k] < top.max() * 0.2:
            continue
        if (k == 0 or top[k] >= top[k - 1]) and (k == len(top) - 1 or top[k] >= top[k + 1]):
            # prominence: drop on both sides before a higher point
            def drop(side):
                lo = top[k]
                for val in side[1:]:
                    if val > top[k]:
                        break
                    lo = min(lo, val)
                return top[k] - lo
            if min(drop(left), drop(right)) >= 1.5 * dx or (
                    (k == 0 or k == len(top) - 1) and max(drop(left), drop(right)) >= 1.5 * dx):
                peaks.append((float(xs[k]), float(top[k])))
    return len(peaks), (xs, top, peaks)


# The wedge's initial footprint ends at its vertical face, x = 0.75 m; what is left of it on
# the slope behind the front lobe (the second hump when there is one) lies above x = 0.35 m.
UPPER_X = (0.35, 0.75)


def upper_dip(iface_pts, dx):
    """How deep the sediment surface dips between the wedge's upper part (a local maximum at
    UPPER_X[0] < x < UPPER_X[1]) and the front lobe (the highest point beyond UPPER_X[1]), on
    humps()' profile: (dip [m], x of that maximum [m]), the deepest such dip, or (0, None).
    humps() counts the upper part as a hump of its own once this reaches 1.5 dx."""
    _, info = humps(iface_pts, dx)
    if info is None:
        return 0.0, None
    xs, top, _ = info
    beyond = np.nonzero(xs >= UPPER_X[1])[0]
    if len(beyond) == 0:
        return 0.0, None
    kf = beyond[np.argmax(top[beyond])]
    best = (0.0, None)
    for k in np.nonzero((xs > UPPER_X[0]) & (xs < UPPER_X[1]))[0]:
        d = float(top[k] - top[k:kf + 1].min())
        if d > best[0]:
            best = (d, float(xs[k]))
    return best


def first_upper_hump(a):
    """The first frame time at which the wedge's upper part is a hump of its own on run a's
    sediment surface (upper_dip() >= 1.5 dx), or None, looking from 0.4 s on (before, most
    of the wedge is still in its footprint and dips within it are the slide's start, not a
    body left behind). Unlike first_two_humps() it does not count two maxima on the front's
    nose."""
    return next((t for t in sorted(a["iface"])
                 if t >= 0.4 - 1e-9 and upper_dip(a["iface"][t], a["dx"])[0] >= 1.5 * a["dx"]), None)


def first_two_humps(a):
    """The first frame time at which the sediment surface of run a has two humps or more
    (humps() above), or None."""
    return next((t for t in sorted(a["iface"]) if t > 0 and humps(a["iface"][t], a["dx"])[0] >= 2),
                None)


def main():
    out, runs = sys.argv[1], sys.argv[2:]
    A = [analyse(os.path.join(out, r)) for r in runs]
    ref = A[0]
    os.makedirs("docs/figures", exist_ok=True)

    # Figure: water surface and sediment interface at 0.4 and 0.8 s, all resolutions.
    fig, axs = plt.subplots(2, 1, figsize=(9, 6.2), sharex=True)
    for ax, t in zip(axs, (0.4, 0.8)):
        xb = np.linspace(0, 4, 401)
        ax.fill_between(xb, -0.1, bed(xb), color="0.75", lw=0)
        ax.plot([0.1, 0.75, 0.75, 0.1], [1.5, 1.5, 0.85, 1.5], "k:", lw=0.8, label="wedge at t = 0")
        for a, col in zip([a for a in A if "_" not in os.path.basename(a["run"])], ("C0", "C1", "C2")):
            ts = nearest(a["surf"], t)
            pts = sorted(a["surf"][ts], key=lambda p: (p[0], 0))
            for line in sorted({p[0] for p in pts}):
                q = [(x, y) for l_, x, y in a["surf"][ts] if l_ == line]
                if len(q) > 3:
                    ax.plot(*zip(*q), color=col, lw=1.0,
                            label=f"water surface, dx = {a['dx']:g} m" if line == 0 else None)
            ti = nearest(a["iface"], t)
            for line in sorted({p[0] for p in a["iface"][ti]}):
                q = [(x, y) for l_, x, y in a["iface"][ti] if l_ == line]
                if len(q) > 3:
                    ax.plot(*zip(*q), color=col, lw=1.0, ls="--",
                            label=f"gravel-water interface, dx = {a['dx']:g} m" if line == 0 else None)
        ax.axhline(STILL, color="0.5", lw=0.5)
        ax.set_ylim(0.4, 1.75)
        ax.set_xlim(0, 2.6)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t} s")
        ax.set_ylabel("y [m]")
    axs[1].set_xlabel("x [m]")
    axs[0].legend(fontsize=6.5, loc="lower right", ncol=2)
    fig.tight_layout()
    fig.savefig("docs/figures/heinrich_profiles.png", dpi=110)

    # Figure: slide front and centre-of-mass speed against time.
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.2))
    for a in A:
        t = [r["t"] for r in a["rows"]]
        name = os.path.basename(a["run"])
        variant = name.split("_", 1)[1] if "_" in name else ""
        if variant.startswith("phi"):
            variant = f", phi = {variant[3:]} deg"
        elif variant:
            variant = f", yield pressure {variant}"
        label = f"dx = {a['dx']:g} m" + variant
        ax[0].plot(t, [r["front"] for r in a["rows"]], label=label)
        ax[1].plot(t, [r["speed"] for r in a["rows"]], label=label)
    ax[0].axhline(FOOT_X, color="0.5", ls=":", lw=0.8)
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("slide front x [m]")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("centre-of-mass speed [m/s]")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("docs/figures/heinrich_slide.png", dpi=110)

    # Figure: the sediment surface around 0.8 s at each spacing, with the humps counted.
    res = sorted((a for a in A if "_" not in os.path.basename(a["run"])), key=lambda a: -a["dx"])
    fig, ax = plt.subplots(1, 3, figsize=(10, 3.6), sharey=True)
    for k, t in enumerate((0.8, 0.9, 1.0)):
        xs = np.linspace(0, 1.6, 2)
        ax[k].fill_between(xs, 0.0, bed(xs), color="0.85", lw=0)
        for a, colour in zip(res, ("C1", "C0", "C2", "C3", "C4")):
            if t > a["rows"][-1]["t"] + 1e-9:
                continue
            pts = a["iface"][nearest(a["iface"], t)]
            n, info = humps(pts, a["dx"])
            for j, line in enumerate(sorted({q[0] for q in pts})):
                q = np.array([(x, y) for l_, x, y in pts if l_ == line])
                ax[k].plot(q[:, 0], q[:, 1], color=colour, lw=1,
                           label=f"dx = {a['dx']:g} m: {n} hump{'s' if n != 1 else ''}" if j == 0 else None)
            for x, hh in (info[2] if info else []):
                ax[k].plot([x], [float(bed(np.array([x]))[0]) + hh], "v", color=colour, ms=6)
        ax[k].set_title(f"t = {t:g} s")
        ax[k].set_xlim(0.0, 1.5)
        ax[k].set_ylim(0.3, 1.6)
        ax[k].set_aspect("equal")
        ax[k].set_xlabel("x [m]")
        ax[k].legend(fontsize=6.5, loc="lower left")
    ax[0].set_ylabel("y [m]")
    fig.suptitle("gravel-water interface; triangles: the humps counted (prominence >= 1.5 dx)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig("docs/figures/heinrich_humps_time.png", dpi=90)

    p = print
    p("<!-- generated by scripts/heinrich_study.sh (scripts/heinrich_results.py); do not edit -->")
    p()
    p("### Findings (reference run, dx = %g m)" % ref["dx"])
    p()
    r04 = min(ref["rows"], key=lambda r: abs(r["t"] - 0.4))
    early = min(ref["rows"], key=lambda r: abs(r["t"] - 0.2))
    nh, _ = humps(ref["iface"][nearest(ref["iface"], 0.8)], ref["dx"])
    w04 = min(ref["waves"], key=lambda w: abs(w["t"] - 0.4))
    w08 = min(ref["waves"], key=lambda w: abs(w["t"] - 0.8))
    rows = ref["rows"]
    p("| Finding (method.md §8) | Measured | Holds |")
    p("|---|---|---|")
    s_toe = ((TOE[0] - 0.1) - (TOE[1] - 1.5)) / math.sqrt(2)
    toe_first = ("yes" if all(r["s_fast"] > r["s_all"] + 0.25 * (s_toe - r["s_all"])
                              for r in (early, r04))
                 else "partly: the downslope part moves first, but the fastest grains are not "
                 "concentrated at the toe" if all(r["s_fast"] > r["s_all"] for r in (early, r04))
                 else "no")
    p(f"| motion starts at the toe | the fastest fifth of the gravel started on average "
      f"{early['s_fast']:.2f} m down the slope from the wedge's top corner at t = {early['t']:g} s "
      f"and {r04['s_fast']:.2f} m at 0.4 s; the wedge's mean is {r04['s_all']:.2f} m and the toe "
      f"{s_toe:.2f} m (criterion: a quarter of the way from the mean to the toe or more); "
      f"mean displacement of the lowest / highest fifth {early['toe']:.3f} / {early['top']:.3f} m "
      f"at {early['t']:g} s | {toe_first} |")
    finer = [a for a in A if a["dx"] < ref["dx"] and "_" not in os.path.basename(a["run"])]
    def first_text(a):
        t = first_two_humps(a)
        return "none" if t is None else f"{t:g} s"

    def upper_text(a):
        t = first_upper_hump(a)
        return ("is not a hump of its own by %g s" % a["rows"][-1]["t"] if t is None
                else f"is a hump of its own from {t:g} s")

    later = "".join(f"; at dx = {a['dx']:g} m the first frame with two is {first_text(a)} "
                    f"and the upper part {upper_text(a)}" for a in finer)
    p(f"| two humps on the sediment surface by 0.8 s | {nh} local maxima of the interface height "
      f"above the slope (prominence >= 1.5 dx) at 0.8 s; the first frame with two is "
      f"{first_text(ref)}{later} "
      f"(the humps-over-time table below) | {'yes' if nh >= 2 else 'no'} |")
    for w in (w04, w08):
        slide = min(rows, key=lambda r: abs(r["t"] - w["t"]))
        above = w["x_trough"] <= slide["front"] + 0.3
        p(f"| trough above the slide, crest ahead (t = {w['t']:g} s) | trough {w['trough'] * 100:.1f} cm "
          f"at x = {w['x_trough']:.2f} m, slide front at {slide['front']:.2f} m; crest "
          f"{w['crest'] * 100:+.1f} cm at x = {w['x_crest']:.2f} m | "
          f"{'yes' if above and w['x_crest'] > w['x_trough'] and w['crest'] > 0 else 'no'} |")
    pk = ref["peak"]
    last = rows[-1]
    stops = ref["stop"] is not None
    stop_txt = ("stopped (below 5 %% of the peak) from t = %g s" % ref["stop"] if stops
                else "not stopped by the end of the run")
    hp = ref["heap"]
    # "At the foot": the deposit's centre of mass within half the wedge's width (0.33 m) of
    # where the least-run-out heap puts it. The front cannot stop at the foot itself: even
    # that heap's toe lies hp["toe"] - FOOT_X beyond it.
    at_foot = ref["com_end"] - hp["com"] <= 0.325
    p(f"| the slide decelerates and stops at the foot of the slope | peak centre-of-mass speed "
      f"{pk['speed']:.2f} m/s at t = {pk['t']:g} s; at t = {last['t']:g} s {last['speed']:.3f} m/s, "
      f"front at x = {last['front']:.2f} m (foot at {FOOT_X} m), deposit's centre of mass at "
      f"x = {ref['com_end']:.2f} m; {stop_txt}. The least run-out possible at phi = "
      f"{hp['phi']:g} deg (the repose heap of the gravel's {hp['area']:.3f} m^2 against the "
      f"slope: {hp['height']:.2f} m high on it) has its toe at x = {hp['toe']:.2f} m and its "
      f"centre of mass at {hp['com']:.2f} m | "
      f"{'decelerates and stops: yes; at the foot: ' + ('yes' if at_foot else 'no') + ', the deposit centre %.2f m and the front %.2f m beyond the heap' % (ref['com_end'] - hp['com'], last['front'] - hp['toe']) if stops else 'no'} |")
    p()
    p("### Water surface: trough and crest (reference run)")
    p()
    p("| t [s] | trough [cm] | trough x [m] | crest [cm] | crest x [m] | slide front x [m] | slide speed [m/s] |")
    p("|---|---|---|---|---|---|---|")
    for w in ref["waves"]:
        if abs(round(w["t"] / 0.1) * 0.1 - w["t"]) > 1e-6 or w["t"] == 0:
            continue
        r = min(rows, key=lambda r: abs(r["t"] - w["t"]))
        p(f"| {w['t']:.1f} | {w['trough'] * 100:.1f} | {w['x_trough']:.2f} | {w['crest'] * 100:+.1f} "
          f"| {w['x_crest']:.2f} | {r['front']:.3f} | {r['speed']:.3f} |")
    p()
    p("### Resolution study and yield-pressure sensitivity")
    p()
    p("| run | dx [m] | end [s] | particles | steps | wall time | particle-steps/s | trough at 0.4 s [cm] / x [m] | trough at 0.8 s [cm] / x [m] | front at 0.4 / 0.8 s [m] | peak slide speed [m/s] | stop time [s] | front at the end [m] | deposit centre at the end [m] (repose heap) |")
    p("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for a in sorted(A, key=lambda a: (-a["dx"], a["run"])):
        s = a["summary"]
        w4 = min(a["waves"], key=lambda w: abs(w["t"] - 0.4))
        w8 = min(a["waves"], key=lambda w: abs(w["t"] - 0.8))
        f4 = min(a["rows"], key=lambda r: abs(r["t"] - 0.4))["front"]
        f8 = min(a["rows"], key=lambda r: abs(r["t"] - 0.8))["front"]
        wall = s.get("wall_seconds", float("nan"))
        t_end = a["rows"][-1]["t"]
        # A run that ends before the slide peaks (the dx = 0.01 m run: to 1 s) has no peak,
        # stop or final front to report.
        short = t_end < 2.0
        peak = "(to %g s)" % t_end if short else "%.2f" % a["peak"]["speed"]
        stop = "-" if short else ("%g" % a["stop"] if a["stop"] is not None else "not stopped")
        p(f"| {os.path.basename(a['run'])} | {a['dx']:g} | {t_end:g} | {s.get('particles', '?')} | {s.get('steps', '?')} | {wall / 60:.1f} min "
          f"| {s.get('particle_steps_per_second', float('nan')):.3g} "
          f"| {w4['trough'] * 100:.1f} / {w4['x_trough']:.2f} | {w8['trough'] * 100:.1f} / {w8['x_trough']:.2f} "
          f"| {f4:.2f} / {f8:.2f} | {peak} | {stop} "
          f"| {a['rows'][-1]['front']:.2f} "
          f"| {'-' if short else '%.2f (%.2f)' % (a['com_end'], a['heap']['com'])} |")
    p()
    # The humps over time: does a second one come later, or with a finer spacing?
    times = [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0]
    p("### Humps of the sediment surface over time (the case's model at each spacing)")
    p()
    p("The measure of the findings table at each time (local maxima of the gravel's height "
      "above the slope or bed with a prominence of at least 1.5 dx; the count, then the "
      "maxima as (x [m], height [m]) where there are two or more), and the first frame "
      "(0.05 s apart) with two or more.")
    p()
    p("| run | " + " | ".join(f"{t:g} s" for t in times) + " | first frame with two |")
    p("|---|" + "---|" * (len(times) + 1))
    def over_time(a, ts, cell):
        """cell(interface points nearest t, dx) for each t of ts, "-" past the run's end."""
        return [cell(a["iface"][nearest(a["iface"], t)], a["dx"])
                if t <= a["rows"][-1]["t"] + 1e-9 else "-" for t in ts]

    def hump_cell(pts, dx):
        n, info = humps(pts, dx)
        return str(n) if n < 2 else f"{n}: " + ", ".join(f"({x:.2f}, {h:.2f})" for x, h in info[2])

    for a in res:
        cells = over_time(a, times, hump_cell)
        p(f"| {os.path.basename(a['run'])} | " + " | ".join(cells) + f" | {first_text(a)} |")
    p()
    dip_times = [0.8, 0.85, 0.9, 1.0]
    p("### The wedge's upper part: its dip before the front lobe")
    p()
    p(f"How deep the sediment surface dips between a local maximum over the wedge's upper "
      f"part ({UPPER_X[0]:g} m < x < {UPPER_X[1]:g} m, the wedge's footprint) and the front "
      f"lobe beyond x = {UPPER_X[1]:g} m, in cm, with that maximum's x [m]; the hump measure "
      f"above counts the upper part as a second hump once the dip reaches 1.5 dx; the last "
      f"column is the first frame (0.05 s apart, from 0.4 s on) where it does. The hump count's first frame "
      f"with two can come earlier: two maxima a few cm apart on the front's nose also count.")
    p()
    p("| run | " + " | ".join(f"{t:g} s" for t in dip_times) +
      " | 1.5 dx [cm] | upper part a hump of its own from |")
    p("|---|" + "---|" * (len(dip_times) + 2))
    def dip_cell(pts, dx):
        d, x = upper_dip(pts, dx)
        return "0" if x is None else f"{100 * d:.1f} ({x:.2f})"

    for a in res:
        cells = over_time(a, dip_times, dip_cell)
        first = first_upper_hump(a)
        p(f"| {os.path.basename(a['run'])} | " + " | ".join(cells) + f" | {150 * a['dx']:.3g} | "
          f"{'%g s' % first if first is not None else 'not by %g s' % a['rows'][-1]['t']} |")
    p()
    p(f"Machine: {os.uname().nodename}, {os.cpu_count()} cores; threads and end time as in each run's summary.json.")


if __name__ == "__main__":
    main()
