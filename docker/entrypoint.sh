#!/bin/sh
# Container entry point: lanegeo-service with /etc/lanegeo/lanegeo.yaml, in the DDS domain
# of ROS_DOMAIN_ID (as ROS 2 nodes) and, when LANEGEO_NAMESPACE is set, that namespace.
# exec: the service is PID 1 and receives SIGTERM from `docker stop` itself (clean drain).
# Extra arguments (compose `command:`) are passed on.
# LANEGEO_DISCOVERY_SERVER=HOST[:PORT]: a discovery-server profile (docker/discovery-env.sh).
set -eu
. /usr/local/lib/lanegeo/discovery-env.sh
set -- --config /etc/lanegeo/lanegeo.yaml --domain "${ROS_DOMAIN_ID:-0}" "$@"
if [ -n "${LANEGEO_NAMESPACE:-}" ]; then
  set -- "$@" --namespace "$LANEGEO_NAMESPACE"
fi
exec lanegeo-service "$@"
