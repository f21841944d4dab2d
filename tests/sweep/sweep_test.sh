#!/usr/bin/env bash
# `sedisph sweep` end to end on a tiny tank (tests/sweep/tiny): --list-commands prints one
# runnable command per combination and runs nothing; a real 2-run sweep writes
# sweep.csv, sweep.md and pareto.png with the varied values, throughput, memory and the
# expect.toml metric of every run; --collect rebuilds the same table from the folders.
# Usage: sweep_test.sh BIN/sedisph SOURCE_DIR WORK_DIR list|run
set -euo pipefail
bin=$1 src=$2 work=$3 mode=$4
scene=$src/tests/sweep/tiny/scene.toml
rm -rf "$work" && mkdir -p "$work"
case $mode in
list)
    "$bin" sweep "$scene" --vary discretisation.dx=0.01,0.005 --vary "time.cfl=0.1,0.2,0.3" \
        --vary "physics.gravity=[0,-9.81]" -o "$work/s" --list-commands > "$work/cmds.txt"
    cat "$work/cmds.txt"
    [[ $(wc -l < "$work/cmds.txt") == 6 ]] || { echo "expected 6 commands"; exit 1; }
    [[ ! -e $work/s ]] || { echo "--list-commands created the sweep folder"; exit 1; }
    grep -q -- "--set discretisation.dx=0.005 --set time.cfl=0.3 --set 'physics.gravity=\[0,-9.81\]'" \
        "$work/cmds.txt" || { echo "last combination missing or misquoted"; exit 1; }
    grep -q "sedisph-post -q probe" "$work/cmds.txt"
    grep -q "compare --curve" "$work/cmds.txt"
    # Each line runs as it is (the first one, here).
    bash -c "$(head -1 "$work/cmds.txt")"
    [[ -s $work/s/runs/r000/metric_pressure.json ]]
    # A bad value is rejected before anything runs.
    if "$bin" sweep "$scene" --vary time.cfl=0.2,7 -o "$work/bad" 2> "$work/err.txt"; then
        echo "accepted time.cfl=7"; exit 1
    fi
    grep -q "time.cfl" "$work/err.txt"
    [[ ! -e $work/bad ]]
    echo "list-commands OK" ;;
run)
    "$bin" sweep "$scene" --vary discretisation.dx=0.01,0.005 -o "$work/s" --jobs 2 --threads 1
    s=$work/s
    for f in sweep.csv sweep.md pareto.png pareto.py runs/r000/summary.json runs/r001/metric_pressure.json; do
        [[ -s $s/$f ]] || { echo "missing $f"; exit 1; }
    done
    cat "$s/sweep.csv"
    head -1 "$s/sweep.csv" | grep -q "^run,discretisation.dx,status,particles,steps,wall_seconds,particle_steps_per_second,peak_rss_bytes"
    [[ $(grep -c ",completed," "$s/sweep.csv") == 2 ]] || { echo "not 2 completed runs"; exit 1; }
    grep -q "^r001,0.005,completed" "$s/sweep.csv"
    # The metric is finite and small (a still tank: within 5 % of rho g (H - y)).
    /usr/bin/python3 - "$s/sweep.csv" << 'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    e = float(r["error"])
    assert r["error_name"] == "pressure_mean_rel", r["error_name"]
    assert 0 <= e < 0.05, e
    assert float(r["particle_steps_per_second"]) > 0 and float(r["peak_rss_bytes"]) > 1e6
    # A still tank loses no particle; the column is the run's summary.json count.
    assert r["removed_particles"] == "0", r["removed_particles"]
assert any(r["pareto"] == "1" for r in rows)
print("metrics", [r["error"] for r in rows])
PY
    grep -q "| discretisation.dx |" "$s/sweep.md"
    # Both spacings divide the tank (0.2 m x 0.1 m): no warning row.
    if grep -q "Warnings in the runs' logs" "$s/sweep.md"; then echo "a warning row"; exit 1; fi
    cp "$s/sweep.csv" "$work/first.csv"
    "$bin" sweep "$scene" --vary discretisation.dx=0.01,0.005 -o "$s" --collect
    cmp "$s/sweep.csv" "$work/first.csv"
    # Runs of an earlier sweep are not re-labelled: a second sweep into the folder is
    # refused, and --collect under other values marks the run that does not match.
    set +e
    "$bin" sweep "$scene" --vary discretisation.dx=0.01,0.004 -o "$s" --threads 1 2> "$work/err.txt"
    rc=$?
    "$bin" sweep "$scene" --vary discretisation.dx=0.01,0.004 -o "$s" --collect 2>> "$work/err.txt"
    rc2=$?
    set -e
    [[ $rc == 2 ]] || { echo "sweep into an earlier sweep's folder: exit $rc, expected 2"; exit 1; }
    grep -q "holds runs of an earlier sweep" "$work/err.txt"
    [[ $rc2 == 1 ]] || { echo "--collect under other values: exit $rc2, expected 1"; exit 1; }
    grep -q "^r001,0.004,mismatch," "$s/sweep.csv" || { cat "$s/sweep.csv"; exit 1; }
    grep -q "^r000,0.01,completed," "$s/sweep.csv"
    # A value holding a comma and a quote is one CSV field; one holding a '|' is one
    # Markdown cell.
    "$bin" sweep "$scene" --vary 'scene.description="a, b","c \"d\"","e | f"' -o "$work/q" --threads 1
    /usr/bin/python3 - "$work/q/sweep.csv" "$work/q/sweep.md" << 'PY'
import csv, re, sys
rows = list(csv.reader(open(sys.argv[1])))
assert len({len(r) for r in rows}) == 1, [len(r) for r in rows]
assert [r[1] for r in rows[1:]] == ['"a, b"', '"c \\"d\\""', '"e | f"'], rows
table = [l for l in open(sys.argv[2]) if l.startswith("|")]
cells = {len(re.split(r"(?<!\\)\|", l.strip())) for l in table}
assert len(table) == 5 and len(cells) == 1, table
PY
    # A scene with no expect.toml beside it: the sweep says it only times the runs; a later
    # --collect --metrics CASE measures the runs it finds, as the live sweep would have.
    mkdir -p "$work/own" && cp "$scene" "$work/own/scene.toml"
    "$bin" sweep "$work/own/scene.toml" --vary time.cfl=0.2 -o "$work/own/s" --threads 1 > "$work/own.txt"
    grep -q "no expect.toml in .* and no --metrics" "$work/own.txt" || { cat "$work/own.txt"; exit 1; }
    [[ ! -e $work/own/s/pareto.png ]]
    "$bin" sweep "$work/own/scene.toml" --vary time.cfl=0.2 -o "$work/own/s" --collect \
        --metrics "$src/tests/sweep/tiny" > "$work/own.txt"
    grep -q "r000: measured now" "$work/own.txt" || { cat "$work/own.txt"; exit 1; }
    /usr/bin/python3 - "$work/own/s/sweep.csv" << 'PY'
import csv, math, sys
r = list(csv.DictReader(open(sys.argv[1])))[0]
assert r["error_name"] == "pressure_mean_rel" and math.isfinite(float(r["error"])), r
PY
    # SIGINT to the sweep alone: the run in progress is stopped (exit 130, a last frame),
    # no further run starts, the table is written, and the sweep exits 130.
    "$bin" sweep "$scene" --vary time.end=20,21,22 -o "$work/int" --threads 1 > "$work/int.txt" &
    pid=$!
    while [[ ! -e $work/int/runs/r000/frames/particles_000002.vtu ]] && kill -0 $pid 2>/dev/null; do
        sleep 0.02
    done
    kill -INT $pid
    set +e; wait $pid; rc=$?; set -e
    [[ $rc == 130 ]] || { echo "interrupted sweep: exit $rc, expected 130"; exit 1; }
    grep -q "^r000,20,interrupted by signal 2," "$work/int/sweep.csv" || { cat "$work/int/sweep.csv"; exit 1; }
    grep -q "^r002,22,missing," "$work/int/sweep.csv"
    [[ ! -e $work/int/runs/r002 ]] || { echo "a run started after the interrupt"; exit 1; }
    # A varied value that draws a geometry warning (dx = 0.015 m does not divide the 0.2 m x
    # 0.1 m water: its particles end short of the right wall and past the surface) shows in
    # the sweep's output and under its table, named by run; the whole spacing does not.
    "$bin" sweep "$scene" --vary discretisation.dx=0.01,0.015 -o "$work/warn" --threads 1 > "$work/warn.txt"
    grep -q "r001 (2/2) discretisation.dx=0.015: exit 0, .* 2 warning(s)" "$work/warn.txt" || { cat "$work/warn.txt"; exit 1; }
    grep -q "Warnings in the runs' logs" "$work/warn/sweep.md"
    [[ $(grep -c "^- r001: .*spacings from the origin" "$work/warn/sweep.md") == 2 ]] || { cat "$work/warn/sweep.md"; exit 1; }
    if grep -q "^- r000:" "$work/warn/sweep.md"; then echo "r000 warned"; exit 1; fi
    echo "sweep OK" ;;
esac
