#!/bin/sh
# lanegeo-demo [DIR]: the lanegeo demo from inside the image, against a running
# lanegeo-service in the same DDS domain (ROS_DOMAIN_ID, LANEGEO_NAMESPACE, the profile of
# LANEGEO_DDS_PROFILE). DIR must be inside the service's /maps (default /maps/demo).
#   1. lanegeo sim town-rural: the scenario with its fixed seed, as a dataset in DIR
#   2. lanegeo load-map: the service loads the dataset's map
#   3. lanegeo replay --rate max: closed loop, every frame's pose recorded
#   4. the ATE of the recorded poses against the ground truth; exit 1 above the bound
set -eu
dir=${1:-/maps/demo}
dataset="$dir/town-rural"
set -- --domain "${ROS_DOMAIN_ID:-0}"
[ -n "${LANEGEO_NAMESPACE:-}" ] && set -- "$@" --namespace "$LANEGEO_NAMESPACE"

rm -rf "$dataset"
mkdir -p "$dir"
echo "lanegeo-demo: simulating town-rural into $dataset"
lanegeo sim town-rural --out "$dataset"
# The map's projection origin, from dataset.yaml ("origin: {lat: 49, lon: 8.4}").
origin=$(sed -n 's/^ *origin: *{ *lat: *\([-0-9.eE+]*\) *, *lon: *\([-0-9.eE+]*\) *}.*/\1,\2/p' \
  "$dataset/dataset.yaml")
[ -n "$origin" ] || { echo "lanegeo-demo: no projection origin in $dataset/dataset.yaml" >&2; exit 1; }
echo "lanegeo-demo: loading its map into the service (origin $origin)"
lanegeo load-map "$dataset/map.osm" --origin "$origin" "$@"
echo "lanegeo-demo: replaying at max rate (closed loop)"
lanegeo replay "$dataset" --rate max --record "$dir/estimate.tum" "$@"

# 4. ATE as dataset-format.md defines it (lanegeo::eval::evaluateTrajectory): estimated
#    poses matched to the ground-truth pose of the nearest stamp within 5 ms, RMSE of the
#    2-D position error, no alignment; coverage = matched / ground-truth frames.
bound=${LANEGEO_DEMO_ATE_BOUND_M:-0.10}
min_coverage=${LANEGEO_DEMO_MIN_COVERAGE:-0.95}
awk -v bound="$bound" -v min_cov="$min_coverage" '
  function abs(v) { return v < 0 ? -v : v }
  /^[ \t]*(#|$)/ { next }
  FNR == NR { gt_n++; gt_t[gt_n] = $1; gt_x[gt_n] = $2; gt_y[gt_n] = $3; next }
  {
    t = $1
    while (j < gt_n && gt_t[j + 1] <= t) j++
    best = 0
    if (j >= 1 && abs(gt_t[j] - t) <= 0.005) best = j
    if (j < gt_n && abs(gt_t[j + 1] - t) <= 0.005 && (best == 0 || abs(gt_t[j + 1] - t) < abs(gt_t[best] - t))) best = j + 1
    est_n++
    if (best == 0 || (best in used)) next
    used[best] = 1
    dx = $2 - gt_x[best]; dy = $3 - gt_y[best]
    sq += dx * dx + dy * dy; matched++
  }
  END {
    if (matched == 0) { print "lanegeo-demo: FAIL: no recorded pose matches the ground truth"; exit 1 }
    ate = sqrt(sq / matched); cov = matched / gt_n
    printf "lanegeo-demo: ATE %.3f m over %d matched frames (coverage %.1f %% of %d), bound %.3f m\n", ate, matched, 100 * cov, gt_n, bound
    if (ate > bound) { print "lanegeo-demo: FAIL: ATE above the bound"; exit 1 }
    if (cov < min_cov) { printf "lanegeo-demo: FAIL: coverage below %.0f %%\n", 100 * min_cov; exit 1 }
    print "lanegeo-demo: passed"
  }' "$dataset/groundtruth.tum" "$dir/estimate.tum"
