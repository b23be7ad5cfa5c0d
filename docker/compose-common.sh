# Sourced by docker/compose-smoke.sh and docker/compose-fleet-smoke.sh (bash), inside their
# network namespace: podman's flags for this kind of machine (see smoke-test.sh: no systemd,
# no CAP_SYS_RESOURCE, so ask for the resource limits we already have), the project name
# PROJECT-$$, a podman-compose command line for COMPOSE_FILE, the test's DDS domain, and the
# namespace's interface check (lo, podman's bridges and the containers' veths only).
# In: root, cache, image, compose_file, project_stem, extra_run_args; die(). Out: limits,
# project, P, PC, interfaces(), check_interfaces(), compose_cleanup().
hard_nofile=$(ulimit -Hn); hard_nproc=$(ulimit -Hu)
pid_max=$(cat /proc/sys/kernel/pid_max 2>/dev/null || echo 32768)
[ "$hard_nofile" = unlimited ] && hard_nofile=1048576
if [ "$hard_nproc" = unlimited ] || [ "$hard_nproc" -gt "$pid_max" ]; then hard_nproc=$pid_max; fi
limits="--ulimit nofile=$hard_nofile:$hard_nofile --ulimit nproc=$hard_nproc:$hard_nproc"
project="$project_stem-$$"
P=(podman --runtime runc --cgroup-manager cgroupfs --events-backend file)
PC=(podman-compose -p "$project" -f "$root/docker/$compose_file"
    --podman-args "--runtime runc --cgroup-manager cgroupfs --events-backend file"
    --podman-run-args "$limits${extra_run_args:+ $extra_run_args}")
export LANEGEO_IMAGE="$image" ROS_DOMAIN_ID=$(( 100 + $$ % 100 ))
interfaces() { ip -o link show | awk -F': ' '{ sub(/@.*/, "", $2); print $2 }' | tr '\n' ' '; }
check_interfaces() {  # lo, podman's bridges and the containers' veths only
  for i in $(interfaces); do
    case "$i" in lo|cni-podman*|podman*|veth*) ;; *) die "unexpected interface '$i' in the namespace" ;; esac
  done
}
# compose_cleanup DOWN_LOG NETWORK CONTAINER: `down`, then what podman-compose 1.0.3 leaves.
compose_cleanup() {
  "${PC[@]}" down -t 20 > "$cache/$1" 2>&1 || true
  "${P[@]}" rm -f -t 0 "$3" > /dev/null 2>&1 || true
  "${P[@]}" network rm -f "$2" > /dev/null 2>&1 || true
  "${P[@]}" volume rm -f "${project}_maps" > /dev/null 2>&1 || true
}
