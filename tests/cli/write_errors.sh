#!/usr/bin/env bash
# Output that cannot be written: an unwritable run folder, a frames folder that becomes
# read-only mid-run, and a disk that fills up. Each ends with exit code 3 and a clear
# message; run.pvd lists only complete frames, no partial frame or temporary file is left,
# and (once the folder is writable again) resume finishes the run bitwise as if nothing
# had happened.
#
# Read-only folders: chmod for a normal user; as root (chmod does not stop root) a
# read-only bind mount. The full disk is a 300 KiB tmpfs (root only). Parts that this
# machine cannot set up are reported as skipped, never silently passed.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
scene=$src/cases/dambreak_martin_moyce/scene.toml
common=(--set discretisation.dx=0.0028575 --set time.output_interval=0.01 --set time.end=0.12 -q)
mounts=()
cleanup() {
    for ((k = ${#mounts[@]} - 1; k >= 0; k--)); do umount "${mounts[k]}" 2>/dev/null || true; done
    chmod -R u+w "$work" 2>/dev/null || true
}
trap cleanup EXIT

can_mount=0
if [[ $(id -u) == 0 ]]; then
    mkdir -p "$work/probe"
    if mount -t tmpfs -o size=64k tmpfs "$work/probe" 2>/dev/null; then
        umount "$work/probe"
        can_mount=1
    fi
fi
make_readonly() { # folder
    if [[ $(id -u) != 0 ]]; then
        chmod a-w "$1"
    elif ((can_mount)); then
        mount --bind "$1" "$1" && mounts+=("$1") && mount -o remount,bind,ro "$1"
    else
        return 1
    fi
}
make_writable() {
    if [[ $(id -u) != 0 ]]; then chmod u+w "$1"; else umount "$1" && unset 'mounts[-1]'; fi
}
complete_frames() { # run folder: every listed frame is whole, nothing half-written is left
    for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$1/run.pvd"); do
        tail -c 16 "$1/$f" | grep -q "</VTKFile>" || { echo "$1/$f is not a complete frame"; exit 1; }
    done
    if ls "$1" "$1/frames" | grep -q '\.tmp'; then echo "temporary file left in $1"; exit 1; fi
    for f in "$1"/frames/*.vtu; do
        grep -q "file=\"frames/$(basename "$f")\"" "$1/run.pvd" || { echo "unlisted frame $f"; exit 1; }
    done
}
skipped=0

"$bin" run "$scene" -o "$work/full" --threads 2 "${common[@]}"

# 1. The run folder's parent is read-only: exit 3, nothing written.
mkdir -p "$work/ro"
if make_readonly "$work/ro"; then
    set +e; "$bin" run "$scene" -o "$work/ro/run" "${common[@]}" 2>"$work/err.txt"; rc=$?; set -e
    [[ $rc == 3 ]] || { echo "read-only folder: exit $rc, expected 3"; cat "$work/err.txt"; exit 1; }
    grep -q "cannot create run folder" "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
    [[ ! -e $work/ro/run ]]
    make_writable "$work/ro"
else
    echo "SKIPPED part 1: root without mount: cannot make a folder read-only"; skipped=1
fi

# 2. The frames folder becomes read-only after frame 2: exit 3, status write_error, the
#    frames so far intact; writable again, resume completes the run bitwise.
"$bin" run "$scene" -o "$work/mid" --threads 2 "${common[@]}" &
pid=$!
while [[ ! -e $work/mid/frames/particles_000002.vtu ]] && kill -0 $pid 2>/dev/null; do sleep 0.01; done
if make_readonly "$work/mid/frames"; then
    set +e; wait $pid; rc=$?; set -e
    if [[ $rc == 0 ]]; then
        echo "SKIPPED part 2: the run finished before the folder became read-only"; skipped=1
        make_writable "$work/mid/frames"
    else
        [[ $rc == 3 ]] || { echo "read-only frames: exit $rc, expected 3"; exit 1; }
        grep -q '"status": "write_error"' "$work/mid/summary.json"
        grep -q 'cannot' "$work/mid/summary.json"
        make_writable "$work/mid/frames"
        complete_frames "$work/mid"
        n=$(grep -c "<DataSet" "$work/mid/run.pvd")
        ((n >= 3 && n < 13)) || { echo "read-only frames: run.pvd lists $n frames"; exit 1; }
        "$bin" resume "$work/mid" -q
        for f in "$work"/full/frames/*.vtu; do
            cmp "$f" "$work/mid/frames/$(basename "$f")" || { echo "resume after write error differs"; exit 1; }
        done
        cmp "$work/full/run.pvd" "$work/mid/run.pvd"
    fi
else
    wait $pid || true
    echo "SKIPPED part 2: root without mount: cannot make a folder read-only"; skipped=1
fi

# 3. The disk fills up: a 300 KiB tmpfs holds frame 0 to 3 or so, then a frame fails.
if ((can_mount)); then
    mkdir -p "$work/tiny"
    mount -t tmpfs -o size=300k tmpfs "$work/tiny" && mounts+=("$work/tiny")
    set +e; "$bin" run "$scene" -o "$work/tiny/run" "${common[@]}" 2>"$work/err.txt"; rc=$?; set -e
    [[ $rc == 3 ]] || { echo "full disk: exit $rc, expected 3"; cat "$work/err.txt"; exit 1; }
    grep -qi "disk full\|no space" "$work/err.txt" || { echo "full disk: unclear message"; cat "$work/err.txt"; exit 1; }
    complete_frames "$work/tiny/run"
    n=$(grep -c "<DataSet" "$work/tiny/run/run.pvd")
    ((n >= 1 && n < 13)) || { echo "full disk: run.pvd lists $n frames"; exit 1; }
    for f in "$work"/tiny/run/frames/*.vtu; do
        cmp "$f" "$work/full/frames/$(basename "$f")" || { echo "full disk: a kept frame differs"; exit 1; }
    done
else
    echo "SKIPPED part 3: no tmpfs (needs root and mount)"; skipped=1
fi
echo "write errors OK (skipped parts: $skipped)"
