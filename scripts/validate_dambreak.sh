#!/usr/bin/env bash
# Regenerates the dam-break and hydrostatic sections of docs/validation.md and their
# figures from real runs: sedisph run -> sedisph-post front/compare/figure -> Markdown.
# Usage: scripts/validate_dambreak.sh [--fine] [--peer]
#   about 3 min on 2 cores; --fine adds a/80 (about 2 min more); --peer adds the same
#   collapse run by a peer code, PySPH's own dam_break_2d example (installs Debian's
#   python3-pysph for this comparison only, like scripts/peer_pysph.sh; two minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin
OUT=runs/validation
REF=cases/dambreak_martin_moyce/damBreak_MartinMoyce1952_Table2_front_n2eq2_a2.25in.csv
mkdir -p "$OUT" docs/figures
res=(20 40)
peer=no
for arg in "$@"; do
    case $arg in
    --fine) res+=(80) ;;
    --peer) peer=yes ;;
    *) echo "usage: $0 [--fine] [--peer]" >&2; exit 2 ;;
    esac
done
if [[ $peer == yes ]]; then
    # PySPH's example as shipped (a 1 m x 2 m column at dx = 0.03 m), with its default
    # WCSPH scheme and with EDAC, to t = 0.8 s (T = 3.5); its front is its own measure, the
    # largest x of a fluid particle (its post_process), with a = 1 m.
    if ! /usr/bin/python3 -c "import pysph" 2>/dev/null; then
        echo "installing python3-pysph (for the peer comparison only)"
        apt-get install -y --no-install-recommends python3-pysph >"$OUT/apt.log"
    fi
    for scheme in wcsph edac; do
        rm -rf "$OUT/pysph_$scheme"
        (cd "$OUT" && /usr/bin/python3 -m pysph.examples.dam_break_2d --openmp --tf 0.8 \
            --scheme $scheme --pfreq 100 -d pysph_$scheme >pysph_$scheme.log 2>&1)
        /usr/bin/python3 - "$OUT/pysph_$scheme" $scheme >"$OUT/pysph_front_$scheme.csv" <<'PY'
import glob, sys
import numpy as np
import pysph
print(f"# PySPH {pysph.__version__}, pysph.examples.dam_break_2d --scheme {sys.argv[2]}; "
      "Z = largest fluid x / (a = 1 m)")
print("T,Z")
for f in sorted(glob.glob(sys.argv[1] + "/dam_break_2d_*.npz")):
    d = np.load(f, allow_pickle=True)
    x = d["particles"].item()["fluid"]["arrays"]["x"]
    t = d["solver_data"].item()["t"]
    print(f"{t * np.sqrt(2 * 9.81 / 1.0):.6f},{x.max():.6f}")
PY
    done
fi
for n in "${res[@]}"; do
    dx=$(/usr/bin/python3 -c "print(0.05715/$n)")
    run=$OUT/mm_a$n
    $BIN/sedisph run cases/dambreak_martin_moyce/scene.toml -o "$run" --overwrite -q \
        --set discretisation.dx="$dx"
    $BIN/sedisph-post -q front "$run" --phase water --nondim martin-moyce -o "$run/front.csv"
    $BIN/sedisph-post -q compare --curve "$run/front.csv" --x-column T --y-column Z \
        --reference "$REF" --json "$run/front_metrics.json" > /dev/null
done
# Martin & Moyce's half-size column (a = 1.125 in, their Fig. 3), Froude-scaled from the
# scene: lengths x 1/2, times and speeds x sqrt(1/2), dx = a/40. A solver without a length
# scale of its own gives the same Z(T); the experiment's two sizes test whether its lag is
# a fixed time (a release of given duration) or scales with sqrt(a/g) like the flow.
mapfile -t half < <(/usr/bin/python3 - <<'PY'
s, r = 0.5, 0.5 ** 0.5
a = 0.05715 * s
for k, v in [("domain.min", [-0.02 * s, -0.02 * s]), ("domain.max", [0.48 * s, 0.20 * s]),
             ("discretisation.dx", a / 40), ("time.end", 0.2 * r),
             ("time.output_interval", 0.005 * r), ("phase[0].max_speed", 2.5 * r),
             ("fluid[0].box_max", [a, 2 * a]),
             ("wall[0].points", [[0.0, 0.18 * s], [0.0, 0.0], [0.46 * s, 0.0], [0.46 * s, 0.18 * s]])]:
    print("--set")
    print(f"{k}={v!r}".replace("'", ""))
PY
)
run=$OUT/mm_half_a40
$BIN/sedisph run cases/dambreak_martin_moyce/scene.toml -o "$run" --overwrite -q "${half[@]}"
$BIN/sedisph-post -q front "$run" --phase water --nondim martin-moyce --a 0.028575 \
    -o "$run/front.csv"
# A release that takes time: the column behind a free-slip gate at x = a lifted at V
# (method.md §5's moving wall, as in the granular collapse), a/40, V up to 2 m/s (2.7
# sqrt(g a); faster, the gate's 3-layer bottom end rising at a tenth of c0 or more sucks
# water up behind it in weakly compressible SPH, which has tension). mDBC walls throughout:
# a continuity (DBC) wall sliding along itself pushes the fluid by its density pulses
# (docs/scene-format.md, free_slip), which would hold the column back for the wrong reason.
gate=$OUT/mm_gate_scene.toml
cat cases/dambreak_martin_moyce/scene.toml - >"$gate" <<'TOML'

[[motion]]
name = "gate_lift"
type = "linear"
velocity = [0.0, 1.0]

[[wall]]                 # the gate, upwards: the water on its left
points = [[0.05715, 0.0], [0.05715, 0.125]]
motion = "gate_lift"
free_slip = true
TOML
for V in instant 0.5 1 2; do
    run=$OUT/mm_a40_gate_$V
    if [[ $V == instant ]]; then
        $BIN/sedisph run cases/dambreak_martin_moyce/scene.toml -o "$run" --overwrite -q \
            --set boundary.wall_density=extrapolated
    else
        $BIN/sedisph run "$gate" -o "$run" --overwrite -q \
            --set boundary.wall_density=extrapolated --set "motion[0].velocity=[0.0, $V]"
    fi
    $BIN/sedisph-post -q front "$run" --phase water --nondim martin-moyce -o "$run/front.csv"
done
# The front with other viscosities, at a/20 and a/40: water's own (laminar + SPS, no
# artificial viscosity: the method's model) and four times the scene's artificial alpha.
for n in 20 40; do
    dx=$(/usr/bin/python3 -c "print(0.05715/$n)")
    for v in laminar_sps alpha0.08; do
        run=$OUT/mm_a${n}_$v
        if [[ $v == laminar_sps ]]; then
            $BIN/sedisph run cases/dambreak_martin_moyce/scene_laminar_sps.toml -o "$run" --overwrite -q --set discretisation.dx="$dx"
        else
            $BIN/sedisph run cases/dambreak_martin_moyce/scene.toml -o "$run" --overwrite -q \
                --set discretisation.dx="$dx" --set physics.alpha=0.08
        fi
        $BIN/sedisph-post -q front "$run" --phase water --nondim martin-moyce -o "$run/front.csv"
    done
done
# The figure: every spacing, the peer code when it was run (--peer), both column sizes.
fig=()
for n in "${res[@]}"; do fig+=(--curve "$OUT/mm_a$n/front.csv" --label "SediSPH, dx = a/$n"); done
[[ -f $OUT/pysph_front_wcsph.csv ]] &&
    fig+=(--curve "$OUT/pysph_front_wcsph.csv" --label "PySPH's dam_break_2d (WCSPH, a/33)")
$BIN/sedisph-post -q figure front "${fig[@]}" --x-column T --y-column Z --x-max 3.5 \
    --reference "$REF" \
    --reference cases/dambreak_martin_moyce/damBreak_MartinMoyce1952_Fig3_front_n2eq2_a1.125in_PySPH.csv \
    -o docs/figures/dambreak_front.png
$BIN/sedisph run cases/hydrostatic/scene.toml -o "$OUT/hydrostatic" --overwrite -q
$BIN/sedisph run cases/hydrostatic/scene.toml -o "$OUT/hydrostatic_repulsive" --overwrite -q \
    --set boundary.type=repulsive
/usr/bin/python3 scripts/write_validation.py "$OUT" "$REF" "${res[@]}" > docs/validation.md
echo "wrote docs/validation.md and docs/figures/dambreak_front.png"
