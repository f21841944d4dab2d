#!/usr/bin/env bash
# Throughput of SediSPH against a peer code, PySPH (Debian's python3-pysph), on the same
# kind of problem: a 2D dam break of about 50,000 particles on 2 threads, for a fixed
# number of steps, no output. Prints particle-steps/s and pair evaluations/s of both, their
# ratio, and SediSPH's parallel efficiency (2 threads against 1, same run)
# (docs/performance.md).
#
#   pair evaluations/s = particle-steps/s x force evaluations per step x mean neighbours
#
# SediSPH: symplectic, 2 force evaluations per step; mean neighbours per fluid particle
# from summary.json; time without output (summary.json's wall - output seconds).
# PySPH: its dam_break_2d example's default WCSPH scheme with the PECIntegrator, whose step
# calls compute_accelerations once, with ONE neighbour-loop group (continuity + momentum
# with artificial viscosity + XSPH); mean neighbours per fluid particle counted here with
# scipy's cKDTree within its kernel support 2h over the fluid and boundary particles.
# PySPH's time excludes its start-up, code generation and compile: it is its own "Run
# took" of a STEPS-step run (after a warm-up run that compiles) minus the initial
# acceleration evaluation, both from the run's info and profile_info.csv.
#
# The machine may be shared: each repeat runs both codes back to back, and the CPU use of
# PySPH's timed steps (cores busy) is printed so contention shows.
#
# python3-pysph is installed ONLY for this comparison; nothing else in SediSPH uses it.
# Usage: scripts/peer_pysph.sh [BUILD_DIR]   (default build; REPEAT=2; ~4 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
PY=/usr/bin/python3
THREADS=${THREADS:-2}
REPEAT=${REPEAT:-2}
OUT=${OUT:-runs/peer_pysph}
mkdir -p "$OUT"
if ! $PY -c "import pysph" 2> /dev/null; then
    echo "installing python3-pysph (for this comparison only)"
    apt-get install -y --no-install-recommends python3-pysph > "$OUT/apt.log"
fi

# PySPH: dam_break_2d, fluid column 1 m x 2 m, h = 1.3 dx. dx = 0.0068: 43,660 fluid and
# 7,120 boundary particles. The packaged example keeps dx = 0.03's mass and h in its
# module globals unless they are set: set dx, h and m to match --dx.
DX=0.0068
STEPS0=2 # warm-up: PySPH generates and compiles its kernels on its first run
STEPS=200
cat > "$OUT/pysph_db.py" << 'PYEOF'
import csv, json, resource, sys, time
import numpy as np
from pysph.examples import dam_break_2d as db
dx, steps, out = float(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
db.dx, db.h, db.m = dx, db.hdx * dx, dx * dx * db.ro
app = db.DamBreak2D(fname="db_%d" % steps, output_dir=out + "/pysph_%d" % steps)
t0, c0 = time.time(), resource.getrusage(resource.RUSAGE_SELF).ru_utime
app.run(["--dx", str(dx), "--openmp", "--max-steps", str(steps), "--disable-output", "-q",
         "--pfreq", "1000000"])
wall = time.time() - t0
cpu = resource.getrusage(resource.RUSAGE_SELF).ru_utime - c0
pa = {p.name: p for p in app.particles}
f, b = pa["fluid"], pa["boundary"]
from scipy.spatial import cKDTree
tree = cKDTree(np.c_[np.r_[f.x, b.x], np.r_[f.y, b.y]])
h = float(np.mean(f.h))
counts = tree.query_ball_point(np.c_[f.x, f.y], 2 * h, return_length=True) - 1
print(json.dumps({"steps": steps, "wall": wall, "cpu": cpu,
                  "fluid": int(f.get_number_of_particles()),
                  "boundary": int(b.get_number_of_particles()), "h": h,
                  "mean_neighbours": float(np.mean(counts)), "dt": float(app.solver.dt),
                  "run_took": json.load(open(app.output_dir + "/db_%d.info" % steps))["cpu_time"],
                  "profile": {r["function"]: float(r["time"]) for r in
                              csv.DictReader(open(app.output_dir + "/profile_info.csv"))}}))
PYEOF
export OMP_NUM_THREADS=$THREADS
$PY "$OUT/pysph_db.py" $DX $STEPS0 "$OUT" > /dev/null 2> "$OUT/pysph_warmup.log"

# SediSPH: Lobovsky's dam break (0.6 m x 0.3 m column) at dx = 0.0019: 49,928 fluid
# particles; 0.01 s (~620 steps); frames at the start and the end only. Continuity walls
# (DBC), as when the figures of docs/performance.md were measured: the case itself uses
# mDBC walls since 2026-12-15, which cost 4-7 % more per step (docs/performance.md).
sedisph_run() { # $1 threads, $2 run folder
    "$BUILD/bin/sedisph" run cases/dambreak_lobovsky/scene.toml -o "$2" --overwrite -q \
        --threads "$1" --set discretisation.dx=0.0019 --set time.end=0.01 \
        --set time.output_interval=0.01 --set boundary.wall_density=continuity
}

for rep in $(seq 1 "$REPEAT"); do
    echo "repeat $rep: PySPH dam_break_2d dx = $DX, OpenMP $THREADS threads, $STEPS steps;" \
        "SediSPH Lobovsky dam break dx = 0.0019, 0.01 s, $THREADS and 1 thread(s)"
    r2=$($PY "$OUT/pysph_db.py" $DX $STEPS "$OUT" 2> "$OUT/pysph_$STEPS.log" | tail -1)
    sedisph_run "$THREADS" "$OUT/sedisph_t$THREADS"
    sedisph_run 1 "$OUT/sedisph_t1"
    $PY - "$OUT" "$r2" "$THREADS" "$rep" << 'PYEOF'
import json, sys
out, r2 = sys.argv[1], json.loads(sys.argv[2])
threads, rep = int(sys.argv[3]), sys.argv[4]
n = r2["fluid"] + r2["boundary"]
dsteps = r2["steps"]
dwall = r2["run_took"] - r2["profile"].get("Integrator.initial_acceleration", 0)
p_psps = n * dsteps / dwall
p_pairs = p_psps * 1 * r2["mean_neighbours"]
p_util = r2["cpu"] / r2["wall"]


def sed(path):
    s = json.load(open(path))
    comp = s["wall_seconds"] - s["output_seconds"]
    psps = s["particles"] * s["steps"] / comp
    return s, comp, psps, psps * s["force_evaluations_per_step"] * s["mean_neighbours"]


s, s_comp, s_psps, s_pairs = sed(f"{out}/sedisph_t{threads}/summary.json")
s1, s1_comp, s1_psps, _ = sed(f"{out}/sedisph_t1/summary.json")
eff = s_psps / s1_psps / threads
print(f"PySPH  : {n} particles ({r2['fluid']} fluid), {dsteps} steps in {dwall:.2f} s "
      f"(CPU use over the whole process {p_util:.2f} cores; acceleration_eval {r2['profile']['acceleration_eval_0']:.2f} s): {p_psps:.3e} particle-steps/s, 1 force evaluation/step, "
      f"{r2['mean_neighbours']:.1f} neighbours/fluid particle -> {p_pairs:.3e} pair evaluations/s")
print(f"SediSPH: {s['particles']} particles ({s['fluid_particles']} fluid), {s['steps']} steps in "
      f"{s_comp:.2f} s without output ({s['output_fraction'] * 100:.1f} % output): "
      f"{s_psps:.3e} particle-steps/s, {s['force_evaluations_per_step']} force evaluations/step, "
      f"{s['mean_neighbours']:.1f} neighbours/fluid particle -> {s_pairs:.3e} pair evaluations/s")
print(f"SediSPH 1 thread: {s1_psps:.3e} particle-steps/s in {s1_comp:.2f} s; parallel "
      f"efficiency on {threads} threads {100 * eff:.0f} %; peak RSS "
      f"{s['peak_rss_bytes'] / s['particles']:.0f} bytes/particle")
print(f"ratio SediSPH / PySPH: particle-steps/s {s_psps / p_psps:.2f}, "
      f"pair evaluations/s {s_pairs / p_pairs:.2f}")
json.dump({"pysph": {"particles": n, "particle_steps_per_second": p_psps,
                     "pair_evaluations_per_second": p_pairs, "cpu_cores_used": p_util,
                     "run": r2},
           "sedisph": {"particles": s["particles"], "particle_steps_per_second": s_psps,
                       "pair_evaluations_per_second": s_pairs,
                       "one_thread_particle_steps_per_second": s1_psps,
                       "parallel_efficiency": eff, "mean_neighbours": s["mean_neighbours"],
                       "steps": s["steps"], "peak_rss_bytes": s["peak_rss_bytes"]},
           "ratio_pairs": s_pairs / p_pairs, "ratio_particle_steps": s_psps / p_psps},
          open(f"{out}/peer_{rep}.json", "w"), indent=1)
PYEOF
done

# One core, CPU time: robust to a shared machine (a time-sliced process's CPU time does
# not grow while it waits). Both codes on 1 thread; each figure is the difference of the
# CPU time of a long and a short run over the difference of their steps, so start-up,
# compile and frames cancel.
STEPS1_CPU=20
STEPS2_CPU=120
echo "1 thread, CPU time: PySPH $STEPS1_CPU and $STEPS2_CPU steps; SediSPH to 0.002 and 0.012 s"
c1=$(OMP_NUM_THREADS=1 $PY "$OUT/pysph_db.py" $DX $STEPS1_CPU "$OUT" 2> /dev/null | tail -1)
c2=$(OMP_NUM_THREADS=1 $PY "$OUT/pysph_db.py" $DX $STEPS2_CPU "$OUT" 2> /dev/null | tail -1)
sed_cpu() { # $1 end time, $2 run folder: prints "user_cpu_seconds steps"
    $PY - "$BUILD/bin/sedisph" "$1" "$2" << 'PYEOF'
import json, resource, subprocess, sys
b, end, out = sys.argv[1:4]
subprocess.run([b, "run", "cases/dambreak_lobovsky/scene.toml", "-o", out, "--overwrite", "-q",
                "--threads", "1", "--set", "discretisation.dx=0.0019", "--set", f"time.end={end}",
                "--set", f"time.output_interval={end}", "--set", "boundary.wall_density=continuity"],
               check=True)
u = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
print(u, json.load(open(out + "/summary.json"))["steps"])
PYEOF
}
s1=$(sed_cpu 0.002 "$OUT/sedisph_cpu1")
s2=$(sed_cpu 0.012 "$OUT/sedisph_cpu2")
$PY - "$c1" "$c2" "$s1" "$s2" "$OUT" << 'PYEOF'
import json, sys
c1, c2 = json.loads(sys.argv[1]), json.loads(sys.argv[2])
(u1, n1), (u2, n2) = [(float(a), int(b)) for a, b in (x.split() for x in sys.argv[3:5])]
s = json.load(open(sys.argv[5] + "/sedisph_cpu2/summary.json"))
n = c2["fluid"] + c2["boundary"]
p_psps = n * (c2["steps"] - c1["steps"]) / (c2["cpu"] - c1["cpu"])
p_pairs = p_psps * 1 * c2["mean_neighbours"]
s_psps = s["particles"] * (n2 - n1) / (u2 - u1)
s_pairs = s_psps * 2 * s["mean_neighbours"]
print(f"PySPH   1 thread CPU: {p_psps:.3e} particle-steps/s, {p_pairs:.3e} pair evaluations/s")
print(f"SediSPH 1 thread CPU: {s_psps:.3e} particle-steps/s, {s_pairs:.3e} pair evaluations/s "
      f"({n2 - n1} steps in {u2 - u1:.2f} s CPU)")
print(f"ratio SediSPH / PySPH per core: particle-steps/s {s_psps / p_psps:.2f}, "
      f"pair evaluations/s {s_pairs / p_pairs:.2f}")
json.dump({"pysph_cpu": {"particle_steps_per_second": p_psps, "pair_evaluations_per_second": p_pairs,
                         "short": c1, "long": c2},
           "sedisph_cpu": {"particle_steps_per_second": s_psps, "pair_evaluations_per_second": s_pairs,
                           "steps": n2 - n1, "cpu_seconds": u2 - u1},
           "ratio_pairs": s_pairs / p_pairs, "ratio_particle_steps": s_psps / p_psps},
          open(sys.argv[5] + "/peer_cpu1.json", "w"), indent=1)
PYEOF
