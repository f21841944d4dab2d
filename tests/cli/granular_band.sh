#!/usr/bin/env bash
# The a = 0.6 granular collapse with the mu(I) friction and mDBC walls
# (cases/granular_collapse_lajeunesse/scene_mu_i.toml) at l0/20, to 0.5 s: the deposit's
# run-out is inside the published band, (L - l0)/l0 = 1.2a-1.8a (sedisph-post compare
# --case: within the band's half-width of its centre, expect.toml), and the top of the
# column at the back wall is not lowered by more than 1.5 spacings (experiments: H = h0
# for a < 0.65). Measured (2026-12-24: walls that keep the front beads out of the bed,
# boundary.wall_continuity = "wall_line", and mu_s = tan 22 deg, the beads' phi): 1.65a,
# H = 0.920 h0 at l0/20, 1.69a at l0/30 and 1.68a, H = 0.970 h0 at l0/40: the top is
# lowered by 0.96 and 0.72 spacings, an error of the spacing's order, so the bound is in
# spacings (1.5 dx = 0.125 h0 here). The band's lower edge is 0.45a below, its upper edge
# 0.15a above. How much of this is mu_s: with Jop et al.'s mu_s = 0.38 (6 % less) the run
# gives 1.74a here and 1.90a at l0/30 (cases/granular_collapse_lajeunesse/README.md, "mu_s").
# A fifth argument names another scene of the case: scene_nonlocal.toml, the nonlocal
# fluidity law with mu(I) as its local law, measured 1.67a, H = 0.898 h0 here (1.2 dx
# lowered), 1.72a at l0/30 and 1.64a, H = 0.969 h0 at l0/40 (README, "The nonlocal law").
set -euo pipefail
bin=$1 post=$2 src=$3 work=$4 scene=${5:-scene_mu_i.toml}
rm -rf "$work" && mkdir -p "$work"
"$bin" run "$src/cases/granular_collapse_lajeunesse/$scene" -o "$work/run" -q \
    --set discretisation.dx=0.00265 --set time.end=0.5
"$post" -q compare "$work/run" --case "$src/cases/granular_collapse_lajeunesse"
grep -q '"pass": true' "$work/run/metrics.json"
"$post" -q front "$work/run" --phase beads -o "$work/front.csv"
tail -1 "$work/front.csv" | awk -F, '{
    L = $2; H = $3; l0 = 0.053; h0 = 0.0318; a = h0 / l0
    printf "run-out (L - l0)/(l0 a) = %.2f, H/h0 = %.3f\n", (L - l0) / (l0 * a), H / h0
    if (H < h0 - 1.5 * 0.00265) { print "the column top is lowered by more than 1.5 dx"; exit 1 }
}'
echo "granular band OK"
