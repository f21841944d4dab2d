#!/usr/bin/env bash
# The sweeps of docs/speed-accuracy.md: dam break (Martin & Moyce) and hydrostatic tank,
# each axis varied alone around a base setting, one run at a time on one thread
# (`--jobs 1 --threads 1`: the machine is shared). ~15 min on 2 cores, presets ~6 min;
# the granular collapse (ONLY=granular, ~25 min) and the submerged landslide (ONLY=sediment:
# both) ~50 min more, on two threads per run (their runs are longer; the dx = 0.01 m landslide reference of
# cases/submerged_landslide_heinrich/expect.toml comes from scripts/heinrich_study.sh --fine).
# Usage: [ONLY=all|presets|fluid|sediment|granular|landslide] scripts/speed_accuracy.sh [BUILD_DIR]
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
only=${ONLY:-all}
if [[ $only == all || $only == fluid ]]; then
$S sweep $MM "${mm[@]}" --vary discretisation.dx=0.0028575,0.001905,0.00142875 -o $OUT/mm_dx "${common[@]}"
$S sweep $MM "${mm[@]}" --vary discretisation.dx=$a20 --vary "phase[0].c0_factor=5,10,20,40" -o $OUT/mm_c0 "${common[@]}"
$S sweep $MM "${mm[@]}" --vary discretisation.dx=$a20 --vary time.cfl=0.1,0.2,0.3,0.4 -o $OUT/mm_cfl "${common[@]}"
# What the c0 axis changes besides compressibility: the artificial viscosity's
# nu ~ alpha h c0 / 8 grows with c0. alpha x c0 held fixed separates the two; the
# method's physical viscosity (laminar + SPS, water's nu, no alpha) is the third row set.
$S sweep $MM "${mm[@]}" --vary discretisation.dx=$a20 --vary "phase[0].c0_factor=10,40" \
    --vary physics.alpha=0.005,0.02,0.08 -o $OUT/mm_c0_alpha "${common[@]}"
$S sweep cases/dambreak_martin_moyce/scene_laminar_sps.toml "${mm[@]}" --vary discretisation.dx=$a20 \
    --vary "phase[0].c0_factor=10,40" -o $OUT/mm_laminar_sps "${common[@]}"
$S sweep $MM "${mm[@]}" --vary discretisation.dx=$a20 --vary discretisation.kernel=wendland_c2,cubic_spline \
    --vary discretisation.h_over_dx=1.3,1.5,2.0 -o $OUT/mm_kernel_h "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=0.025,0.016666666666666666,0.0125 -o $OUT/hs_dx "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=$h20 --vary "phase[0].c0_factor=5,10,20,40" -o $OUT/hs_c0 "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=$h20 --vary time.cfl=0.1,0.2,0.3,0.4 -o $OUT/hs_cfl "${common[@]}"
$S sweep $HS "${hs[@]}" --vary discretisation.dx=$h20 --vary discretisation.kernel=wendland_c2,cubic_spline \
    --vary discretisation.h_over_dx=1.3,1.5,2.0 -o $OUT/hs_kernel_h "${common[@]}"
mkdir -p docs/figures
for s in mm_dx mm_c0 mm_c0_alpha mm_cfl mm_kernel_h hs_dx hs_c0 hs_cfl hs_kernel_h; do
    cp $OUT/$s/pareto.png docs/figures/pareto_$s.png
done
fi

# Presets (docs/speed-accuracy.md): draft, standard, fine, each on both cases.
if [[ $only == all || $only == presets || $only == fluid ]]; then
for preset in "draft 20 10 1.5" "standard 20 20 2.0" "fine 40 40 2.0"; do
    read -r name n c0f hdx <<< "$preset"
    $S sweep $MM "${mm[@]}" --vary discretisation.dx=$(/usr/bin/python3 -c "print(0.05715/$n)") \
        --vary time.cfl=0.4 --vary "phase[0].c0_factor=$c0f" --vary discretisation.h_over_dx=$hdx \
        -o $OUT/preset_${name}_mm "${common[@]}"
    $S sweep $HS "${hs[@]}" --vary discretisation.dx=$(/usr/bin/python3 -c "print(0.5/$n)") \
        --vary time.cfl=0.4 --vary "phase[0].c0_factor=$c0f" --vary discretisation.h_over_dx=$hdx \
        -o $OUT/preset_${name}_hs "${common[@]}"
done
fi

two=(--jobs 1 --threads 2 --overwrite ${COLLECT:+--collect})
if [[ $only == all || $only == sediment || $only == granular ]]; then
# Granular collapse (cases/granular_collapse_lajeunesse/expect.toml: the deposit front
# against the centre of the 1.2a-1.8a run-out band), to 0.6 s, base l0/20 (0.00265 m) and
# eta_max = 1000 Pa s; spacings l0/20 and l0/30, whole numbers of spacings across the column
# (at l0/26.5 the column stops half a spacing short of its gate: docs/scene-format.md).
# Its step is the viscous one, 0.125 h^2 rho/eta_max, in nearly every step: CFL and c0 do
# not set its cost, so spacing and the cap are the axes.
GC=cases/granular_collapse_lajeunesse/scene.toml
gc=(--vary time.end=0.6)
$S sweep $GC "${gc[@]}" --vary discretisation.dx=0.00265,0.0017666666666666666 -o $OUT/gc_dx "${two[@]}"
$S sweep $GC "${gc[@]}" --vary discretisation.dx=0.00265 --vary "phase[0].eta_max=300.0,1000.0,3000.0" \
    -o $OUT/gc_eta_max "${two[@]}"
$S sweep $GC "${gc[@]}" --vary discretisation.dx=0.00265 --vary physics.rheology_form=morris,stress \
    -o $OUT/gc_form "${two[@]}"
# The same two axes for the mu(I) variant, the scene whose run-out is inside the band.
GCM=cases/granular_collapse_lajeunesse/scene_mu_i.toml
$S sweep $GCM "${gc[@]}" --vary discretisation.dx=0.00265,0.0017666666666666666 -o $OUT/gc_mu_i_dx "${two[@]}"
$S sweep $GCM "${gc[@]}" --vary discretisation.dx=0.00265 --vary "phase[0].eta_max=300.0,1000.0,3000.0" \
    -o $OUT/gc_mu_i_eta_max "${two[@]}"
# Presets of the granular collapse: draft (cap 300 Pa s) and standard (the case's 1000)
# are rows of gc_eta_max (gc_mu_i_eta_max); fine is the l0/30 row of gc_dx (gc_mu_i_dx).
for s in gc_dx gc_eta_max gc_mu_i_dx gc_mu_i_eta_max; do cp $OUT/$s/pareto.png docs/figures/pareto_$s.png; done
fi
if [[ $only == all || $only == sediment || $only == landslide ]]; then
# Submerged landslide (expect.toml: the water surface at 0.8 s against the dx = 0.01 m
# run), to 1.0 s, base dx = 0.04 m, CFL 0.2, c0 = 10 x 4 m/s, gravel eta_max 1000 Pa s.
LS=cases/submerged_landslide_heinrich/scene.toml
ls=(--vary time.end=1.0)
$S sweep $LS "${ls[@]}" --vary discretisation.dx=0.04,0.03,0.02 -o $OUT/ls_dx "${two[@]}"
$S sweep $LS "${ls[@]}" --vary discretisation.dx=0.04 --vary time.cfl=0.2,0.3,0.4 -o $OUT/ls_cfl "${two[@]}"
$S sweep $LS "${ls[@]}" --vary discretisation.dx=0.04 --vary "phase[1].eta_max=300.0,1000.0,3000.0" \
    -o $OUT/ls_eta_max "${two[@]}"
for f in 5 20; do # c0 of both phases together: one run per sweep
    $S sweep $LS "${ls[@]}" --vary discretisation.dx=0.04 --vary "phase[0].c0_factor=$f" \
        --vary "phase[1].c0_factor=$f" -o $OUT/ls_c0_$f "${two[@]}"
done
# Presets of the landslide (docs/speed-accuracy.md), each measured as a one-run sweep.
for preset in "draft 0.04 0.4 5" "standard 0.02 0.4 10" "fine 0.02 0.2 20"; do
    read -r name dx cfl f <<< "$preset"
    $S sweep $LS "${ls[@]}" --vary discretisation.dx=$dx --vary time.cfl=$cfl \
        --vary "phase[0].c0_factor=$f" --vary "phase[1].c0_factor=$f" -o $OUT/preset_${name}_ls "${two[@]}"
done
for s in ls_dx ls_cfl ls_eta_max; do
    cp $OUT/$s/pareto.png docs/figures/pareto_$s.png
done
fi
echo "sweeps in $OUT, figures in docs/figures/pareto_*.png"
