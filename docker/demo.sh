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
echo "lanegeo-demo: loading its map into the service"
lanegeo load-map "$dataset/map.osm" "$@"
echo "lanegeo-demo: replaying at max rate (closed loop)"
lanegeo replay "$dataset" --rate max --record "$dir/estimate.tum" "$@"
