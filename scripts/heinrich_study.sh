#!/usr/bin/env bash
# The submerged-landslide study of cases/submerged_landslide_heinrich/README.md: the case
# at dx = 0.02 m (reference) and 0.04 m, plus 0.01 m with --fine; the water surface and
# the gravel-water interface of every frame (sedisph-post surface / interface); then the
# tables in cases/submerged_landslide_heinrich/results.md and the figures
# docs/figures/heinrich_{profiles,slide,humps_time}.png.
#   scripts/heinrich_study.sh [--reuse] [--fine] [--finest]
# --reuse keeps run folders that already hold a summary.json. About 15 minutes on 2 cores
# without --fine (dx = 0.02 to 4 s: ~10 of them); --fine adds dx = 0.01 to t = 4 s like the
# others (53,321 particles, ~70,000 steps), about 45 minutes more; --finest adds dx = 0.007
# and 0.00625 to t = 0.9 s (107,557 and ~135,000 particles: when do the two humps appear?
# results.md), ~40 and ~60 minutes; 0.007 m does not divide the tank's 1.6 m and 4 m (the
# builder warns: the still water stands 3 mm high), 0.00625 m (1/160 m) does.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin} # BIN=DIR: binaries from DIR (a copy, safe from rebuilds)
SCENE=cases/submerged_landslide_heinrich/scene.toml
OUT=runs/heinrich
reuse=no fine=no finest=no
for a in "$@"; do
    case $a in
    --reuse) reuse=yes ;;
    --fine) fine=yes ;;
    --finest) finest=yes ;;
    *) echo "usage: $0 [--reuse] [--fine] [--finest]" >&2; exit 2 ;;
    esac
done
mkdir -p "$OUT" docs/figures
# name: dx, then the yield pressure of the gravel (the scene's "effective" by default) or
# phiNN, its friction angle (the scene's 22 deg by default)
runs=(dx0.02 dx0.04 dx0.04_overburden dx0.04_total dx0.04_phi30)
[[ $fine == yes ]] && runs+=(dx0.01)
[[ $finest == yes ]] && runs+=(dx0.007 dx0.00625)
for name in "${runs[@]}"; do
    dx=${name#dx}
    yp=effective phi=()
    [[ $dx == *_* ]] && yp=${dx#*_} dx=${dx%%_*}
    [[ $yp == phi* ]] && phi=(--set "phase[1].friction_angle=${yp#phi}.0") yp=effective
    if [[ $reuse == no || ! -f $OUT/$name/summary.json ]]; then
        end=()
        [[ $dx == 0.007 || $dx == 0.00625 ]] && end=(--set time.end=0.9) # the humps around 0.8 s
        $BIN/sedisph run "$SCENE" -o "$OUT/$name" --overwrite -q --set discretisation.dx=$dx \
            --set "phase[1].yield_pressure=$yp" "${phi[@]}" "${end[@]}"
    fi
    $BIN/sedisph-post -q surface "$OUT/$name" --phase water --all -o "$OUT/$name/surface.csv"
    $BIN/sedisph-post -q interface "$OUT/$name" --between gravel,water --all \
        -o "$OUT/$name/interface.csv"
done
ref=cases/submerged_landslide_heinrich/reference_surface_t0.8_dx0.01.csv
if [[ -f $OUT/dx0.01/summary.json && ( ! -f $ref || $OUT/dx0.01/summary.json -nt $ref ) ]]; then
    # The reference of expect.toml: the finest run's water surface at 0.8 s (x_m, y_m),
    # rewritten only when that run is newer than the file and its numbers differ (the
    # header names the revision that made them).
    $BIN/sedisph-post -q surface "$OUT/dx0.01" --phase water --times 0.8 -o "$OUT/dx0.01/surface_0.8.csv"
    new_ref=$OUT/dx0.01/reference_surface.csv
    {
        echo "# SediSPH's own reference (not laboratory data): the water surface at t = 0.8 s of"
        echo "# cases/submerged_landslide_heinrich at dx = 0.01 m, made by scripts/heinrich_study.sh --fine"
        echo "# at git revision $(git describe --always --dirty) with sedisph-post surface --phase water --times 0.8"
        echo "# (the longest polyline). Columns: x_m, y_m [m]."
        echo "x_m,y_m"
        awk -F, '!/^#/ && NR > 1 && $2 == 0 {print $3 "," $4}' "$OUT/dx0.01/surface_0.8.csv" | grep -v x_m
    } > "$new_ref"
    if [[ -f $ref ]] && cmp -s <(grep -v '^#' "$ref") <(grep -v '^#' "$new_ref"); then
        echo "heinrich_study: $ref unchanged (the same numbers)" >&2
    else
        mv "$new_ref" "$ref"
    fi
fi
/usr/bin/python3 scripts/heinrich_results.py "$OUT" "${runs[@]}" \
    > cases/submerged_landslide_heinrich/results.md
echo "wrote cases/submerged_landslide_heinrich/results.md, docs/figures/heinrich_profiles.png, docs/figures/heinrich_slide.png, docs/figures/heinrich_humps_time.png"
