#!/usr/bin/env bash
# Does any knob of the model give the paper's "two humps on the sediment surface by
# 0.8 s" (method.md §8)? Runs cases/submerged_landslide_heinrich at its reference dx =
# 0.02 m (one variant: 0.01 m) to t = 0.85 s once per variant below (one model parameter
# changed each), counts the humps of the gravel-water interface at 0.8 s with the measure
# of results.md
# (scripts/heinrich_results.py humps()), and writes
# cases/submerged_landslide_heinrich/humps.md and docs/figures/heinrich_humps.png.
#   scripts/heinrich_humps.sh [--reuse]
# About 20 minutes on 2 cores (15 runs of ~45 s and one of ~8 min at dx = 0.01 m).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin
SCENE=cases/submerged_landslide_heinrich/scene.toml
OUT=runs/heinrich_humps
reuse=no
case ${1-} in
--reuse) reuse=yes ;;
"") ;;
*) echo "usage: $0 [--reuse]" >&2; exit 2 ;;
esac
mkdir -p "$OUT" docs/figures
# name|what it changes (for the table)|--set arguments (space-separated key=value)
variants=(
    "reference|the case as it is|"
    "eta_max_1e4|cap eta_max 1000 -> 10000 Pa s (a stiffer plug)|phase[1].eta_max=10000"
    "m_1000|Papanastasiou m 100 -> 1000 s|phase[1].m=1000"
    "mu0_1|mu0 0.1 -> 1 Pa s|phase[1].mu0=1.0"
    "overburden|yield pressure: overburden in place of effective|phase[1].yield_pressure=overburden"
    "k_0.1|Grenier K 0.05 -> 0.1|physics.interface_k=0.1"
    "stress_form|viscous term in stress form in place of Morris|physics.rheology_form=stress"
    "mu_i|mu(I) friction (d = 5 mm, mu_s = tan 22 deg, mu_2 = 0.7)|phase[1].friction_law=mu_i phase[1].grain_diameter=0.005 phase[1].mu_s=0.404 phase[1].mu_2=0.7"
    "phi_30|phi 22 -> 30 deg|phase[1].friction_angle=30"
    "phi_10|phi 22 -> 10 deg|phase[1].friction_angle=10"
    "free_slip|free-slip slope and bed (no basal friction)|wall[0].free_slip=true"
    "phi_10_free_slip|phi 10 deg on a free-slip slope|phase[1].friction_angle=10 wall[0].free_slip=true"
    "bed_15|bed friction angle 15 deg (phi stays 22 in the bulk)|phase[1].bed_friction_angle=15"
    "bed_10|bed friction angle 10 deg|phase[1].bed_friction_angle=10"
    "dx_0.01|the reference at dx = 0.01 m (is one hump a matter of resolution?)|discretisation.dx=0.01"
    "repulsive|the method's walls: Monaghan-Kos repulsive particles (method.md §5), no wall friction, in place of dynamic mDBC walls|@repulsive"
)
names=()
for v in "${variants[@]}"; do
    IFS='|' read -r name what sets <<<"$v"
    names+=("$name|$what")
    scene=$SCENE
    if [[ $sets == @repulsive ]]; then
        # boundary.wall_density is a dynamic-wall key: the scene without it
        scene=$OUT/$name.toml
        sed '/^wall_density = /d; s/^type = "dynamic"/type = "repulsive"/' "$SCENE" >"$scene"
        grep -q '^type = "repulsive"' "$scene"
        sets=""
    fi
    args=()
    for kv in $sets; do args+=(--set "$kv"); done
    if [[ $reuse == no || ! -f $OUT/$name/summary.json ]]; then
        echo "heinrich_humps: $name" >&2
        $BIN/sedisph run "$scene" -o "$OUT/$name" --overwrite -q --set time.end=0.85 "${args[@]}"
    fi
    $BIN/sedisph-post -q interface "$OUT/$name" --between gravel,water --times 0.8 \
        -o "$OUT/$name/interface_0.8.csv"
done
/usr/bin/python3 scripts/heinrich_humps.py "$OUT" "${names[@]}" \
    >cases/submerged_landslide_heinrich/humps.md
echo "heinrich_humps: wrote cases/submerged_landslide_heinrich/humps.md and docs/figures/heinrich_humps.png" >&2
