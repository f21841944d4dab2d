#!/usr/bin/env bash
# The a = 0.6 granular collapse with the mu(I) friction and mDBC walls
# (cases/granular_collapse_lajeunesse/scene_mu_i.toml) at l0/20, to 0.5 s: the deposit's
# run-out is inside the published band, (L - l0)/l0 = 1.2a-1.8a (sedisph-post compare
# --case: within the band's half-width of its centre, expect.toml), and the top of the
# column at the back wall is not lowered by more than 10 % (experiments: H = h0 for
# a < 0.65; 10 % of h0 is 1.2 spacings at l0/20, the resolution of the height measure).
set -euo pipefail
bin=$1 post=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$bin" run "$src/cases/granular_collapse_lajeunesse/scene_mu_i.toml" -o "$work/run" -q \
    --set discretisation.dx=0.00265 --set time.end=0.5
"$post" -q compare "$work/run" --case "$src/cases/granular_collapse_lajeunesse"
grep -q '"pass": true' "$work/run/metrics.json"
"$post" -q front "$work/run" --phase beads -o "$work/front.csv"
tail -1 "$work/front.csv" | awk -F, '{
    L = $2; H = $3; l0 = 0.053; h0 = 0.0318; a = h0 / l0
    printf "run-out (L - l0)/(l0 a) = %.2f, H/h0 = %.3f\n", (L - l0) / (l0 * a), H / h0
    if (H < 0.9 * h0) { print "the column top is lowered by more than 10 %"; exit 1 }
}'
echo "granular band OK"
