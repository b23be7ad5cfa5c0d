#!/usr/bin/env bash
# docker/compose-smoke.sh IMAGE: runs docker/compose.yaml as shipped (bridge network "dds",
# container-udp.xml profile, multicast discovery) with podman-compose, against an image
# already built (docker/smoke-test.sh calls it after its own demo; it can run alone):
#   1. `podman-compose up -d --no-build lanegeo`: the service; its HEALTHCHECK must pass
#   2. `podman-compose run --rm --no-deps -T demo`: simulate town-rural into the "maps"
#      volume, load its map into the service, replay it, ATE within the demo's bound
#   3. SIGTERM to the service (as `down` sends it): exit code 0; then `down` and cleanup
# All of it inside a network namespace of its own (`unshare -n`): podman's bridge and the
# containers' veths are created in it, next to a loopback; it has no other interface, so no
# DDS packet (multicast discovery included) can leave on a real one. The script lists the
# namespace's interfaces and fails if any other kind appears.
# podman-compose 1.0.3 (Debian 12) ignores `profiles`, `name:` and `stop_grace_period`:
# the services are named on the command line, the project with -p and the stop timeout
# with -t. podman's flags are those of smoke-test.sh (no systemd, no CAP_SYS_RESOURCE).
# Exit 0 = passed; non-zero = failed (the reason printed).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
image=${1:?usage: docker/compose-smoke.sh IMAGE}
cache="$root/build/container"
mkdir -p "$cache"
t0=$(date +%s)
say() { echo "compose-smoke: $*"; }
die() { echo "compose-smoke: FAIL: $*" >&2; exit 1; }

command -v podman-compose >/dev/null 2>&1 ||
  die "podman-compose is not installed (Debian podman-compose, in cmake/debian-packages.txt)"
command -v unshare >/dev/null 2>&1 || die "unshare (util-linux) is missing"

if [ "${LANEGEO_COMPOSE_IN_NETNS:-}" != 1 ]; then
  # Re-run this script inside a new network namespace (root only: unshare -n).
  say "podman-compose $(podman-compose version 2>/dev/null | sed -n 's/^podman-composer* version *//p' | head -n 1)," \
      "inside a network namespace of its own (unshare -n)"
  exec unshare -n env LANEGEO_COMPOSE_IN_NETNS=1 bash "$0" "$@"
fi
ip link set lo up

compose_file=compose.yaml project_stem=lanegeo-compose extra_run_args="--health-interval disable"
. "$root/docker/compose-common.sh"
service="${project}_lanegeo_1"

cleanup() { compose_cleanup compose-down.log lanegeo_dds "$service"; }
trap cleanup EXIT
service_logs() { say "--- lanegeo-service log ---"; "${P[@]}" logs "$service" 2>&1 | tail -n 40 || true; }

say "interfaces before: $(interfaces)"
say "up -d --no-build lanegeo (image $image, domain $ROS_DOMAIN_ID, network lanegeo_dds)"
"${PC[@]}" up -d --no-build lanegeo > "$cache/compose-up.log" 2>&1 ||
  die "podman-compose up failed: $(tail -n 20 "$cache/compose-up.log")"
"${P[@]}" inspect --format '{{.State.Running}}' "$service" 2>/dev/null | grep -qx true ||
  { cat "$cache/compose-up.log"; die "the service container $service is not running"; }

healthy=""
for _ in $(seq 1 12); do
  "${P[@]}" healthcheck run "$service" > /dev/null 2>&1 && { healthy=yes; break; }
  [ "$("${P[@]}" inspect --format '{{.State.Running}}' "$service")" = true ] ||
    { service_logs; die "lanegeo-service exited during start-up"; }
  sleep 5
done
[ -n "$healthy" ] || { service_logs; die "the service never became healthy (lanegeo status over the bridge)"; }
say "health check: healthy ($("${P[@]}" exec "$service" lanegeo-healthcheck 2>&1 | tail -n 1))"
say "interfaces while running: $(interfaces)"
check_interfaces

say "run --rm --no-deps -T demo (lanegeo-demo /maps/demo over the bridge)"
"${PC[@]}" run --rm --no-deps -T demo < /dev/null > "$cache/compose-demo.log" 2>&1 || true
grep '^lanegeo-demo:' "$cache/compose-demo.log" || true
# podman-compose 1.0.3's `run` does not return the container's exit code; it prints it.
grep -q '^lanegeo-demo: passed' "$cache/compose-demo.log" && grep -qx 'exit code: 0' "$cache/compose-demo.log" ||
  { tail -n 30 "$cache/compose-demo.log"; service_logs; die "the demo failed (log: $cache/compose-demo.log)"; }
check_interfaces

say "stopping lanegeo-service (SIGTERM, 20 s)"
"${P[@]}" stop -t 20 "$service" > /dev/null
code=$("${P[@]}" inspect --format '{{.State.ExitCode}}' "$service")
service_logs
[ "$code" = 0 ] || die "lanegeo-service exited with $code after SIGTERM (expected 0)"
say "passed in $(( $(date +%s) - t0 )) s"
