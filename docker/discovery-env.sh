# Sourced by docker/entrypoint.sh and docker/healthcheck.sh. With
# LANEGEO_DISCOVERY_SERVER=HOST[:PORT] (a name or an IPv4 address; port 11811 by default),
# writes this container's discovery-server profile and points LANEGEO_DDS_PROFILE at it:
# /etc/lanegeo/fastdds/discovery-$LANEGEO_DISCOVERY_ROLE.xml (super-client, the default, what
# a --fleet shard needs; client for a vehicle or any other participant) with the server's
# address and this container's first address (hostname -I; LANEGEO_LOCAL_ADDRESS overrides).
# Fast DDS 2.9 XML takes addresses only, so the name is resolved here (getent), and the
# variable ROS_SUPER_CLIENT is not honoured by Fast DDS 2.9 (README "Deploy").
if [ -n "${LANEGEO_DISCOVERY_SERVER:-}" ]; then
  lanegeo_ds_host=${LANEGEO_DISCOVERY_SERVER%%:*}
  lanegeo_ds_port=11811
  case $LANEGEO_DISCOVERY_SERVER in *:*) lanegeo_ds_port=${LANEGEO_DISCOVERY_SERVER#*:} ;; esac
  lanegeo_ds_ip=$(getent ahostsv4 "$lanegeo_ds_host" | awk 'NR == 1 { print $1 }')
  [ -n "$lanegeo_ds_ip" ] || { echo "lanegeo: LANEGEO_DISCOVERY_SERVER: cannot resolve $lanegeo_ds_host" >&2; exit 2; }
  lanegeo_local_ip=${LANEGEO_LOCAL_ADDRESS:-$(hostname -I | awk '{ print $1 }')}
  lanegeo_ds_profile=${TMPDIR:-/tmp}/lanegeo-discovery-$(id -u).xml
  lanegeo-discovery-profile "/etc/lanegeo/fastdds/discovery-${LANEGEO_DISCOVERY_ROLE:-super-client}.xml" \
    "$lanegeo_ds_ip:$lanegeo_ds_port" "$lanegeo_local_ip" > "$lanegeo_ds_profile"
  export LANEGEO_DDS_PROFILE="$lanegeo_ds_profile"
fi
