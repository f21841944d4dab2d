#!/usr/bin/env bash
# A real (coarse) dam break through every sedisph-post subcommand: each must succeed and
# write what docs/postprocess.md says, with values that make physical sense.
set -euo pipefail
bin=$1 post=$2 src=$3 work=$4 pvsite=${5:-}
rm -rf "$work" && mkdir -p "$work"
run=$work/run
"$bin" run "$src/cases/dambreak_martin_moyce/scene.toml" -o "$run" -q \
    --set discretisation.dx=0.0028575 --set time.end=0.1 --set time.output_interval=0.02
P() { "$post" -q "$@"; }
ref=$src/cases/dambreak_martin_moyce/damBreak_MartinMoyce1952_Table2_front_n2eq2_a2.25in.csv

P front "$run" --phase water --nondim martin-moyce -o "$work/front.csv"
# The front advances: Z at the last frame > 1.5 (T = 1.85).
awk -F, '!/^#/ && NR > 1 { z = $7 } END { exit !(z > 1.5) }' <(grep -v '^#' "$work/front.csv")
P compare --curve "$work/front.csv" --x-column T --y-column Z --reference "$ref" --json "$work/cmp.json"
grep -q '"rmse"' "$work/cmp.json"
P surface "$run" --phase water --times 0.02,0.1 -o "$work/surface.csv"
[[ $(grep -vc '^#' "$work/surface.csv") -gt 20 ]]
P probe "$run" --at "0.01,0.005;0.2,0.005" --fields pressure,velocity -o "$work/probe.csv"
P probe "$run" --gauge 0.03 -o "$work/gauge.csv"
P field "$run" --time 0.06 --grid 0.005 -o "$work/field.vti"
[[ -s $work/field.vti && -s $work/field.csv ]]
# interface needs two phases: a single-phase run is a clear error (exit 2), not a crash.
set +e
P interface "$run" --between water,sediment --all -o "$work/interface.csv" 2>"$work/err.txt"; rc=$?
set -e
[[ $rc == 2 ]] || { echo "interface on one phase: exit code $rc, expected 2"; exit 1; }
grep -qi "sediment" "$work/err.txt" || { echo "interface error does not name the phase"; exit 1; }
# A run written without the kind array cannot tell its walls from its fluid: a clear error
# (exit 2) rather than a front and a bed taken from the wall particles.
"$bin" run "$src/cases/dambreak_martin_moyce/scene.toml" -o "$work/nokind" -q \
    --set discretisation.dx=0.0028575 --set time.end=0.01 --set 'output.fields=["velocity","pressure"]'
set +e
P front "$work/nokind" --phase water -o "$work/nokind.csv" 2>"$work/err.txt"; rc=$?
set -e
[[ $rc == 2 && ! -e $work/nokind.csv ]] || { echo "front without kind: exit $rc, expected 2"; exit 1; }
grep -q "wall particles but no kind array" "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
P figure front --curve "$work/front.csv" --x-column T --y-column Z --reference "$ref" -o "$work/front.png"
# Several curves with labels and two references; a label count that does not match the
# curves is a clear error (exit 2) and writes nothing.
P figure front --curve "$work/front.csv" --label "run" --curve "$work/front.csv" --label "again" \
    --x-column T --y-column Z --reference "$ref" --reference "$ref" --x-max 1.5 -o "$work/front2.png"
[[ $(head -c 4 "$work/front2.png" | od -An -c | tr -d ' ') == '211PNG' ]] ||
    { echo "front2.png is not a PNG"; exit 1; }
set +e
P figure front --curve "$work/front.csv" --curve "$work/front.csv" --label "one" \
    -o "$work/front3.png" 2>"$work/err.txt"; rc=$?
set -e
[[ $rc == 2 && ! -e $work/front3.png ]] || { echo "label mismatch: exit $rc, expected 2"; exit 1; }
grep -q -- "--label" "$work/err.txt" || { echo "label mismatch error does not name --label"; exit 1; }
P figure surface --curve "$work/surface.csv" -o "$work/surface.png"
P figure snapshot "$run" --time 0.06 -o "$work/snapshot.png"
for f in front surface snapshot; do
    [[ $(head -c 8 "$work/$f.png" | od -An -c | tr -d ' ') == '211PNG\r\n032\n' ]] ||
        { echo "$f.png is not a PNG"; exit 1; }
done
P paraview "$run"
[[ -s $run/view.py ]]
if [[ -n $pvsite && -x ${pvsite%/lib/python3/dist-packages}/bin/pvpython ]]; then
    "${pvsite%/lib/python3/dist-packages}/bin/pvpython" "$src/tests/cli/pv_run.py" "$pvsite" \
        "$run/view.py" --check
    # The field grid carries its frame's time (the 0.06 s frame), which ParaView reads.
    "${pvsite%/lib/python3/dist-packages}/bin/pvpython" "$src/tests/cli/pv_field_check.py" \
        "$pvsite" "$work/field.vti" 0.06
fi
echo "every sedisph-post subcommand ran on a real dam break"
