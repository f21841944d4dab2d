#!/usr/bin/env bash
# Runtime faults through `sedisph run`: particles leaving the domain are removed and
# counted (never a crash, even when all of them leave); a density past [limits] or a time
# step below dt_min ends the run with exit code 1, a message naming the particle, its
# position and the quantity, every finished frame valid, and a checkpoint that resume reads.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
dam=$src/cases/dambreak_martin_moyce/scene.toml
common=(--set discretisation.dx=0.0028575 --set time.output_interval=0.01 --set time.end=0.1 -q)

frames_valid() { # run folder, expected number of frames
    local n
    n=$(grep -c "<DataSet" "$1/run.pvd")
    [[ $n == "$2" ]] || { echo "$1/run.pvd lists $n frames, expected $2"; exit 1; }
    for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$1/run.pvd"); do
        tail -c 16 "$1/$f" | grep -q "</VTKFile>" || { echo "$1/$f is not a complete frame"; exit 1; }
    done
    ls "$1" "$1/frames" | grep -q '\.tmp' && { echo "temporary file left in $1"; exit 1; }
    return 0
}
last_removed() { tail -n 1 "$1/log.csv" | cut -d, -f6; }

# 1. The front runs off the end of the floor: particles removed, run completes.
"$bin" run "$src/tests/scenes/escape.toml" -o "$work/escape" > "$work/escape.txt" 2> "$work/escape_err.txt"
[[ $(last_removed "$work/escape") -gt 0 ]] || { echo "log.csv reports no removed particle"; exit 1; }
# ... and says so: once on stderr when it starts, and in the closing line.
[[ $(grep -c "particle(s) left the domain and were removed" "$work/escape_err.txt") == 1 ]] ||
    { cat "$work/escape_err.txt"; exit 1; }
grep -q "^sedisph: completed: .* $(last_removed "$work/escape") particle(s) left the domain" "$work/escape.txt" ||
    { cat "$work/escape.txt"; exit 1; }
grep -Eq '"removed_particles": [1-9]' "$work/escape/summary.json"
grep -q '"status": "completed"' "$work/escape/summary.json"
frames_valid "$work/escape" 7

# ... but a lifted gate that leaves the domain is a moving wall out of the flow: a note,
# not the warning about the flow (the granular collapse's gate at 4 m/s clears the 0.2 m
# domain top by 0.06 s).
"$bin" run "$src/cases/granular_collapse_lajeunesse/scene.toml" -o "$work/gate" \
    --set discretisation.dx=0.00265 --set time.end=0.1 --set time.output_interval=0.05 \
    --set "motion[0].velocity=[0.0, 4.0]" > "$work/gate.txt" 2> "$work/gate_err.txt"
grep -q "particle(s) of a moving wall left the domain and were removed" "$work/gate_err.txt" ||
    { cat "$work/gate_err.txt"; exit 1; }
grep -q "fluid particle(s) left" "$work/gate_err.txt" && { cat "$work/gate_err.txt"; exit 1; }
grep -q "left the domain (0 fluid)" "$work/gate.txt" || { cat "$work/gate.txt"; exit 1; }

# 2. No walls: every particle falls out; the run goes on to the end with none left.
"$bin" run "$src/tests/scenes/free_fall.toml" -o "$work/fall" -q
grep -q '"removed_particles": 200' "$work/fall/summary.json"
grep -q '"particles": 0,' "$work/fall/summary.json"
[[ $(last_removed "$work/fall") == 200 ]]
frames_valid "$work/fall" 6

# 3. Density above limits.max_density_ratio (the dam break reaches 1.0021 at t = 0.05 s).
expect_fault() { # folder, expected frames, message pattern
    grep -q '"status": "fault"' "$1/summary.json" || { echo "$1: status is not fault"; exit 1; }
    grep -q "$3" "$work/err.txt" || { echo "$1: message lacks '$3'"; cat "$work/err.txt"; exit 1; }
    grep -q "$3" "$1/summary.json" || { echo "$1: summary.json lacks '$3'"; exit 1; }
    frames_valid "$1" "$2"
    [[ -s $1/checkpoint.bin ]] || { echo "$1: no checkpoint after the fault"; exit 1; }
}
set +e
"$bin" run "$dam" -o "$work/dense" "${common[@]}" --set limits.max_density_ratio=1.002 2>"$work/err.txt"
rc=$?
set -e
[[ $rc == 1 ]] || { echo "density fault: exit $rc, expected 1"; exit 1; }
expect_fault "$work/dense" 5 "density ratio rho/rho0 above limits.max_density_ratio = 1.002: 1.002.* on particle id [0-9]* at (0.*) at t = 0.05 s"
# The checkpoint is the last frame's state: resume reads it and meets the same fault.
# That frame's file is removed first, as if its flush had failed after the run went on
# (frames are flushed and renamed on a background thread): resume writes it again from
# the checkpoint, byte for byte.
last=$(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$work/dense/run.pvd" | tail -n 1)
mv "$work/dense/$last" "$work/dense_last_frame.vtu"
set +e
"$bin" resume "$work/dense" -q 2>"$work/err2.txt"
rc=$?
set -e
[[ $rc == 1 ]] || { echo "resume of a faulted run: exit $rc, expected 1"; cat "$work/err2.txt"; exit 1; }
diff <(grep -o "on particle id [0-9]*" "$work/err.txt") <(grep -o "on particle id [0-9]*" "$work/err2.txt")
frames_valid "$work/dense" 5
cmp "$work/dense/$last" "$work/dense_last_frame.vtu" || { echo "resume did not rewrite $last as it was"; exit 1; }

# 4. Density below limits.min_density_ratio.
set +e
"$bin" run "$dam" -o "$work/thin" "${common[@]}" --set limits.min_density_ratio=0.9995 2>"$work/err.txt"
rc=$?
set -e
[[ $rc == 1 ]] || { echo "low density fault: exit $rc, expected 1"; exit 1; }
expect_fault "$work/thin" 3 "density ratio rho/rho0 below limits.min_density_ratio = 0.9995: 0.999.* on particle id"

# 5. Time step below dt_min during the run: dt_min = 3.4e-5 s is just under the acoustic
# step at rest (cfl h / c0 = 3.43e-5 s), which the flow's signal speed (c0 + max mu)
# pushes below it at t = 0.02 s, after two frames.
set +e
"$bin" run "$dam" -o "$work/dt" "${common[@]}" --set time.dt_min=3.4e-5 2>"$work/err.txt"
rc=$?
set -e
[[ $rc == 1 ]] || { echo "dt floor: exit $rc, expected 1"; exit 1; }
expect_fault "$work/dt" 2 "fell below the floor dt_min.*set by particle id [0-9]* at (0.*): signal speed"
# A dt_min above the acoustic step at rest could only fail at the first step: the scene is
# refused before anything is written, naming the speed of sound's key.
set +e
"$bin" run "$dam" -o "$work/dt1" "${common[@]}" --set time.dt_min=1e-3 2>"$work/err.txt"
rc=$?
set -e
[[ $rc == 2 ]] || { echo "dt floor at rest: exit $rc, expected 2"; exit 1; }
grep -q "phase\[0\].max_speed: .*below time.dt_min" "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
[[ ! -e $work/dt1 ]] || { echo "dt floor at rest: a run folder was written"; exit 1; }

# 6. The limits are scene keys: they round-trip through scene.resolved.toml.
grep -q "^max_density_ratio = 1.002$" "$work/dense/scene.resolved.toml"
grep -q "^min_density_ratio = 0.5$" "$work/dense/scene.resolved.toml"
echo "faults OK: escapes counted, density and dt faults reported with exit 1"
