#!/usr/bin/env bash
# sedisph-post compare RUN --case CASE on a real coarse dam break: every [[metric]] of
# expect.toml, metrics.json written, exit 0 within tolerance and 1 above it.
set -euo pipefail
bin=$1 post=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$bin" run "$src/cases/dambreak_martin_moyce/scene.toml" -o "$work/run" -q \
    --set discretisation.dx=0.0028575 --set time.end=0.12 --set time.output_interval=0.01
"$post" -q compare "$work/run" --case "$src/cases/dambreak_martin_moyce" > "$work/verdict.txt"
# -q silences progress, not the verdict.
grep -q '^compare --case: front: .* PASS' "$work/verdict.txt" || { cat "$work/verdict.txt"; exit 1; }
grep -q '"front"' "$work/run/metrics.json"
grep -q '"pass": true' "$work/run/metrics.json"
# A case whose tolerance the run cannot meet: exit code 1, metrics.json says so.
mkdir -p "$work/strict"
cp "$src/cases/dambreak_martin_moyce/"*.csv "$work/strict/"
sed 's/^tolerance = .*/tolerance = 1e-6/' "$src/cases/dambreak_martin_moyce/expect.toml" > "$work/strict/expect.toml"
set +e
"$post" -q compare "$work/run" --case "$work/strict" --json "$work/strict.json"; rc=$?
set -e
[[ $rc == 1 ]] || { echo "exit code $rc, expected 1"; exit 1; }
grep -q '"pass": false' "$work/strict.json"
# A missing expect.toml is bad input.
set +e
"$post" -q compare "$work/run" --case "$work/nowhere" 2>"$work/err.txt"; rc=$?
set -e
[[ $rc == 2 ]] && grep -q "expect.toml" "$work/err.txt"
echo "compare --case OK"
