#!/usr/bin/env bash
# The sweeps of docs/speed-accuracy.md: dam break (Martin & Moyce) and hydrostatic tank,
# each axis varied alone around a base setting, one run at a time on one thread
# (`--jobs 1 --threads 1`: the machine is shared). ~15 min on 2 cores, presets ~6 min.
# Usage: scripts/speed_accuracy.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
S=${1:-build}/bin/sedisph
OUT=runs/speed_accuracy
MM=cases/dambreak_martin_moyce/scene.toml
HS=cases/hydrostatic/scene.toml
common=(--jobs 1 --threads 1 --overwrite ${COLLECT:+--collect}) # COLLECT=1: re-tabulate only
# Dam break: to t = 0.17 s (T = 3.15): the Table 2 points up to T = 3.11 are compared,
# T = 3.33 falls outside the run and is not counted; base dx = a/20.
mm=(--vary time.end=0.17)
a20=0.0028575
# Hydrostatic tank: 1 s; dx = H/20, H/30, H/40 (whole rows in H = 0.5 m); base H/20.
hs=(--vary time.end=1.0)
h20=0.025
if [[ ${ONLY:-all} != presets ]]; then # ONLY=presets: the preset runs only
$S sweep $MM "${mm[@]}" --vary discretisation.dx=0.0028575,0.001905,0.00142875 -o $OUT/mm_dx "${common[@]}"
$S sweep $MM "${mm[@]}" --vary discretisation.dx=$a20 --vary "phase[0].c0_factor=5,10,20,40" -o $OUT/mm_c0 "${common[@]}"
$S sweep $MM "${mm[@]}" --vary discretisation.dx=$a20 --vary time.cfl=0.1,0.2,0.3,0.4 -o $OUT/mm_cfl "${common[@]}"
$S sweep $MM "${mm[@]}" --vary discretisation.dx=$a20 --vary discretisation.kernel=wendland_c2,cubic_spline \
    --vary discretisation.h_over_dx=1.3,1.5,2.0 -o $OUT/mm_kernel_h "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=0.025,0.016666666666666666,0.0125 -o $OUT/hs_dx "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=$h20 --vary "phase[0].c0_factor=5,10,20,40" -o $OUT/hs_c0 "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=$h20 --vary time.cfl=0.1,0.2,0.3,0.4 -o $OUT/hs_cfl "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=$h20 --vary discretisation.kernel=wendland_c2,cubic_spline \
    --vary discretisation.h_over_dx=1.3,1.5,2.0 -o $OUT/hs_kernel_h "${common[@]}"
mkdir -p docs/figures
for s in mm_dx mm_c0 mm_cfl mm_kernel_h hs_dx hs_c0 hs_cfl hs_kernel_h; do
    cp $OUT/$s/pareto.png docs/figures/pareto_$s.png
done
fi

# Presets (docs/speed-accuracy.md): draft, standard, fine, each on both cases.
for preset in "draft 20 10 1.5" "standard 20 20 2.0" "fine 40 40 2.0"; do
    read -r name n c0f hdx <<< "$preset"
    $S sweep $MM "${mm[@]}" --vary discretisation.dx=$(/usr/bin/python3 -c "print(0.05715/$n)") \
        --vary time.cfl=0.4 --vary "phase[0].c0_factor=$c0f" --vary discretisation.h_over_dx=$hdx \
        -o $OUT/preset_${name}_mm "${common[@]}"
    $S sweep $HS "${hs[@]}" --vary discretisation.dx=$(/usr/bin/python3 -c "print(0.5/$n)") \
        --vary time.cfl=0.4 --vary "phase[0].c0_factor=$c0f" --vary discretisation.h_over_dx=$hdx \
        -o $OUT/preset_${name}_hs "${common[@]}"
done
echo "sweeps in $OUT, figures in docs/figures/pareto_*.png"
