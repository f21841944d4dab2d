#!/usr/bin/env bash
# The granular-collapse study of cases/granular_collapse_lajeunesse/README.md: the case at
# three spacings (l0/20, l0/30, l0/40) and its sensitivity to mu0, m, eta_max, phi, the
# viscous form, the pair mean and the gate speed (l0/20), the mu(I) variant
# (scene_mu_i.toml) at the same three spacings, with a free-slip gate and with a frictional
# one, the nonlocal variant (scene_nonlocal.toml) at the same three, then results.md and the
# static-core figure.
# --reuse keeps run folders that already hold a summary.json.
# About 45 minutes on 2 quiet cores without --reuse (2026-12-21: the l0/40 runs 5-8 min
# each, the l0/30 ones 2.5, the l0/20 ones 0.5-2.5; up to 3x that under load); --no-fine
# skips the l0/30 and l0/40 runs.
# --finest adds the mu(I) variant (with the free-slip gate and with a frictional one), the
# nonlocal variant (93 min on 2 threads, 2026-12-24, sharing the cores part of the time) and the
# mu0 = 1.5 reading at l0/80 (3,840 bead particles) to 0.4 s (the l0/40 deposits are at rest
# by 0.35 s; their fronts move < 0.03 mm after 0.4 s): 103 and 119 min when the two shared
# 2 cores (2026-12-18), 69 min for the frictional gate's (2026-12-24, sharing the cores with
# the rest of the study); alone, the mu(I) run went at 85-145 s of wall time per 0.01 s
# simulated on 2 threads, i.e. 1-1.6 h to 0.4 s.
#   scripts/granular_study.sh [--reuse] [--no-fine] [--finest]
# BIN=DIR takes sedisph and sedisph-post from DIR (default build/bin), e.g. a copy, so that
# rebuilding during the hour-long runs does not swap the binary under them.
# WALLS=particle runs the whole study with boundary.wall_continuity = "particle" (the earlier
# mDBC continuity, under which front beads sink into the bed: docs/stability.md) into
# runs/granular_particle, and writes results_particle.md and figures named *_particle.png.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
SCENE=cases/granular_collapse_lajeunesse/scene.toml
SCENE_MU_I=cases/granular_collapse_lajeunesse/scene_mu_i.toml
SCENE_NONLOCAL=cases/granular_collapse_lajeunesse/scene_nonlocal.toml
OUT=runs/granular
WALLS=${WALLS:-wall_line}
walls_set=() suffix=""
case $WALLS in
wall_line) ;;
particle) OUT=runs/granular_particle walls_set=(--set boundary.wall_continuity=particle) suffix=_particle ;;
*) echo "WALLS must be wall_line or particle" >&2; exit 2 ;;
esac
reuse="" fine=yes finest=no
for a in "$@"; do
    case $a in
    --reuse) reuse=--reuse ;;
    --no-fine) fine=no ;;
    --finest) finest=yes ;;
    *) echo "usage: $0 [--reuse] [--no-fine] [--finest]" >&2; exit 2 ;;
    esac
done
mkdir -p "$OUT" docs/figures
coarse=(--set discretisation.dx=0.00265 --set time.end=0.5)
run() { # name, then --set arguments (scene: $scene, default the case's scene.toml)
    local name=$1; shift
    if [[ $reuse == --reuse && -f $OUT/$name/summary.json ]]; then return; fi
    $BIN/sedisph run "${scene:-$SCENE}" -o "$OUT/$name" --overwrite -q "$@" "${walls_set[@]}"
}
run coarse "${coarse[@]}"
run coarse_mu0_1.5 "${coarse[@]}" --set "phase[0].mu0=1.5"
run coarse_m10 "${coarse[@]}" --set "phase[0].m=10.0"
run coarse_m200 "${coarse[@]}" --set "phase[0].m=200.0"
run coarse_eta_max_5000 "${coarse[@]}" --set "phase[0].eta_max=5000.0"
run coarse_stress "${coarse[@]}" --set physics.rheology_form=stress
run coarse_phi30 "${coarse[@]}" --set "phase[0].friction_angle=30.0"
run coarse_arithmetic "${coarse[@]}" --set physics.viscosity_average=arithmetic
scene=$SCENE_MU_I run coarse_mu_i "${coarse[@]}"
# The nonlocal fluidity law (scene_nonlocal.toml: mu(I) as its local law, A = 0.48), here and
# at every spacing: does a grain-scale length stop the l0/80 sheet? (README, "Nonlocal".)
scene=$SCENE_NONLOCAL run coarse_nonlocal "${coarse[@]}"
# A check of the solver, not of the beads: the nonlocal law with ten times the beads' A
# (A d = 5.5 mm, 2.1 spacings at l0/20 and 4.2 at l0/40), a length the lattice resolves at
# every spacing. Does the run-out then converge with dx? (README, "A resolved length".)
nonlocal_A=(--set "phase[0].nonlocal_amplitude=4.8")
scene=$SCENE_NONLOCAL run coarse_nonlocal_A4.8 "${coarse[@]}" "${nonlocal_A[@]}"
scene=$SCENE_MU_I run coarse_mu_i_arithmetic "${coarse[@]}" --set physics.viscosity_average=arithmetic
# mu(I) with Jop et al.'s own glass beads' mu_s = 0.38, mu_2 = 0.64 in place of tan 22 deg
# (README, "mu_s"), here and at l0/30 and l0/40.
jop=(--set "phase[0].mu_s=0.38" --set "phase[0].mu_2=0.64")
scene=$SCENE_MU_I run coarse_mu_i_jop "${coarse[@]}" "${jop[@]}"
# The gate speed (the case's 1 m/s is a choice: the experiments lift the gate in a fraction
# of t*): half, twice and four times, for the method's law and for mu(I).
for v in 0.5 2 4; do
    run coarse_gate_$v "${coarse[@]}" --set "motion[0].velocity=[0.0, $v]"
    scene=$SCENE_MU_I run coarse_mu_i_gate_$v "${coarse[@]}" --set "motion[0].velocity=[0.0, $v]"
done
# The gate with the walls' Coulomb friction instead of free-slip (README, "The l0/80 tail":
# the layer that slid down the free-slip gate is what runs furthest), here and at every spacing.
gate_friction=(--set "wall[1].free_slip=false")
scene=$SCENE_MU_I run coarse_mu_i_gate_friction "${coarse[@]}" "${gate_friction[@]}"
if [[ $fine == yes ]]; then
    run fine --set time.end=0.5
    # The other reading of the paper's ambiguous mu0 ("0.1/5"), at the fine spacing too
    # (README: it runs out less than the 0.15 reading, but past the band at both spacings).
    run fine_mu0_1.5 --set time.end=0.5 --set "phase[0].mu0=1.5"
    scene=$SCENE_MU_I run fine_mu_i --set time.end=0.5
    scene=$SCENE_NONLOCAL run fine_nonlocal --set time.end=0.5
    scene=$SCENE_NONLOCAL run fine_nonlocal_A4.8 --set time.end=0.5 "${nonlocal_A[@]}"
    scene=$SCENE_MU_I run fine_mu_i_gate_friction --set time.end=0.5 "${gate_friction[@]}"
    scene=$SCENE_MU_I run fine_mu_i_jop --set time.end=0.5 "${jop[@]}"
    # The stress form of the viscous term, the closest of the method's variants at l0/20:
    # does it converge?
    run fine_stress --set time.end=0.5 --set physics.rheology_form=stress
    # A spacing between l0/20 and l0/40 for the method's law and mu(I): l0/30, whole numbers
    # of spacings across the column (18 rows), so the column meets its gate as at the
    # others (docs/scene-format.md, "[[fluid]]": a spacing that does not divide l0 leaves a
    # gap at the gate, which moved mu(I)'s run-out by 0.26a at l0/26.5).
    mid_dx=(--set discretisation.dx=0.0017666666666666666 --set time.end=0.5)
    run mid "${mid_dx[@]}"
    scene=$SCENE_MU_I run mid_mu_i "${mid_dx[@]}"
    scene=$SCENE_NONLOCAL run mid_nonlocal "${mid_dx[@]}"
    scene=$SCENE_NONLOCAL run mid_nonlocal_A4.8 "${mid_dx[@]}" "${nonlocal_A[@]}"
    scene=$SCENE_MU_I run mid_mu_i_gate_friction "${mid_dx[@]}" "${gate_friction[@]}"
    scene=$SCENE_MU_I run mid_mu_i_jop "${mid_dx[@]}" "${jop[@]}"
fi
if [[ $finest == yes ]]; then
    # A fourth spacing for mu(I), inside the band at l0/20, l0/30 and l0/40 (its edge moving
    # out by 0.1a per step), and for the method's law at the mu0 = 1.5 reading, the closer of
    # its two readings: do they converge? (Last run with the walls and mu_s before 2026-12-24.)
    finest_dx=(--set discretisation.dx=0.0006625 --set time.end=0.4)
    scene=$SCENE_MU_I run finest_mu_i "${finest_dx[@]}"
    # The nonlocal law's l0/80 deposit still moves at 0.4 s (its kinetic energy 1.3 % of
    # its peak, falling by a third per 0.02 s): to 0.5 s, some 25 min more (run to 0.4 s
    # first and extended by `sedisph resume --end 0.5` on 2026-12-24).
    scene=$SCENE_NONLOCAL run finest_nonlocal "${finest_dx[@]}" --set time.end=0.5
    scene=$SCENE_MU_I run finest_mu_i_gate_friction "${finest_dx[@]}" "${gate_friction[@]}"
    run finest_mu0_1.5 "${finest_dx[@]}" --set "phase[0].mu0=1.5"
fi
for r in "$OUT"/*/; do
    [[ -f $r/summary.json ]] || continue # a run still going (or killed): not measured
    $BIN/sedisph-post -q front "$r" --phase beads -o "$r/front.csv"
    # The deposit's free surface in the last frame: how thick its front part is (results.md,
    # the tail table).
    t_last=$(tail -n 1 "$r/front.csv" | cut -d, -f1)
    $BIN/sedisph-post -q surface "$r" --phase beads --times "$t_last" -o "$r/surface_final.csv"
done
# Free-surface profiles of the coarse run at several times (the paper compares profiles).
$BIN/sedisph-post -q surface "$OUT/coarse" --phase beads --times 0,0.1,0.15,0.2,0.3,0.5 \
    -o "$OUT/coarse/surface.csv"
$BIN/sedisph-post -q figure surface --curve "$OUT/coarse/surface.csv" \
    -o docs/figures/granular_profiles$suffix.png
for t in 0.1 0.2; do
    $BIN/sedisph-post -q field "$OUT/coarse" --time $t --grid 0.001 --box 0,0,0.14,0.035 \
        -o "$OUT/coarse/field_$t.vti"
done
FIG_SUFFIX=$suffix WALL_CONTINUITY=$WALLS /usr/bin/python3 scripts/granular_results.py "$OUT" \
    > cases/granular_collapse_lajeunesse/results$suffix.md.tmp
mv cases/granular_collapse_lajeunesse/results$suffix.md.tmp cases/granular_collapse_lajeunesse/results$suffix.md
echo "wrote cases/granular_collapse_lajeunesse/results$suffix.md and docs/figures/granular_*$suffix.png"
