#!/bin/sh
# Prints a lanegeo discovery-server profile for one host: a shipped profile
# (config/fastdds/discovery-client.xml or discovery-super-client.xml, 127.0.0.1 only) with
# the server's locator set to SERVER:PORT and every other 127.0.0.1 (the transport's
# whitelist, the unicast locators) set to LOCAL, this host's address towards the server.
#   discovery-profile.sh PROFILE SERVER_ADDRESS[:PORT] LOCAL_ADDRESS > host.xml
# Fast DDS 2.9 XML takes IPv4 addresses only (no names): resolve names first (getent hosts).
# Used by tests/netns/fleet-hosts.sh and by the image's entry point (LANEGEO_DISCOVERY_SERVER).
set -eu
profile=${1:?usage: $0 PROFILE SERVER[:PORT] LOCAL}
server=${2:?server address}
local_address=${3:?local address}
address=${server%%:*}
port=11811
case $server in *:*) port=${server#*:} ;; esac
for a in "$address" "$local_address"; do
  echo "$a" | grep -Eq '^[0-9]{1,3}(\.[0-9]{1,3}){3}$' || { echo "$0: not an IPv4 address: $a" >&2; exit 2; }
done
echo "$port" | grep -Eq '^[0-9]{1,5}$' || { echo "$0: bad port: $port" >&2; exit 2; }
grep -q '<address>127.0.0.1</address><port>11811</port>' "$profile" || { echo "$0: $profile has no server locator" >&2; exit 2; }
# The server's locator through a placeholder, so that a server on 127.0.0.1 stays there.
sed -e "s|<address>127.0.0.1</address><port>11811</port>|<address>@SERVER@</address><port>$port</port>|" \
    -e "s|<address>127.0.0.1</address>|<address>$local_address</address>|g" \
    -e "s|<address>@SERVER@</address>|<address>$address</address>|" "$profile"
