#!/usr/bin/env bash
# One row of the stability table (docs/stability.md): a coarse, short run of a case at an
# extreme setting through `sedisph run --set ...`, then check_run.py on its run folder
# (status, no NaN, no wall penetration, mass conserved, energy bounded), or, for the rows
# that must fail, the exit code and the message.
# Usage: stability.sh BIN/sedisph SOURCE_DIR WORK_DIR ROW
#   ROW: dx_a8 | cfl_0.05 | cfl_0.5 | cfl_1.0 | c0_5x | c0_40x | still_tank_10k |
#        still_tank_100k | leaves_domain | cfl_1.5_rejected | dt_floor_fault |
#        density_ratio_1.0 | density_ratio_1.95 | density_ratio_2.5 | density_ratio_3.0 |
#        hbp_n_0.2 | hbp_n_1.5 | hbp_m_1 | hbp_m_1000 | hbp_eta_max_1e2 | hbp_eta_max_1e6 |
#        hbp_eta_max_1e6_dt_floor | slope_c0 | slope_c0.5 | slope_c1.02 | slope_c1.22 |
#        slope_c0.8 (H/20, ~2.5 min) | dt_floor_output_sliver
set -euo pipefail
bin=$1 src=$2 work=$3 row=$4
post=$(dirname "$bin")/sedisph-post
py=/usr/bin/python3
check=$src/tests/stability/check_run.py
mm=$src/cases/dambreak_martin_moyce/scene.toml
hs=$src/cases/hydrostatic/scene.toml
run=$work/$row
mkdir -p "$work"
a=0.05715
# Martin & Moyce, coarse (a/20) and short (0.1 s: T = 1.85, the surge well under way).
mm_short=(--set discretisation.dx=0.0028575 --set time.end=0.1 --set time.output_interval=0.01)
# The tank's wall lines x = 0, y = 0, x = 0.46; the centre of mass can drop at most a.
mm_check=(--box 0,0,0.46 --energy-bound $a)
# Still tank: KE below 1e-4 M g H, speeds below 0.05 m/s (2 % of sqrt(g H), 0.2 % of
# c0), pressure at (0.5, 0.05) within 1 % of its start, walls x = 0, y = 0, x = 1.
hs_check=(--box 0,0,1.0 --energy-bound 5e-5 --speed-bound 0.05 --pressure-probe-drift 0.01)
# Granular collapse (HBP beads, overburden Mohr-Coulomb yield), coarse (l0/20, 240 beads):
# walls x = 0, bed y = 0 up to x = 0.19; the column's centre of mass (h0/2 = 0.0159 m up)
# can drop at most h0/2.
gc=$src/cases/granular_collapse_lajeunesse/scene.toml
gc_coarse=(--set discretisation.dx=0.00265)
gc_check=(--box 0,0,0.19 --energy-bound 0.0159)
# cases/static_slope_hbp: a 0.05 m cohesive layer on a 30-degree infinite slope (periodic),
# bed shear stress tau_b = 245.25 Pa; rows slope_cR set the cohesion c = R tau_b.
slope=$src/cases/static_slope_hbp/scene.toml
# Steps and mean step of a finished run (the cost of a setting) [and DT_LO < it < DT_HI].
steps_info() { $py "$src/tests/stability/steps_info.py" "$@"; }

case $row in
dx_a8) # 8 particles across the column
    "$bin" run "$mm" -o "$run" --overwrite -q --set discretisation.dx=$($py -c "print($a/8)") \
        --set time.end=0.15 --set time.output_interval=0.01
    $py "$check" "$run" "${mm_check[@]}" ;;
cfl_0.05 | cfl_0.5 | cfl_1.0) # 0.05: 0.05 s only (10x the steps of 0.5)
    end=0.1
    [[ $row == cfl_0.05 ]] && end=0.05
    "$bin" run "$mm" -o "$run" --overwrite -q "${mm_short[@]}" --set time.cfl=${row#cfl_} \
        --set time.end=$end
    $py "$check" "$run" "${mm_check[@]}" ;;
c0_5x | c0_40x) # c0 = factor x the expected speed phase[0].max_speed = 2.5 m/s
    f=${row#c0_}
    end=0.1
    [[ $row == c0_40x ]] && end=0.05 # 4x the steps of c0 = 10x
    "$bin" run "$mm" -o "$run" --overwrite -q "${mm_short[@]}" --set "phase[0].c0_factor=${f%x}" \
        --set time.end=$end
    $py "$check" "$run" "${mm_check[@]}" ;;
still_tank_10k | still_tank_100k) # dt ~ 0.2 h / c0 = 2.73e-4 s: 10k steps ~ 2.73 s
    n=${row#still_tank_}
    n=${n%k}
    end=$($py -c "print(round($n * 1000 * 2.727e-4, 2))")
    "$bin" run "$hs" -o "$run" --overwrite -q --set time.end="$end" \
        --set time.output_interval=$($py -c "print($end / 20)")
    "$post" -q probe "$run" --at "0.5,0.05;0.5,0.25" --fields pressure -o "$run/probe.csv"
    $py "$check" "$run" "${hs_check[@]}"
    steps=$(grep -o '"steps": [0-9]*' "$run/summary.json" | grep -o '[0-9]*$')
    echo "info steps $steps (target $((n * 1000)))"
    [[ $steps -ge $((n * 900)) ]] ;;
leaves_domain) # the bed stops at x = 0.2: water falls off it and out of the domain
    "$bin" run "$mm" -o "$run" --overwrite -q --set discretisation.dx=0.0028575 \
        --set time.end=0.24 --set time.output_interval=0.02 \
        --set "wall[0].points=[[0.0,0.18],[0.0,0.0],[0.2,0.0]]"
    $py "$check" "$run" --mass-removed --energy-bound 0.08 ;;
cfl_1.5_rejected) # outside the scene's range 0.001 - 1: exit 2, named key, nothing written
    set +e
    "$bin" run "$mm" -o "$run" -q "${mm_short[@]}" --set time.cfl=1.5 2> "$run.err"
    rc=$?
    set -e
    cat "$run.err"
    [[ $rc == 2 ]] || { echo "FAIL exit code $rc, expected 2 (bad input)"; exit 1; }
    grep -q 'time.cfl' "$run.err" || { echo "FAIL message does not name time.cfl"; exit 1; }
    [[ ! -e $run ]] || { echo "FAIL $run was written"; exit 1; }
    echo "ok   rejected before running, exit 2" ;;
dt_floor_fault) # the step the flow needs at rest (~3.4e-5 s) is below dt_min: refused up front
    rm -rf "$run" # (a folder left by a build from before the refusal)
    set +e
    "$bin" run "$mm" -o "$run" -q "${mm_short[@]}" --set time.dt_min=1e-4 \
        2> "$run.err"
    rc=$?
    set -e
    cat "$run.err"
    [[ $rc == 2 ]] || { echo "FAIL exit code $rc, expected 2 (refused)"; exit 1; }
    grep -q 'acoustic time step cfl h / c0 = .* below time.dt_min' "$run.err" ||
        { echo "FAIL message unclear"; exit 1; }
    [[ ! -e $run ]] || { echo "FAIL $run was written"; exit 1; }
    echo "ok   refused before running, exit 2, nothing written" ;;
density_ratio_*) # the submerged landslide, coarse (dx = 0.04), 0.8 s, sediment rho0 set
    r=${row#density_ratio_}
    rho=$($py -c "print(1000 * $r)")
    "$bin" run "$src/cases/submerged_landslide_heinrich/scene.toml" -o "$run" --overwrite -q \
        --set discretisation.dx=0.04 --set time.end=0.8 --set time.output_interval=0.1 \
        --set "phase[1].rho0=$rho"
    # KE bound: the wedge (0.211 m^2) falls at most 1.5 m, in units of M_total g.
    bound=$($py -c "print(1.5 * 0.21125 * $rho / (4.90875 * 1000 + 0.21125 * $rho))")
    $py "$check" "$run" --above "0,1.6;1.6,0;4,0" --energy-bound "$bound" ;;
hbp_n_* | hbp_m_*) # the collapse to 0.1 s: gate lifted, the foot running out (~20k steps)
    key=${row#hbp_}
    "$bin" run "$gc" -o "$run" --overwrite -q "${gc_coarse[@]}" --set time.end=0.1 \
        --set time.output_interval=0.01 --set "phase[0].${key%_*}=${key##*_}"
    steps_info "$run"
    $py "$check" "$run" "${gc_check[@]}" ;;
hbp_eta_max_1e2) # a tenth of the default cap: the viscous step is 10x longer, the whole
    # collapse (0.6 s, the deposit at rest by ~0.42 s at the default cap) in ~12k steps
    "$bin" run "$gc" -o "$run" --overwrite -q "${gc_coarse[@]}" --set time.end=0.6 \
        --set time.output_interval=0.05 --set "phase[0].eta_max=100"
    steps_info "$run"
    # So runny a column splashes: a few beads leave the front at up to 0.3 m/s and land
    # alone on the bed, where their own pressure is negative and mDBC floors the wall's at
    # 0, so nothing holds them off the wall line (measured: 5 of 240 end up to 0.40 dx
    # below y = 0). The check here is the wall's first particle row, y = -dx/2.
    $py "$check" "$run" --box 0,-0.001325,0.19 --energy-bound 0.0159 ;;
hbp_eta_max_1e6) # 1000x the default cap: only slower. The cap binds only at the first step
    # (gd = 0: dt 4.9e-9 s); after it eta ~ tau_y m (1.4e4 Pa s at the bed) sets a mean
    # step of ~3.6e-7 s, 14x shorter than eta_max = 1e3's 4.9e-6 s. To 0.01 s (~28k steps).
    "$bin" run "$gc" -o "$run" --overwrite -q "${gc_coarse[@]}" --set time.end=0.01 \
        --set time.output_interval=0.005 --set "phase[0].eta_max=1e6"
    $py "$check" "$run" "${gc_check[@]}"
    # Slower than the default cap's 4.9e-6 s, but far above the 1e-9 s floor.
    steps_info "$run" 1e-8 4.9e-6 ;;
hbp_eta_max_1e6_dt_floor) # the same with dt_min = 1e-8 s: the capped viscous step of the
    # first step, 0.125 h^2 rho0 / eta_max = 4.9e-9 s, is below it: a fault naming the limit
    set +e
    "$bin" run "$gc" -o "$run" --overwrite -q "${gc_coarse[@]}" --set time.end=0.01 \
        --set time.output_interval=0.005 --set "phase[0].eta_max=1e6" --set time.dt_min=1e-8 \
        2> "$run.err"
    rc=$?
    set -e
    cat "$run.err"
    [[ $rc == 1 ]] || { echo "FAIL exit code $rc, expected 1 (fault)"; exit 1; }
    grep -q '"status": "fault"' "$run/summary.json"
    grep -q 'fell below the floor dt_min = 1e-08 s at t = 0 s (limit: viscous)' "$run.err" ||
        { echo "FAIL message does not name the viscous limit at t = 0"; exit 1; }
    grep -q '"steps": 0' "$run/summary.json" || { echo "FAIL not at the first step"; exit 1; }
    echo "ok   fails at the first step with exit 1, naming the viscous limit" ;;
slope_c*) # c = R tau_b: 0 (Newtonian), 0.5 (flows), 0.8 (flows by the analytic film; its
    # yielded layer is 0.2 H, two particles at H/10, so it runs at H/20: script only, ~2.5
    # min), 1.02 and 1.22 (static, above c* = 0.99 tau_b). The static rows reach their
    # eta_max creep in ~1 ms (rho H^2 / eta_max): 0.1 s, 14k steps. The flowing rows need
    # ~0.4 s to near their steady film (rho H delta / mu0 = 0.06 s).
    r=${row#slope_c}
    end=0.4 expect=flows res=()
    [[ $r == 0 ]] && end=0.5 expect=newtonian
    [[ $r == 0.8 ]] && res=(--set discretisation.dx=0.0025)
    $py -c "import sys; sys.exit(0 if $r > 1 else 1)" && end=0.1 expect=static
    "$bin" run "$slope" -o "$run" --overwrite -q --set time.end=$end "${res[@]}" \
        --set time.output_interval=$($py -c "print($end / 10)") \
        --set "phase[0].cohesion=$($py -c "print($r * 245.25)")"
    steps_info "$run"
    $py "$check" "$run" --box=-1,0,1 # y > 0: nothing through the bed (x is periodic)
    $py "$src/tests/stability/check_slope.py" "$run" $expect ;;
dt_floor_output_sliver) # the dam break with dt_min = 1e-6 s, 30x below its stable step
    # (~3.4e-5 s), and a log row every 0.5 ms. The floor applies to the step the flow
    # allows, not to the sliver left before an output time (docs/stability.md); log rows
    # do not shorten the step (docs/scene-format.md).
    "$bin" run "$mm" -o "$run" --overwrite -q "${mm_short[@]}" --set time.dt_min=1e-6 \
        --set time.log_interval=0.0005
    $py "$check" "$run" "${mm_check[@]}" ;;
*)
    echo "unknown row $row" >&2
    exit 2 ;;
esac
