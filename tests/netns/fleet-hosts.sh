#!/bin/sh
# A fleet across "hosts": network namespaces joined by veth pairs on a private bridge, all
# inside ONE outer network namespace (unshare -n), so nothing touches the machine's real
# interfaces. Hosts (10.77.0.0/24, addresses only inside their namespaces):
#   ds 10.77.0.1       fast-discovery-server (server 0, port 11811)
#   shard-a 10.77.0.2  lanegeo-service --fleet (SUPER_CLIENT of ds)
#   shard-b 10.77.0.3  lanegeo-service --fleet (SUPER_CLIENT of ds)
#   load 10.77.0.4     VEHICLES `lanegeo replay` vehicles (CLIENTs of ds), real time
# Each host's profile is written at run time from config/fastdds/discovery-*.xml with its own
# address (UDPv4 bound to eth0 only, no multicast, no shared memory). Scenario: both shards
# split the vehicles; kill -9 of shard-a at KILL_S; its vehicles resume from shard-b (warm,
# from shard-a's snapshots) within 2 s; shard-a restarts at REJOIN_S and takes its share back.
#
#   tests/netns/fleet-hosts.sh BUILD_DIR      (ctest fleet_hosts_netns, make test-netns)
# Needs root or unprivileged user namespaces (then unshare -rn); exit 77 (skip) when
# neither works. Bounded: the whole run is killed after LANEGEO_NETNS_TIMEOUT_S (300 s).
# LANEGEO_KEEP_TEST_DIR=1 keeps the work directory (logs, datasets, recorded poses).
set -eu

here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=$(cd "${1:?usage: $0 BUILD_DIR}" && pwd)

if [ "${LANEGEO_FLEET_HOSTS_INNER:-}" != 1 ]; then
  if unshare -n true 2>/dev/null; then
    flags=-n
  elif unshare -rn true 2>/dev/null; then
    flags=-rn
  else
    echo "fleet-hosts: SKIP: cannot create a network namespace (unshare -n and -rn fail)"
    exit 77
  fi
  command -v fast-discovery-server >/dev/null || { echo "fleet-hosts: SKIP: no fast-discovery-server (fastdds-tools)"; exit 77; }
  export LANEGEO_FLEET_HOSTS_INNER=1
  exec timeout -k 10 "${LANEGEO_NETNS_TIMEOUT_S:-300}" unshare $flags sh "$0" "$build"
fi

# ---- inside the outer namespace -------------------------------------------------------
VEHICLES=${LANEGEO_NETNS_VEHICLES:-6}
FRAMES=200       # 20 s at 10 Hz per vehicle
KILL_S=7         # kill -9 of shard-a, seconds after the replays started
REJOIN_S=13      # shard-a starts again
bin=$build/bin
work=$(mktemp -d "${TMPDIR:-/tmp}/lanegeo-netns-XXXXXX")
pids=""          # every process this script starts, stopped by PID at the end
holders=""
fail() { echo "fleet-hosts: FAIL: $*"; exit 1; }
cleanup() {
  for p in $pids $holders; do kill -9 "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [ "${LANEGEO_KEEP_TEST_DIR:-}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM

ip link set lo up
ip link add br-fleet type bridge
ip link set br-fleet up
host_pid() { cat "$work/$1.holder"; }
on() { h=$1; shift; nsenter -t "$(host_pid "$h")" -n "$@"; }  # foreground only (in the
# background $! would be a subshell's PID, not the command's)
outer_ns=$(readlink /proc/self/ns/net)
for h in ds shard-a shard-b load; do
  unshare -n sleep 600 &   # holds the host's namespace; nsenter joins it
  echo $! > "$work/$h.holder"
  holders="$holders $!"
  i=0  # until it is in a namespace of its own (else its veth end would stay out here)
  until [ -e "/proc/$!/ns/net" ] && [ "$(readlink "/proc/$!/ns/net")" != "$outer_ns" ]; do
    i=$((i + 1)); [ $i -lt 100 ] || fail "host $h: no network namespace"; sleep 0.05
  done
done
n=0
for h in ds shard-a shard-b load; do
  n=$((n + 1))
  ip link add "veth-$h" type veth peer name eth0 netns "$(host_pid "$h")"
  ip link set "veth-$h" master br-fleet up
  on "$h" ip link set lo up
  on "$h" ip addr add "10.77.0.$n/24" dev eth0
  on "$h" ip link set eth0 up
  echo "10.77.0.$n" > "$work/$h.addr"
done

# Nothing but lo, the bridge and the veths in the outer namespace; lo and eth0 in each host.
outer=$(ip -o link show | awk -F': ' '{sub(/@.*/, "", $2); print $2}' | sort | tr '\n' ' ')
for i in $outer; do
  case $i in lo|br-fleet|veth-*) ;; *) fail "unexpected interface $i in the outer namespace ($outer)";; esac
done
for h in ds shard-a shard-b load; do
  inner=$(on "$h" ip -o link show | awk -F': ' '{sub(/@.*/, "", $2); print $2}' | sort | tr '\n' ' ')
  [ "$inner" = "eth0 lo " ] || fail "host $h has interfaces: $inner"
done
echo "fleet-hosts: outer namespace: $outer; hosts ds shard-a shard-b load on 10.77.0.0/24"

# Per-host profiles (docker/discovery-profile.sh): the server locator -> ds's address, every
# other 127.0.0.1 -> the host's.
profile() {  # HOST FILE
  sh "$src/docker/discovery-profile.sh" "$src/config/fastdds/$2" 10.77.0.1:11811 "$(cat "$work/$1.addr")" > "$work/$1.xml"
}
sed 's|127.0.0.1|10.77.0.1|g' "$src/config/fastdds/discovery-server.xml" > "$work/ds.xml"
profile shard-a discovery-super-client.xml
profile shard-b discovery-super-client.xml
profile load discovery-client.xml
grep -q '10.77.0.1</address><port>11811' "$work/shard-a.xml" || fail "profile generation"
! grep -q "<address>127.0.0.1" "$work/shard-a.xml" "$work/load.xml" "$work/ds.xml" || fail "127.0.0.1 left in a profile"

# The drives (as test_fleet_shards: the rural map, seed k for car k, 0.4 km each).
"$bin/lanegeo" sim rural --seed 3 --out "$work/base" > "$work/sim.log" 2>&1 || fail "lanegeo sim"
k=1
while [ $k -le "$VEHICLES" ]; do
  "$bin/lanegeo" sim --map "$work/base/map.osm" --km 0.4 --seed $k --out "$work/car$k" >> "$work/sim.log" 2>&1 || fail "lanegeo sim car$k"
  k=$((k + 1))
done
for s in shard-a shard-b; do
  cat > "$work/$s.yaml" <<EOF
service:
  seed: 1
  diagnostics_period_s: 0.5
  workers: 1
  fleet:
    enabled: true
    pattern: "car[0-9]+"
    shard_id: $s
    shard_lease_s: 1.0
    snapshot_period_s: 1.0
maps:
  startup: "$work/base/map.osm"
  allowed_dirs: ["$work"]
  projection:
    type: local
    origin: {lat: 49.0, lon: 8.4}
EOF
done

start_shard() {  # SHARD LOG
  # nsenter itself in the background (not a shell function): $! is the service's PID.
  nsenter -t "$(host_pid "$1")" -n "$bin/lanegeo-service" --fleet --config "$work/$1.yaml" \
    --dds-profile "$work/$1.xml" 2> "$work/$2" &
  eval "pid_$(echo "$1" | tr - _)=$!"
  pids="$pids $!"
  i=0
  until grep -qs "lanegeo-service: running" "$work/$2"; do
    i=$((i + 1)); [ $i -lt 200 ] || fail "$1 did not start: $(cat "$work/$2")"; sleep 0.1
  done
}
now_ms() { date +%s%3N; }

nsenter -t "$(host_pid ds)" -n fast-discovery-server -i 0 -x "$work/ds.xml" > "$work/ds.log" 2>&1 &
pids="$pids $!"
i=0
until grep -qs "Server is running" "$work/ds.log"; do
  i=$((i + 1)); [ $i -lt 100 ] || fail "discovery server: $(cat "$work/ds.log")"; sleep 0.1
done
t0=$(now_ms)
start_shard shard-a shard-a.log
start_shard shard-b shard-b.log
# Both shards see each other (through the server): shards_live=2 in a shard's /diagnostics.
i=0
until on load "$bin/lanegeo" echo diagnostics --count 2 --timeout-ms 3000 --dds-profile "$work/load.xml" 2>/dev/null \
    | grep -q "shards_live=2"; do
  i=$((i + 1)); [ $i -lt 10 ] || fail "the shards do not see each other: $(on load "$bin/lanegeo" echo diagnostics --count 2 --timeout-ms 3000 --dds-profile "$work/load.xml" 2>&1 | head -5)"
done
echo "fleet-hosts: server and two shards up, both live in $(( $(now_ms) - t0 )) ms"

replay_pids=""
k=1
while [ $k -le "$VEHICLES" ]; do
  nsenter -t "$(host_pid load)" -n "$bin/lanegeo" replay "$work/car$k" --namespace car$k --rate 1 --max-frames $FRAMES \
    --record "$work/car$k.tum" --timeout-ms 3000 --discovery-timeout-ms 20000 --dds-profile "$work/load.xml" \
    > "$work/car$k.out" 2>&1 &
  replay_pids="$replay_pids $!"
  pids="$pids $!"
  k=$((k + 1))
done
t_start=$(now_ms)
sleep $KILL_S
kill -9 "$pid_shard_a"
echo "fleet-hosts: kill -9 shard-a (pid $pid_shard_a) at $(( $(now_ms) - t_start )) ms"
sleep $((REJOIN_S - KILL_S))
start_shard shard-a shard-a.rejoin.log
echo "fleet-hosts: shard-a restarted at $(( $(now_ms) - t_start )) ms"
for p in $replay_pids; do wait "$p" || fail "a replay failed: $(cat "$work"/car*.out | grep -v '^ ' | head -20)"; done
echo "fleet-hosts: replays done at $(( $(now_ms) - t_start )) ms"

# Which vehicles shard-b took over from shard-a, and which shard-a took back.
taken=$(sed -n 's|.*fleet: /\(car[0-9]*\): warm start from shard-a.*|\1|p' "$work/shard-b.log" | sort -u | tr '\n' ' ')
cold=$(grep -c "cold start from shard-a" "$work/shard-b.log" || true)
back=$(sed -n 's|.*fleet: /\(car[0-9]*\): warm start from shard-b.*|\1|p' "$work/shard-a.rejoin.log" | sort -u | tr '\n' ' ')
[ -n "$taken" ] || fail "shard-b took no vehicle over warm (cold: $cold): $(tail -5 "$work/shard-b.log")"
[ "$cold" = 0 ] || fail "$cold cold starts after the kill"
[ "$taken" = "$back" ] || fail "shard-a took back [$back], it had [$taken]"

# Gaps in each vehicle's recorded poses (TUM, stamps paced in real time by the replay).
ok=1
worst=0
k=1
while [ $k -le "$VEHICLES" ]; do
  car=car$k
  [ -s "$work/$car.tum" ] || fail "$car recorded no pose"
  # largest gap, the stamp before it, the number of poses, the last stamp, the two largest gaps
  read -r gap before count last second <<EOF
$(awk '!/^#/ { if (n == 0) first = $1; else { g = $1 - prev; if (g > best) { second = best; best = g; at = prev } else if (g > second) second = g }
        prev = $1; n++ } END { printf "%.3f %.3f %d %.3f %.3f\n", best, at - first, n, prev - first, second }' "$work/$car.tum")
EOF
  case " $taken " in
    *" $car "*) role="shard-a's: failover"; limit=2.0
      worst=$(awk -v a="$worst" -v b="$gap" 'BEGIN { print (b > a) ? b : a }') ;;
    *) role="shard-b's"; limit=0.5 ;;
  esac
  echo "fleet-hosts: $car ($role) $count poses, largest gap $gap s (after the pose at $before s of $last s), next largest $second s"
  awk -v g="$gap" -v l="$limit" 'BEGIN { exit !(g <= l) }' || { echo "fleet-hosts: $car: gap $gap s > $limit s"; ok=0; }
  [ "$count" -ge $((FRAMES * 3 / 4)) ] || { echo "fleet-hosts: $car: only $count poses"; ok=0; }
  k=$((k + 1))
done
[ $ok = 1 ] || fail "see above (logs in $work with LANEGEO_KEEP_TEST_DIR=1)"

# The restarted shard-a serves its share again: its /diagnostics says so.
diag=$(on load "$bin/lanegeo" echo diagnostics --count 4 --timeout-ms 4000 --dds-profile "$work/load.xml" 2>&1 || true)
echo "$diag" | grep -q "shards_live=2" || fail "after the rejoin: $diag"
for p in $pids; do kill -TERM "$p" 2>/dev/null || true; done
sleep 2
echo "fleet-hosts: PASS: shard-a's vehicles [$taken] failed over to shard-b warm (worst gap $worst s) and went back to the restarted shard-a; $(( $(now_ms) - t0 )) ms"
