#!/usr/bin/env bash
# Regenerates the dam-break and hydrostatic sections of docs/validation.md and their
# figures from real runs: sedisph run -> sedisph-post front/compare/figure -> Markdown.
# Usage: scripts/validate_dambreak.sh [--fine]   (--fine adds a/80, ~10 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin
OUT=runs/validation
REF=cases/dambreak_martin_moyce/damBreak_MartinMoyce1952_Table2_front_n2eq2_a2.25in.csv
mkdir -p "$OUT" docs/figures
res=(20 40)
[[ ${1:-} == --fine ]] && res+=(80)
for n in "${res[@]}"; do
    dx=$(/usr/bin/python3 -c "print(0.05715/$n)")
    run=$OUT/mm_a$n
    $BIN/sedisph run cases/dambreak_martin_moyce/scene.toml -o "$run" --overwrite -q \
        --set discretisation.dx="$dx"
    $BIN/sedisph-post -q front "$run" --phase water --nondim martin-moyce -o "$run/front.csv"
    $BIN/sedisph-post -q compare --curve "$run/front.csv" --x-column T --y-column Z \
        --reference "$REF" --json "$run/front_metrics.json" > /dev/null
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
$BIN/sedisph-post -q figure front --curve "$OUT/mm_a40/front.csv" --x-column T --y-column Z \
    --reference "$REF" -o docs/figures/dambreak_front.png
$BIN/sedisph run cases/hydrostatic/scene.toml -o "$OUT/hydrostatic" --overwrite -q
$BIN/sedisph run cases/hydrostatic/scene.toml -o "$OUT/hydrostatic_repulsive" --overwrite -q \
    --set boundary.type=repulsive
/usr/bin/python3 scripts/write_validation.py "$OUT" "$REF" "${res[@]}" > docs/validation.md
echo "wrote docs/validation.md and docs/figures/dambreak_front.png"
