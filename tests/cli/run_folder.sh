#!/usr/bin/env bash
# A short dam break through `sedisph run`: the run folder holds what docs/output-format.md
# promises, and runs on 1 and 2 threads write byte-identical frames.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
scene=$src/cases/dambreak_martin_moyce/scene.toml
common=(--set discretisation.dx=0.0028575 --set time.end=0.03 --set time.output_interval=0.01 -q)
"$bin" run "$scene" -o "$work/r1" --threads 1 "${common[@]}"
"$bin" run "$scene" -o "$work/r2" --threads 2 "${common[@]}"
for f in run.pvd scene.resolved.toml log.csv summary.json frames/particles_000003.vtu; do
    [[ -s $work/r1/$f ]] || { echo "missing $f"; exit 1; }
done
[[ ! -e $work/r1/frames/particles_000004.vtu ]] || { echo "too many frames"; exit 1; }
[[ $(grep -c "<DataSet" "$work/r1/run.pvd") == 4 ]] || { echo "run.pvd does not list 4 frames"; exit 1; }
ls "$work/r1" "$work/r1/frames" | grep -q '\.tmp' && { echo "temporary file left behind"; exit 1; }
for k in particle_steps_per_second force_evaluations_per_step mean_neighbours pair_evaluations_per_second threads instruction_set active_terms; do
    grep -q "\"$k\"" "$work/r1/summary.json" || { echo "summary.json lacks $k"; exit 1; }
done
grep -q '"threads": 2' "$work/r2/summary.json"
grep -q 'git_revision' "$work/r1/scene.resolved.toml"
for f in "$work"/r1/frames/*.vtu; do
    cmp "$f" "$work/r2/frames/$(basename "$f")" || { echo "frames differ between 1 and 2 threads: $f"; exit 1; }
done
# The resolved scene runs as it is and reproduces the run.
"$bin" run "$work/r1/scene.resolved.toml" -o "$work/r3" --threads 2 -q
cmp "$work/r1/frames/particles_000003.vtu" "$work/r3/frames/particles_000003.vtu"
# `check` prints the scene the run resolves, builder-chosen wall spacing and layers included:
# its output and the run's scene.resolved.toml differ in comments and provenance only.
strip() { grep -v '^#' "$1" | grep -v '^git_revision' | grep -v '^$'; }
"$bin" check "$scene" "${common[@]:0:6}" > "$work/check.toml"
diff <(strip "$work/check.toml") <(strip "$work/r1/scene.resolved.toml") ||
    { echo "sedisph check and scene.resolved.toml disagree"; exit 1; }
grep -q '^layers = 3' "$work/check.toml"
# `--set` takes one value each: written before the scene, it leaves the scene alone.
"$bin" check "${common[@]:0:6}" "$scene" > "$work/check_first.toml"
diff "$work/check.toml" "$work/check_first.toml" || { echo "--set before the scene differs"; exit 1; }
# Refuses to overwrite without --overwrite, and keeps the old run.
set +e; "$bin" run "$scene" -o "$work/r1" "${common[@]}" 2>"$work/err.txt"; rc=$?; set -e
[[ $rc == 2 ]] || { echo "existing run folder without --overwrite: exit $rc, expected 2"; exit 1; }
grep -q "already exists" "$work/err.txt"
[[ -s $work/r1/frames/particles_000003.vtu ]]
echo "run folder OK, 1 and 2 threads identical"
