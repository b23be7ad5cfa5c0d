#!/bin/sh
# Creates a DDS Security keystore for lanegeo with openssl, in the layout of a ROS 2 SROS2
# keystore (`ros2 security create_keystore` / `create_enclave`), so ROS 2 nodes with
# ROS_SECURITY_ENABLE=true ROS_SECURITY_KEYSTORE=KEYSTORE --ros-args --enclave /lanegeo/NAME
# can join:
#
#   KEYSTORE/public/{ca,identity_ca,permissions_ca}.cert.pem  the CA (one for both roles)
#   KEYSTORE/private/{ca,identity_ca,permissions_ca}.key.pem  its key (keep it offline)
#   KEYSTORE/enclaves/governance.{xml,p7s}                    domain rules, S/MIME signed
#   KEYSTORE/enclaves/lanegeo/NAME/                           one per identity:
#     cert.pem key.pem identity_ca.cert.pem permissions_ca.cert.pem governance.p7s
#     permissions.xml permissions.p7s  and  lanegeo-secure.xml (a Fast DDS profile: the
#     loopback transport of config/fastdds/secure.xml with this enclave's absolute paths)
#
# Identities (NAME; subject CN=/lanegeo/NAME, the enclave's name):
#   service   reads odometry, lane_markings, initialpose and load_map requests; publishes
#             georeferenced_pose, lanegeo/status, diagnostics, tf, lanegeo/markers, the
#             load_map reply, the fleet's shard and state topics (and reads them, and its
#             own status and diagnostics: the container's health check)
#   vehicle   publishes odometry, lane_markings, initialpose; reads the service's outputs;
#             may NOT call load_map
#   operator  calls load_map (request out, reply in); reads lanegeo/status, diagnostics,
#             lanegeo/markers; publishes initialpose
# Each also gets the ROS 2 infrastructure topics a node creates (ros_discovery_info,
# rosout, parameter_events, its parameter and type-description services). Topics are
# allowed at the root and under any namespace (rt/X and rt/*/X).
#
# Usage: make-keystore.sh KEYSTORE [--domains MIN-MAX] [--days N]
#   --domains  DDS domains the governance and permissions cover (default 0-232)
#   --days     validity of the certificates and permissions (default 365)
# Refuses to overwrite an existing KEYSTORE/private/ca.key.pem. Private keys are mode 600,
# private/ 700, everything else world-readable. Needs openssl (Debian package openssl).
set -eu

usage() { echo "usage: $0 KEYSTORE [--domains MIN-MAX] [--days N]" >&2; exit 2; }
[ $# -ge 1 ] || usage
KEYSTORE=$1; shift
DOMAIN_MIN=0; DOMAIN_MAX=232; DAYS=365
while [ $# -gt 0 ]; do
  case $1 in
    --domains) [ $# -ge 2 ] || usage; DOMAIN_MIN=${2%-*}; DOMAIN_MAX=${2#*-}; shift 2 ;;
    --days) [ $# -ge 2 ] || usage; DAYS=$2; shift 2 ;;
    *) usage ;;
  esac
done
case "$DOMAIN_MIN$DOMAIN_MAX$DAYS" in *[!0-9]*|'') echo "$0: --domains and --days take numbers" >&2; exit 2 ;; esac
set -f  # the topic patterns hold '*': never expand them against files
command -v openssl >/dev/null || { echo "$0: openssl not found (apt-get install openssl)" >&2; exit 1; }

HERE=$(cd "$(dirname "$0")" && pwd)
TEMPLATE="$HERE/../fastdds/secure.xml"
[ -r "$TEMPLATE" ] || TEMPLATE=/etc/lanegeo/fastdds/secure.xml
[ -r "$TEMPLATE" ] || { echo "$0: config/fastdds/secure.xml not found" >&2; exit 1; }
mkdir -p "$KEYSTORE"
KEYSTORE=$(cd "$KEYSTORE" && pwd)
[ ! -e "$KEYSTORE/private/ca.key.pem" ] || { echo "$0: $KEYSTORE already holds a CA" >&2; exit 1; }
umask 077
mkdir -p "$KEYSTORE/public" "$KEYSTORE/private" "$KEYSTORE/enclaves"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

NOT_BEFORE=$(date -u +%Y-%m-%dT%H:%M:%S)
NOT_AFTER=$(date -u -d "+$DAYS days" +%Y-%m-%dT%H:%M:%S)

# --- CA: EC P-256, ECDSA-SHA256 (what SROS2 creates; PKI-DH supports it) -------------
cat > "$WORK/ca.cnf" <<CNF
[req]
distinguished_name = dn
prompt = no
x509_extensions = v3_ca
[dn]
CN = lanegeo keystore CA
[v3_ca]
basicConstraints = critical, CA:true
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
CNF
openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$KEYSTORE/private/ca.key.pem" 2>/dev/null
openssl req -new -x509 -sha256 -days "$DAYS" -config "$WORK/ca.cnf" \
  -key "$KEYSTORE/private/ca.key.pem" -out "$KEYSTORE/public/ca.cert.pem"
for role in identity_ca permissions_ca; do
  ln -sf ca.cert.pem "$KEYSTORE/public/$role.cert.pem"
  ln -sf ca.key.pem "$KEYSTORE/private/$role.key.pem"
done
CA_CERT="$KEYSTORE/public/ca.cert.pem"
CA_KEY="$KEYSTORE/private/ca.key.pem"

sign() {  # S/MIME (text, detached), as Fast DDS and SROS2 read it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$CA_CERT" -inkey "$CA_KEY"
}

DOMAINS="<domains><id_range><min>$DOMAIN_MIN</min><max>$DOMAIN_MAX</max></id_range></domains>"

# --- governance: nobody unauthenticated; every topic access-controlled and encrypted --
cat > "$KEYSTORE/enclaves/governance.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $DOMAINS
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
sign "$KEYSTORE/enclaves/governance.xml" "$KEYSTORE/enclaves/governance.p7s"

topics() {  # <topic> elements: each DDS name at the root and under any namespace
  for t in "$@"; do
    case $t in
      /*) printf '          <topic>%s</topic>\n' "${t#/}" ;;  # not namespaced (ros_discovery_info)
      *) printf '          <topic>%s</topic>\n          <topic>%s</topic>\n' "$t" "$(echo "$t" | sed 's|^\([a-z]*\)/|\1/*/|')" ;;
    esac
  done
}

# The ROS 2 infrastructure of a node (Humble .. Jazzy), for ROS 2 nodes of an enclave.
ROS_PUB="/ros_discovery_info rt/rosout rt/parameter_events rr/*parameters*Reply rr/get_type_descriptionReply"
ROS_SUB="/ros_discovery_info rt/parameter_events rq/*parameters*Request rq/get_type_descriptionRequest"

enclave() {  # NAME "published topics" "subscribed topics"
  name=$1; dir="$KEYSTORE/enclaves/lanegeo/$1"
  mkdir -p "$dir"
  printf '[req]\ndistinguished_name = dn\nprompt = no\n[dn]\nCN = /lanegeo/%s\n' "$name" > "$WORK/$name.cnf"
  printf 'basicConstraints = critical, CA:false\nkeyUsage = critical, digitalSignature, keyAgreement\n' \
    > "$WORK/$name.ext"
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$dir/key.pem" 2>/dev/null
  openssl req -new -sha256 -config "$WORK/$name.cnf" -key "$dir/key.pem" -out "$WORK/$name.csr"
  openssl x509 -req -sha256 -days "$DAYS" -in "$WORK/$name.csr" -CA "$CA_CERT" -CAkey "$CA_KEY" \
    -set_serial "0x$(openssl rand -hex 8)" -extfile "$WORK/$name.ext" -out "$dir/cert.pem" 2>/dev/null
  cp "$CA_CERT" "$dir/identity_ca.cert.pem"
  cp "$CA_CERT" "$dir/permissions_ca.cert.pem"
  cp "$KEYSTORE/enclaves/governance.p7s" "$dir/governance.p7s"
  # shellcheck disable=SC2086  # the topic lists are split on purpose
  cat > "$dir/permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="/lanegeo/$name">
      <subject_name>CN=/lanegeo/$name</subject_name>
      <validity>
        <not_before>$NOT_BEFORE</not_before>
        <not_after>$NOT_AFTER</not_after>
      </validity>
      <allow_rule>
        $DOMAINS
        <publish>
          <topics>
$(topics $2 $ROS_PUB)
          </topics>
        </publish>
        <subscribe>
          <topics>
$(topics $3 $ROS_SUB)
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  sed -e "s|/etc/lanegeo/keystore/enclaves/lanegeo/service/|$dir/|" \
      -e "1a <!-- Written by make-keystore.sh: the secure profile for the enclave /lanegeo/$name. -->" \
      "$TEMPLATE" > "$dir/lanegeo-secure.xml"
  for f in cert.pem identity_ca.cert.pem permissions_ca.cert.pem governance.p7s permissions.xml \
           permissions.p7s lanegeo-secure.xml; do
    chmod 644 "$dir/$f"
  done
}

INPUTS="rt/odometry rt/lane_markings rt/initialpose"
OUTPUTS="rt/georeferenced_pose rt/lanegeo/status /rt/diagnostics rt/tf rt/lanegeo/markers"
FLEET="rt/lanegeo/fleet/shards rt/lanegeo/fleet/state"
# The service also reads its own status and diagnostics: the container's health check runs
# `lanegeo status` with the service's profile.
enclave service "$OUTPUTS rr/load_mapReply $FLEET" "$INPUTS rq/load_mapRequest $FLEET rt/lanegeo/status /rt/diagnostics"
enclave vehicle "$INPUTS" "$OUTPUTS"
enclave operator "rq/load_mapRequest rt/initialpose" "rr/load_mapReply rt/lanegeo/status /rt/diagnostics rt/lanegeo/markers"
chmod 644 "$KEYSTORE/public/ca.cert.pem" "$KEYSTORE/enclaves/governance.xml" "$KEYSTORE/enclaves/governance.p7s"
# Directories readable by all (a service user other than the keystore's owner must reach its
# enclave); the private keys stay 600 and private/ 700.
for d in "$KEYSTORE" "$KEYSTORE/public" "$KEYSTORE/enclaves" "$KEYSTORE/enclaves/lanegeo" \
         "$KEYSTORE/enclaves/lanegeo/service" "$KEYSTORE/enclaves/lanegeo/vehicle" \
         "$KEYSTORE/enclaves/lanegeo/operator"; do
  chmod 755 "$d"
done
echo "keystore $KEYSTORE: enclaves /lanegeo/service, /lanegeo/vehicle, /lanegeo/operator (valid $DAYS days)"
