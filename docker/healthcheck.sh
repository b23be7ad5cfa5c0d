#!/bin/sh
# Container HEALTHCHECK: asks the running service for its state on lanegeo/status, in the
# same domain and namespace as docker/entrypoint.sh. `lanegeo status` exits 0 for
# INITIALIZING/TRACKING/DEGRADED, 1 for LOST, 2 when no status arrives in time: both
# non-zero cases mark the container unhealthy.
set -eu
. /usr/local/lib/lanegeo/discovery-env.sh  # the entry point's profile (LANEGEO_DISCOVERY_SERVER)
set -- status --timeout-ms 5000 --domain "${ROS_DOMAIN_ID:-0}"
if [ -n "${LANEGEO_NAMESPACE:-}" ]; then
  set -- "$@" --namespace "$LANEGEO_NAMESPACE"
fi
exec lanegeo "$@"
