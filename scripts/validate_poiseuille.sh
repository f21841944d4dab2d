#!/usr/bin/env bash
# Regenerates docs/validation-poiseuille.md: the Newtonian and Bingham channel flows at
# three resolutions (H/10, H/20, H/40; period 0.09 m so that H/10 still has 3 cells of
# 2h), their L2 errors against the exact profiles, and a profile figure.
# The Bingham study uses m = 100 s, eta_max = 100 Pa s (10x cheaper than the case's
# defaults); its error is measured against both ideal Bingham and the exact profile of
# that regularised law. About 3 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin
OUT=runs/validation_poiseuille
mkdir -p "$OUT" docs/figures
geom=(--set "domain.max=[0.09, 0.13]" --set "fluid[0].box_max=[0.09, 0.1]"
      --set "wall[0].points=[[0.0, 0.0], [0.09, 0.0]]" --set "wall[1].points=[[0.09, 0.1], [0.0, 0.1]]")
for n in 10 20 40; do
    dx=$(/usr/bin/python3 -c "print(0.1/$n)")
    $BIN/sedisph run cases/poiseuille_newtonian/scene.toml -o "$OUT/newtonian_$n" --overwrite -q \
        "${geom[@]}" --set discretisation.dx="$dx"
    $BIN/sedisph run cases/poiseuille_bingham/scene.toml -o "$OUT/bingham_$n" --overwrite -q \
        "${geom[@]}" --set discretisation.dx="$dx" --set "phase[0].m=100.0" --set "phase[0].eta_max=100.0"
done
/usr/bin/python3 scripts/write_poiseuille.py "$OUT" > docs/validation-poiseuille.md
echo "wrote docs/validation-poiseuille.md and docs/figures/poiseuille_profiles.png"
