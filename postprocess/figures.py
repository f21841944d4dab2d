#!/usr/bin/python3
"""Figures for sedisph-post (called by `sedisph-post figure ...`; run with /usr/bin/python3).

  figures.py front    --curve RUN.csv [--curve ...] [--label L ...] [--reference REF.csv ...]
                      [--x-column X --y-column Y] [--x-max X] -o F.png
  figures.py surface  --curve SURF.csv [--reference PTS.csv] -o F.png
  figures.py snapshot --frame particles_NNNNNN.vtu -o F.png

CSV files follow the sedisph-post convention: '#' comment lines, one header line, numbers.
The PNG is written to a temporary name and renamed, so a failure leaves no partial file.
Exit code 2 on bad input, with a message naming the file.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def fail(msg):
    print("figures.py: error: " + msg, file=sys.stderr)
    sys.exit(2)


def read_csv(path):
    names, rows, comments = None, [], []
    try:
        with open(path) as f:
            for lineno, line in enumerate(f, 1):
                s = line.strip()
                if not s:
                    continue
                if s.startswith("#"):
                    comments.append(s[1:].strip())
                    continue
                cells = [c.strip() for c in s.split(",")]
                if names is None:
                    names = cells
                    continue
                if len(cells) != len(names):
                    fail(f"{path}:{lineno}: {len(cells)} values, header has {len(names)}")
                try:
                    rows.append([float(c) for c in cells])
                except ValueError:
                    fail(f"{path}:{lineno}: not a number in \"{s}\"")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if names is None or not rows:
        fail(f"{path}: no data")
    return names, np.array(rows), comments


def column(names, data, name, path):
    if name not in names:
        fail(f"{path}: no column \"{name}\" (columns: {', '.join(names)})")
    return data[:, names.index(name)]


def save(fig, out):
    base, ext = os.path.splitext(out)
    tmp = f"{base}.tmp{os.getpid()}{ext or '.png'}"
    try:
        fig.savefig(tmp, dpi=150, bbox_inches="tight")
        os.replace(tmp, out)
    except Exception as e:  # noqa: BLE001
        if os.path.exists(tmp):
            os.remove(tmp)
        fail(f"{out}: cannot write ({e})")
    print(f"wrote {out}")


def front(args):
    if args.label and len(args.label) != len(args.curve):
        fail(f"--label: {len(args.label)} labels for {len(args.curve)} curves (give one per "
             "--curve, in the same order, or none)")
    fig, ax = plt.subplots(figsize=(6, 4))
    rx = ry = None
    markers = ["o", "s", "^", "v", "D"]
    x_end = np.inf if args.x_max is None else args.x_max
    shown = []  # y values inside the x range, for the y limits when --x-max cuts it
    for k, ref in enumerate(args.reference or []):
        rnames, rdata, _ = read_csv(ref)
        rx, ry = (rx, ry) if rx else (rnames[0], rnames[1])
        ax.plot(rdata[:, 0], rdata[:, 1], "k" + markers[k % len(markers)], mfc="none",
                label="reference: " + os.path.basename(ref))
        shown.append(rdata[rdata[:, 0] <= x_end, 1])
    colours = plt.get_cmap("tab10")
    for k, curve in enumerate(args.curve):
        names, data, _ = read_csv(curve)
        x = args.x_column or (rx if rx in names else names[0])
        y = args.y_column or (ry if ry in names else names[1])
        label = args.label[k] if args.label else "run: " + os.path.basename(curve)
        cx, cy = column(names, data, x, curve), column(names, data, y, curve)
        ax.plot(cx, cy, "-", color=colours(k % 10), label=label)
        shown.append(cy[cx <= x_end])
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    if args.x_max is not None:
        ax.set_xlim(right=args.x_max)
        ys = np.concatenate(shown)
        ys = ys[np.isfinite(ys)]  # a front curve is nan where the phase is gone
        if ys.size:
            pad = 0.05 * (ys.max() - ys.min() or 1.0)
            ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.grid(alpha=0.3)
    if len(ax.get_lines()) > 2:  # many entries: beside the axes, clear of the data
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    else:
        ax.legend(fontsize=8)
    save(fig, args.output)


def surface(args):
    names, data, _ = read_csv(args.curve)
    t = column(names, data, "time_s", args.curve)
    line = column(names, data, "line", args.curve)
    x = column(names, data, "x_m", args.curve)
    y = column(names, data, "y_m", args.curve)
    fig, ax = plt.subplots(figsize=(8, 4))
    times = np.unique(t)
    colours = plt.cm.viridis(np.linspace(0, 1, max(len(times), 2)))
    for k, tk in enumerate(times):
        sel = t == tk
        for li in np.unique(line[sel]):
            s = sel & (line == li)
            ax.plot(x[s], y[s], "-", color=colours[k], label=f"t = {tk:g} s" if li == 0 else None)
    if args.reference:
        rnames, rdata, _ = read_csv(args.reference)
        ax.plot(rdata[:, 0], rdata[:, 1], "ko", mfc="none", ms=4, label="reference")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    save(fig, args.output)


def snapshot(args):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    errors = []
    r = vtkXMLUnstructuredGridReader()
    r.AddObserver(vtkCommand.ErrorEvent, lambda *a: errors.append(a))
    r.SetFileName(args.frame)
    r.Update()
    g = r.GetOutput()
    if errors or g is None or g.GetPoints() is None:
        fail(f"{args.frame}: cannot read the frame")
    xyz = vtk_to_numpy(g.GetPoints().GetData())
    pd = g.GetPointData()

    def arr(name):
        a = pd.GetArray(name)
        return None if a is None else vtk_to_numpy(a)

    vel, kind, phase = arr("velocity"), arr("kind"), arr("phase")
    fd = g.GetFieldData()
    t = fd.GetArray("TimeValue")
    names = fd.GetAbstractArray("phase_names")
    names = [names.GetValue(i) for i in range(names.GetNumberOfValues())] if names else []
    fluid = np.ones(len(xyz), bool) if kind is None else kind == 0
    fig, ax = plt.subplots(figsize=(9, 4))
    if kind is not None:
        ax.scatter(xyz[~fluid, 0], xyz[~fluid, 1], s=1, c="0.6", label="walls")
    speed = np.zeros(len(xyz)) if vel is None else np.hypot(vel[:, 0], vel[:, 1])
    # One colour map per phase (the lightest, the carrier, in viridis; the others in warm
    # maps, by density), on one speed scale, so a sediment is told from the water around it.
    ph = np.zeros(len(xyz), int) if phase is None else phase.astype(int)
    rho0 = fd.GetArray("phase_rho0")
    rho0 = [rho0.GetValue(i) for i in range(rho0.GetNumberOfTuples())] if rho0 else []
    rank = {k: n for n, k in enumerate(sorted(range(len(rho0)), key=lambda k: rho0[k]))}
    present = sorted(set(ph[fluid].tolist()), key=lambda k: rank.get(k, k)) or [0]
    finite = speed[fluid][np.isfinite(speed[fluid])]
    vmax = float(finite.max()) if finite.size and finite.max() > 0 else 1.0
    maps = ["viridis", "copper", "autumn", "spring"]
    for k in present:
        m = fluid & (ph == k)
        sc = ax.scatter(xyz[m, 0], xyz[m, 1], s=2, c=speed[m],
                        cmap=maps[min(rank.get(k, k), len(maps) - 1)], vmin=0, vmax=vmax)
        label = names[k] if k < len(names) and len(present) > 1 else ""
        fig.colorbar(sc, ax=ax, label=f"|V| [m/s] {label}".strip(), shrink=0.8, pad=0.01)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if t is not None:
        ax.set_title(f"t = {t.GetValue(0):.4g} s")
    save(fig, args.output)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    f = sub.add_parser("front")
    f.add_argument("--curve", required=True, action="append")
    f.add_argument("--label", action="append")
    f.add_argument("--reference", action="append")
    f.add_argument("--x-column")
    f.add_argument("--y-column")
    f.add_argument("--x-max", type=float)
    f.add_argument("-o", "--output", required=True)
    s = sub.add_parser("surface")
    s.add_argument("--curve", required=True)
    s.add_argument("--reference")
    s.add_argument("-o", "--output", required=True)
    n = sub.add_parser("snapshot")
    n.add_argument("--frame", required=True)
    n.add_argument("-o", "--output", required=True)
    args = p.parse_args()
    {"front": front, "surface": surface, "snapshot": snapshot}[args.what](args)


if __name__ == "__main__":
    main()
