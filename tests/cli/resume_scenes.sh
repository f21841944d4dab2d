#!/usr/bin/env bash
# Resume beyond the dam break (tests/cli/resume.sh): a periodic channel of Bingham fluid
# (cases/poiseuille_bingham) and a granular collapse with HBP rheology, overburden yield
# pressure and a moving gate (cases/granular_collapse_lajeunesse), each stopped by SIGINT
# at whatever step it has reached and resumed, and each run to half time and extended with
# --end, write frames byte-identical (cmp) to an uninterrupted run; the collapse also with
# the nonlocal fluidity law (scene_nonlocal.toml), whose fluidity is part of the state.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

# The channel, shortened to 0.1 s: a 125-fold body force (10 m/s^2; c0 raised to 5 m/s to
# keep the Mach number near 0.1) so that the flow moves particles across the period within
# the test (checked below), in 1,300 or so steps. Uncompressed frames, for that check.
bingham=("$src/cases/poiseuille_bingham/scene.toml" --set time.end=0.1
         --set time.output_interval=0.01 --set 'physics.gravity=[10.0, 0.0]'
         --set 'phase[0].c0=5.0' --set output.compress=false -q)
# The collapse, shortened to 0.1 s (the gate clears the column at 0.032 s) and coarsened to
# l0/15 (135 grains, 11,400 steps, the viscous limit of eta_max); the domain is enlarged
# for the thicker walls of the coarse spacing.
granular=("$src/cases/granular_collapse_lajeunesse/scene.toml" --set time.end=0.1
          --set time.output_interval=0.01 --set discretisation.dx=0.0035333
          --set 'domain.min=[-0.02, -0.02]' -q)
nframes=11

source "$(dirname "$0")/resume_lib.sh"

check_scene() { # name, scene arguments...
    local name=$1
    shift
    local w=$work/$name
    "$bin" run "$@" -o "$w/full" --threads 1

    # SIGINT once frame 2 is written (about a fifth of the run): the step in hand is
    # finished, a checkpoint written (exit 130); resume on 2 threads completes the run.
    "$bin" run "$@" -o "$w/int" --threads 2 &
    local pid=$!
    wait_for "$w/int/frames/particles_000002.vtu" $pid
    kill -INT $pid 2>/dev/null || true
    set +e; wait $pid; local rc=$?; set -e
    [[ $rc == 130 ]] || { echo "$name: the interrupted run exited $rc, expected 130"; exit 1; }
    local n
    n=$(grep -c "<DataSet" "$w/int/run.pvd")
    (( n >= 3 && n < nframes )) || { echo "$name: interrupted run.pvd lists $n frames"; exit 1; }
    "$bin" resume "$w/int" --threads 2 -q
    same_frames "$w/full" "$w/int"

    # Half the run, then --end to the full time (a restart at an output time).
    "$bin" run "$@" -o "$w/ext" --threads 2 --set time.end=0.05
    "$bin" resume "$w/ext" --end 0.1 -q
    same_frames "$w/full" "$w/ext"
    echo "$name: SIGINT and --end resumes are byte-identical to the uninterrupted run"
}

check_scene bingham "${bingham[@]}"
# The period was used: some particle left through x = 0.06 and came back in near x = 0.
python3 - "$work/bingham/full/frames" <<'EOF'
import re, struct, sys
def read(path):  # (id -> x) from an uncompressed sedisph frame (UInt64 headers, raw)
    b = open(path, 'rb').read()
    head = b[:b.index(b'<AppendedData')].decode()
    data = b.index(b'_', b.index(b'<AppendedData')) + 1
    def block(name):
        off = int(re.search(r'Name="%s"[^>]*offset="(\d+)"' % name, head).group(1))
        n = struct.unpack_from('<Q', b, data + off)[0]
        return b[data + off + 8:data + off + 8 + n]
    xyz = struct.unpack('<%dd' % (len(block('Points')) // 8), block('Points'))
    ids = struct.unpack('<%dI' % (len(block('id')) // 4), block('id'))
    kinds = block('kind')
    return {i: xyz[3 * k] for k, i in enumerate(ids) if kinds[k] == 0}
first, last = read(sys.argv[1] + '/particles_000000.vtu'), read(sys.argv[1] + '/particles_000010.vtu')
wrapped = [i for i in first if first[i] > 0.045 and last[i] < 0.015]
if not wrapped:
    sys.exit('bingham: no particle crossed the periodic boundary; the test does not test it')
print('bingham: %d of %d fluid particles crossed the periodic boundary' % (len(wrapped), len(first)))
EOF
check_scene granular "${granular[@]}"
# The same collapse with the nonlocal law: the particles carry a fluidity, which the
# checkpoint must keep (without it the continuation restarts g at 0 and differs).
nonlocal=("$src/cases/granular_collapse_lajeunesse/scene_nonlocal.toml" --set time.end=0.1
          --set time.output_interval=0.01 --set discretisation.dx=0.0035333
          --set 'domain.min=[-0.02, -0.02]' -q)
check_scene nonlocal "${nonlocal[@]}"
echo "resume_scenes OK: periodic Bingham channel, granular collapse and its nonlocal variant" \
    "resume bitwise"
