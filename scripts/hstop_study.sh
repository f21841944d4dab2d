#!/usr/bin/env bash
# The stopping height of the nonlocal fluidity law (docs/validation-nonlocal.md): layers of
# 4 to 16 rows (3 to 12 mm) of the Lajeunesse beads on the rough incline of
# tests/scenes/nonlocal_incline.toml (tan theta = mu_s + 0.02), to 1.5 s, with the nonlocal
# law (A = 0.48) and with A = 0 (the local mu(I) law); then the table of which layers keep
# accelerating and which settle to the viscosity cap's creep, against Kamrin & Henann's
# (2015) h_stop = pi A d / (2 sqrt(tan theta - mu_s)) = 6.1 mm.
# About 6 minutes on 2 quiet cores (2026-12-24).
#   scripts/hstop_study.sh [--reuse]
# BIN=DIR takes sedisph from DIR (default build/bin).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=runs/hstop
reuse=no
for a in "$@"; do
    case $a in
    --reuse) reuse=yes ;;
    *) echo "usage: $0 [--reuse]" >&2; exit 2 ;;
    esac
done
mkdir -p "$OUT"
for A in 0.48 0; do
    for rows in 4 6 8 10 12 16; do
        H=$(python3 -c "print(round($rows * 0.00075, 6))")
        r=$OUT/A${A}_rows$rows
        if [[ $reuse == yes && -f $r/summary.json ]]; then continue; fi
        $BIN/sedisph run tests/scenes/nonlocal_incline.toml -o "$r" --overwrite -q \
            --set "phase[0].nonlocal_amplitude=$A" --set "fluid[0].box_max=[0.0075, $H]" \
            --set time.end=1.5 --set time.output_interval=0.1
    done
done
/usr/bin/python3 scripts/hstop_results.py "$OUT" > docs/validation-nonlocal.md.tmp
mv docs/validation-nonlocal.md.tmp docs/validation-nonlocal.md
