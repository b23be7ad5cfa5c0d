#!/bin/sh
# make demo: the real thing, over DDS on the loopback profile.
#   1 lanegeo sim town-rural         -> a dataset (map, odometry, detections, ground truth)
#   2 lanegeo-service                -> started with that map, loopback profile, own domain
#   3 lanegeo replay --rate max      -> every frame published, its pose recorded (closed loop)
#   4 SIGTERM to the service (by PID), clean exit expected
#   5 lanegeo eval                   -> ATE/RPE table: Odometry, the offline full method and
#                                       the poses the service returned; SVG plot
# Usage: clients/demo.sh BUILD_DIR
set -eu
build=${1:-build}
bin="$build/bin"
out="$build/demo"
domain=${LANEGEO_DEMO_DOMAIN:-42}
rm -rf "$out"
mkdir -p "$out"

echo "== 1. simulating the town-rural scenario"
"$bin/lanegeo" sim town-rural --out "$out/town-rural"

cat > "$out/service.yaml" <<YAML
# Written by clients/demo.sh: the demo's service configuration.
service:
  domain_id: $domain
maps:
  allowed_dirs: [town-rural]
  startup: town-rural/map.osm
  projection: {type: local, origin: {lat: 49.0, lon: 8.4}}
YAML

echo "== 2. starting lanegeo-service (domain $domain, loopback profile)"
"$bin/lanegeo-service" --config "$out/service.yaml" 2> "$out/service.log" &
service_pid=$!
trap 'kill -TERM $service_pid 2>/dev/null || true' EXIT INT TERM

echo "== 3. replaying over DDS at max rate (closed loop)"
"$bin/lanegeo" replay "$out/town-rural" --rate max --record "$out/service_estimate.tum" \
  --domain "$domain"

echo "== 4. stopping the service"
kill -TERM "$service_pid"
status=0
wait "$service_pid" || status=$?
trap - EXIT INT TERM
cat "$out/service.log"
if [ "$status" -ne 0 ]; then
  echo "demo: lanegeo-service exited with $status" >&2
  exit 1
fi

echo "== 5. evaluating"
"$bin/lanegeo" eval "$out/town-rural" --methods self_tuning_cov \
  --estimate "lanegeo-service=$out/service_estimate.tum" --out "$out/eval"
echo "demo: tables in $out/eval/results.md, plot in $out/eval/"
