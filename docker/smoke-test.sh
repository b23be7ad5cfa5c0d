#!/usr/bin/env bash
# docker/smoke-test.sh: builds the lanegeo image and runs it (called by .ci/run after
# `make test`).
#   1. container engine: Docker when a Docker engine answers, otherwise podman (installed
#      with apt-get together with runc and debootstrap when missing)
#   2. base image debian:bookworm: used when present; otherwise made locally with
#      `debootstrap --variant=minbase bookworm` from this machine's own Debian mirror (read
#      from its APT sources) and imported; the tarball is cached in build/container/
#   3. image build (docker/Dockerfile, context = repository root, host network for apt)
#   4. inside the image, host network, loopback-only DDS profile: `lanegeo selftest`, then
#      the demo: lanegeo-service in one container, health check, `lanegeo replay` of the
#      town-rural scenario from another, ATE checked against the demo's bound, clean stop
#   5. podman: docker/compose.yaml as shipped, with podman-compose, inside a network
#      namespace of its own (docker/compose-smoke.sh): service, health check, demo, stop;
#      then docker/compose.fleet.yaml (docker/compose-fleet-smoke.sh): discovery server, two
#      --fleet shards, six vehicles replayed through them
# Exit 0 = passed, or skipped because no container can be started on this machine at all
# (the reason is printed); any build or demo failure exits non-zero.
# Environment: LANEGEO_IMAGE (default localhost/lanegeo:smoke), LANEGEO_ENGINE=docker|podman
# to force one, LANEGEO_PODMAN_STORAGE_DRIVER (e.g. vfs) when overlay is not available.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cache="$root/build/container"
image=${LANEGEO_IMAGE:-localhost/lanegeo:smoke}
base=debian:bookworm
t0=$(date +%s)

say() { echo "smoke-test: $*"; }
skip() { say "SKIP: no container can be started on this machine: $*"; exit 0; }
die() { echo "smoke-test: FAIL: $*" >&2; exit 1; }
elapsed() { echo "$(( $(date +%s) - t0 )) s"; }

as_root() {  # runs "$@" as root (directly or through non-interactive sudo), else fails
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then sudo -n "$@"
  else return 1; fi
}

# --- 1. engine ----------------------------------------------------------------------
engine=${LANEGEO_ENGINE:-}
if [ -z "$engine" ]; then
  if command -v docker >/dev/null 2>&1 && timeout 20 docker info >/dev/null 2>&1; then
    engine=docker
  else
    engine=podman
  fi
fi
case "$engine" in
  docker)
    say "engine: Docker ($(docker version --format '{{.Server.Version}}' 2>/dev/null || echo '?'))"
    E=(docker)
    build_flags=(--network=host)
    run_flags=()
    ;;
  podman)
    say "engine: podman (no Docker engine answers)"
    missing=""
    for tool in podman runc debootstrap; do
      command -v "$tool" >/dev/null 2>&1 || missing="$missing $tool"
    done
    if [ -n "$missing" ]; then
      say "installing with apt-get:$missing"
      # shellcheck disable=SC2086
      as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing ||
        { as_root apt-get update -qq && as_root env DEBIAN_FRONTEND=noninteractive \
            apt-get install -y -qq --no-install-recommends $missing; } ||
        skip "podman, runc and debootstrap are needed and could not be installed (need root or sudo, and apt access):$missing"
    fi
    # --runtime runc: runc is the runtime Debian installs with these packages (no crun).
    # --cgroup-manager cgroupfs, --events-backend file: no systemd / journald needed.
    E=(podman --runtime runc --cgroup-manager cgroupfs --events-backend file)
    if [ -n "${LANEGEO_PODMAN_STORAGE_DRIVER:-}" ]; then
      E+=(--storage-driver "$LANEGEO_PODMAN_STORAGE_DRIVER")
    fi
    # The OCI runtime cannot raise resource limits when the machine withholds
    # CAP_SYS_RESOURCE (as in this CI VM); podman's rootful defaults (nofile 1048576,
    # nproc 4194304) then fail "error setting rlimit". Ask for what we already have.
    hard_nofile=$(ulimit -Hn); hard_nproc=$(ulimit -Hu)
    pid_max=$(cat /proc/sys/kernel/pid_max 2>/dev/null || echo 32768)
    [ "$hard_nofile" = unlimited ] && hard_nofile=1048576
    if [ "$hard_nproc" = unlimited ] || [ "$hard_nproc" -gt "$pid_max" ]; then hard_nproc=$pid_max; fi
    limits=(--ulimit "nofile=$hard_nofile:$hard_nofile" --ulimit "nproc=$hard_nproc:$hard_nproc")
    # docker format keeps HEALTHCHECK (OCI image config has no such field); --pull=never:
    # no registry, the base is local; host network: apt inside RUN reaches the mirror.
    build_flags=(--format docker --pull=never --network=host "${limits[@]}")
    run_flags=("${limits[@]}")
    ;;
  *) die "LANEGEO_ENGINE=$engine: use docker or podman" ;;
esac

# --- 2. base image ------------------------------------------------------------------
if "${E[@]}" image inspect "$base" >/dev/null 2>&1; then
  say "base image $base: present"
else
  tarball="$cache/bookworm-minbase.tar"
  if [ ! -s "$tarball" ]; then
    command -v debootstrap >/dev/null 2>&1 ||
      die "no $base image, no cached $tarball, and debootstrap is not installed"
    mirror=$("$root/docker/host-apt-sources.sh" --mirror) ||
      die "cannot make $base: no Debian bookworm mirror in this machine's APT sources"
    say "making $base with debootstrap --variant=minbase from this machine's mirror $mirror"
    mkdir -p "$cache"
    rootfs=$(mktemp -d "$cache/rootfs.XXXXXX")
    trap 'as_root rm -rf "$rootfs"' EXIT
    as_root debootstrap --variant=minbase bookworm "$rootfs" "$mirror" > "$cache/debootstrap.log" 2>&1 ||
      die "debootstrap failed (last lines of $cache/debootstrap.log):
$(tail -n 15 "$cache/debootstrap.log")"
    as_root tar -C "$rootfs" -c . > "$tarball.part"
    mv "$tarball.part" "$tarball"
    as_root rm -rf "$rootfs"
    trap - EXIT
  fi
  say "importing $tarball as $base"
  "${E[@]}" import "$tarball" "$base" >/dev/null || die "import of $tarball failed"
fi

# Can a container start here at all? This is the only failure that is a skip.
if ! probe=$("${E[@]}" run --rm "${run_flags[@]}" "$base" true 2>&1); then
  skip "'${E[*]} run ${run_flags[*]} $base true' failed: $probe"
fi
say "a container starts ($(elapsed))"

# --- 3. image build -----------------------------------------------------------------
# apt inside the build uses this machine's Debian mirror (copied here, ignored by git).
rm -f "$root"/docker/apt-sources/*.sources "$root"/docker/apt-sources/*.list
if "$root/docker/host-apt-sources.sh" --deb822 > "$root/docker/apt-sources/host.sources.part"; then
  mv "$root/docker/apt-sources/host.sources.part" "$root/docker/apt-sources/host.sources"
else
  rm -f "$root/docker/apt-sources/host.sources.part"
  say "no Debian entries in this machine's APT sources: the base image's own are used"
fi
say "building $image: ${E[*]} build ${build_flags[*]} -f docker/Dockerfile"
tb=$(date +%s)
"${E[@]}" build "${build_flags[@]}" -f "$root/docker/Dockerfile" -t "$image" "$root" ||
  die "image build failed"
say "image built in $(( $(date +%s) - tb )) s, size $("${E[@]}" image inspect "$image" --format '{{.Size}}' |
  awk '{ printf "%.0f MB", $1 / 1e6 }')"

# --- 4. run it ----------------------------------------------------------------------
# A DDS domain of our own so concurrent tests on this host never cross-talk.
domain=$(( 100 + $$ % 100 ))
health_flags=()
[ "$engine" = podman ] && health_flags=(--health-interval disable)  # no systemd timers here
R=("${E[@]}" run --rm --network=host "${run_flags[@]}" "${health_flags[@]}"
   -e "ROS_DOMAIN_ID=$domain" -e LANEGEO_DDS_PROFILE=/etc/lanegeo/fastdds/loopback.xml)

say "lanegeo selftest (loopback profile, host network)"
"${R[@]}" --entrypoint lanegeo "$image" selftest || die "lanegeo selftest failed in the image"

# The demo: lanegeo-service in one container (the image's entry point, health check),
# lanegeo-demo in another (simulate town-rural, load its map, replay, ATE within bound).
demo_dir="$cache/demo"
rm -rf "$demo_dir"
mkdir -p "$demo_dir"
chown 10001:10001 "$demo_dir" 2>/dev/null || chmod 0777 "$demo_dir"  # the image's user writes
service="lanegeo-smoke-$$"
cleanup() {
  "${E[@]}" rm -f -t 0 "$service" >/dev/null 2>&1 || true
}
trap cleanup EXIT
service_logs() {
  say "--- lanegeo-service log ---"
  "${E[@]}" logs "$service" 2>&1 | tail -n 40 || true
}
say "starting lanegeo-service (container $service, domain $domain)"
"${E[@]}" run -d --name "$service" --network=host "${run_flags[@]}" "${health_flags[@]}" \
  -e "ROS_DOMAIN_ID=$domain" -e LANEGEO_DDS_PROFILE=/etc/lanegeo/fastdds/loopback.xml \
  -v "$demo_dir:/maps:ro" "$image" > "$cache/service-run.log" 2>&1 ||
  die "cannot start the service container: $(cat "$cache/service-run.log")"

# HEALTHCHECK: healthy once the service answers on lanegeo/status (bounded wait).
healthy=""
for _ in $(seq 1 12); do
  if [ "$engine" = podman ]; then
    "${E[@]}" healthcheck run "$service" > /dev/null 2>&1 && healthy=yes
  else
    [ "$(docker inspect --format '{{.State.Health.Status}}' "$service")" = healthy ] && healthy=yes
  fi
  [ -n "$healthy" ] && break
  [ "$("${E[@]}" inspect --format '{{.State.Running}}' "$service")" = true ] ||
    { service_logs; die "lanegeo-service exited during start-up"; }
  sleep 5
done
[ -n "$healthy" ] || { service_logs; die "the service never became healthy (lanegeo status)"; }
say "health check: healthy ($("${E[@]}" exec "$service" lanegeo-healthcheck 2>&1 | tail -n 1))"

say "lanegeo-demo (replay of town-rural through the service)"
if ! "${R[@]}" -v "$demo_dir:/maps" --entrypoint lanegeo-demo "$image" /maps/demo 2>&1 |
     tee "$cache/demo.log"; then
  service_logs
  die "lanegeo-demo failed (log: $cache/demo.log)"
fi

say "stopping lanegeo-service (SIGTERM)"
"${E[@]}" stop -t 20 "$service" > /dev/null
code=$("${E[@]}" inspect --format '{{.State.ExitCode}}' "$service")
service_logs
[ "$code" = 0 ] || die "lanegeo-service exited with $code after SIGTERM (expected 0)"

# --- 5. the compose file ---------------------------------------------------------------
# docker/compose.yaml as shipped, with podman-compose, in a network namespace of its own
# (docker/compose-smoke.sh: service, health check, demo, SIGTERM), then
# docker/compose.fleet.yaml the same way (docker/compose-fleet-smoke.sh).
if [ "$engine" = podman ]; then
  command -v podman-compose >/dev/null 2>&1 || as_root env DEBIAN_FRONTEND=noninteractive \
      apt-get install -y -qq --no-install-recommends podman-compose ||
    die "podman-compose is missing and could not be installed"
  tc=$(date +%s)
  bash "$root/docker/compose-smoke.sh" "$image" < /dev/null || die "docker/compose.yaml failed (docker/compose-smoke.sh)"
  say "compose file: passed in $(( $(date +%s) - tc )) s"
  # The fleet variant: discovery server + two --fleet shards, a vehicle container replaying
  # six drives through them (docker/compose-fleet-smoke.sh).
  tc=$(date +%s)
  bash "$root/docker/compose-fleet-smoke.sh" "$image" < /dev/null ||
    die "docker/compose.fleet.yaml failed (docker/compose-fleet-smoke.sh)"
  say "fleet compose file: passed in $(( $(date +%s) - tc )) s"
else
  say "compose file: not run with Docker (docker/compose-smoke.sh drives podman-compose only)"
fi

say "passed in $(elapsed)"
