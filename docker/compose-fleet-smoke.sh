#!/usr/bin/env bash
# docker/compose-fleet-smoke.sh IMAGE: runs docker/compose.fleet.yaml as shipped (discovery
# server + two --fleet shards, bridge network lanegeo_fleet) with podman-compose against an
# image already built (e.g. by docker/smoke-test.sh), inside a network namespace of its own
# (unshare -n, as docker/compose-smoke.sh: only lo, podman's bridge and veths may appear):
#   1. `podman-compose up -d --no-build discovery`, its address (podman's CNI bridge resolves
#      no names) as LANEGEO_DISCOVERY_ADDRESS, then `up -d --no-build shard-a shard-b`
#   2. a vehicle container on lanegeo_fleet (LANEGEO_DISCOVERY_ROLE=client): simulates a map
#      and VEHICLES drives into the maps volume, loads the map (both shards answer), replays
#      every drive closed-loop as car1..carN; every frame must get its pose
#   3. /diagnostics: both shards see each other, their vehicles add up to N (the split is
#      the hash's over the shards' ids, <container>-1: printed, not required)
#   4. `down`; network and volume removed
# Exit 0 = passed; non-zero = failed (the reason printed).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
image=${1:?usage: docker/compose-fleet-smoke.sh IMAGE}
vehicles=${LANEGEO_FLEET_SMOKE_VEHICLES:-6}
cache="$root/build/container"
mkdir -p "$cache"
t0=$(date +%s)
say() { echo "compose-fleet-smoke: $*"; }
die() { echo "compose-fleet-smoke: FAIL: $*" >&2; exit 1; }
command -v podman-compose >/dev/null 2>&1 || die "podman-compose is not installed"

if [ "${LANEGEO_COMPOSE_IN_NETNS:-}" != 1 ]; then
  say "inside a network namespace of its own (unshare -n)"
  exec unshare -n env LANEGEO_COMPOSE_IN_NETNS=1 timeout -k 10 600 bash "$0" "$@"
fi
ip link set lo up

compose_file=compose.fleet.yaml project_stem=lanegeo-fleet extra_run_args=""
. "$root/docker/compose-common.sh"

cleanup() { compose_cleanup compose-fleet-down.log lanegeo_fleet "${project}_vehicle"; }
trap cleanup EXIT
logs() { for c in discovery shard-a shard-b; do say "--- $c ---"; "${P[@]}" logs "${project}_${c}_1" 2>&1 | grep -v topic | tail -n 15 || true; done; }

say "up -d --no-build discovery, then the shards with its address (image $image, domain $ROS_DOMAIN_ID)"
"${PC[@]}" up -d --no-build discovery > "$cache/compose-fleet-up.log" 2>&1 ||
  die "podman-compose up discovery failed: $(tail -n 20 "$cache/compose-fleet-up.log")"
LANEGEO_DISCOVERY_ADDRESS=$("${P[@]}" inspect -f '{{range .NetworkSettings.Networks}}{{.IPAddress}}{{end}}' "${project}_discovery_1")
export LANEGEO_DISCOVERY_ADDRESS
say "discovery server at $LANEGEO_DISCOVERY_ADDRESS:11811"
"${PC[@]}" up -d --no-build shard-a shard-b >> "$cache/compose-fleet-up.log" 2>&1 ||
  die "podman-compose up shards failed: $(tail -n 20 "$cache/compose-fleet-up.log")"
for c in discovery shard-a shard-b; do
  "${P[@]}" inspect --format '{{.State.Running}}' "${project}_${c}_1" 2>/dev/null | grep -qx true ||
    { logs; die "container $c is not running"; }
done
say "interfaces while running: $(interfaces)"
check_interfaces

# The vehicle: the lanegeo image as a discovery client, the shards' maps volume at /maps.
vehicle_script='
set -eu
. /usr/local/lib/lanegeo/discovery-env.sh
d=/maps/fleet; rm -rf "$d"; mkdir -p "$d"
lanegeo sim rural --seed 3 --out "$d/base" > /dev/null
k=1; while [ $k -le "$N" ]; do lanegeo sim --map "$d/base/map.osm" --km 0.2 --seed $k --out "$d/car$k" > /dev/null; k=$((k + 1)); done
origin=$(sed -n "s/^ *origin: *{ *lat: *\([-0-9.eE+]*\) *, *lon: *\([-0-9.eE+]*\) *}.*/\1,\2/p" "$d/base/dataset.yaml")
lanegeo load-map "$d/base/map.osm" --origin "$origin" --domain "$ROS_DOMAIN_ID"
pids=""; k=1
while [ $k -le "$N" ]; do
  lanegeo replay "$d/car$k" --namespace car$k --rate max --max-frames 100 --discovery-timeout-ms 30000 \
    --timeout-ms 10000 --domain "$ROS_DOMAIN_ID" > "$d/car$k.out" 2>&1 & pids="$pids $!"; k=$((k + 1))
done
ok=0; for p in $pids; do wait $p || ok=1; done
grep -h "received" "$d"/car*.out
lanegeo echo diagnostics --count 20 --timeout-ms 5000 --domain "$ROS_DOMAIN_ID" |
  sed -n "s/.*lanegeo: fleet .* vehicles=\([0-9]*\) .*shard_id=\([^ ]*\) shards_live=\([0-9]*\).*/shard \2 shards_live=\3 vehicles=\1/p" | sort -u
exit $ok
'
say "vehicle container: $vehicles drives replayed closed-loop through the discovery server"
"${P[@]}" run --rm --name "${project}_vehicle" $limits --health-interval disable --network lanegeo_fleet \
  -v "${project}_maps:/maps" -e ROS_DOMAIN_ID -e N="$vehicles" \
  -e LANEGEO_DISCOVERY_SERVER="$LANEGEO_DISCOVERY_ADDRESS:11811" -e LANEGEO_DISCOVERY_ROLE=client \
  --entrypoint sh "$image" -c "$vehicle_script" > "$cache/compose-fleet-vehicle.log" 2>&1 ||
  { cat "$cache/compose-fleet-vehicle.log"; logs; die "the vehicle container failed"; }
cat "$cache/compose-fleet-vehicle.log"
check_interfaces
# Every replay got all its 100 poses, and both shards served some of the vehicles.
[ "$(grep -c 'sent 100 frames .*received 100 poses' "$cache/compose-fleet-vehicle.log")" = "$vehicles" ] ||
  { logs; die "a vehicle lost poses"; }
served=$(sed -n 's/^shard \([^ ]*\) shards_live=2 vehicles=\([0-9]*\)$/\1 \2/p' "$cache/compose-fleet-vehicle.log" | sort -u)
[ "$(echo "$served" | awk '{ s += $2; n++ } END { print s "/" n }')" = "$vehicles/2" ] ||
  { logs; die "two shards that see each other should serve $vehicles vehicles: [$served]"; }
say "passed in $(( $(date +%s) - t0 )) s"
