#!/usr/bin/env bash
# Every bad scene: exit code 2, an error naming the file, and no run folder created.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
n=0
for f in "$src"/tests/bad_scenes/*.toml; do
    set +e
    "$bin" run "$f" -o "$work/out" >"$work/out.txt" 2>"$work/err.txt"
    rc=$?
    set -e
    [[ $rc == 2 ]] || { echo "$f: exit code $rc, expected 2"; cat "$work/err.txt"; exit 1; }
    grep -q "$(basename "$f")" "$work/err.txt" || { echo "$f: error does not name the file"; exit 1; }
    [[ ! -e $work/out ]] || { echo "$f: a run folder was created"; exit 1; }
    n=$((n + 1))
done
# Command-line errors are bad input too.
set +e
"$bin" run "$src/cases/hydrostatic/scene.toml" -o "$work/out" --set time.cfl=9 2>"$work/err.txt"; rc=$?
set -e
[[ $rc == 2 && ! -e $work/out ]] && grep -q -- "--set time.cfl=9" "$work/err.txt"
set +e; "$bin" run 2>/dev/null; rc=$?; set -e
[[ $rc == 2 ]]
"$bin" --help | grep -q run
"$bin" run --help | grep -q -- --threads
echo "$n bad scenes rejected cleanly"
