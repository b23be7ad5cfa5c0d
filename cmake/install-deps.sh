#!/bin/sh
# Installs the Debian packages of cmake/debian-packages.txt that are missing.
# As root: apt-get directly; otherwise through sudo (non-interactive if possible).
# Exits non-zero with a clear message when packages are missing and neither works.
set -eu
list="$(dirname "$0")/debian-packages.txt"
packages=$(sed -e 's/#.*//' "$list" | tr -s ' \t\n' ' ')
missing=""
for p in $packages; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  case "$status" in
    *"install ok installed"*) ;;
    *) missing="$missing $p" ;;
  esac
done
[ -z "$missing" ] && exit 0
echo "lanegeo: installing missing Debian packages:$missing"
if [ "$(id -u)" -eq 0 ]; then
  run=""
elif command -v sudo >/dev/null 2>&1; then
  run="sudo"
else
  echo "lanegeo: error: these Debian packages are missing:$missing" >&2
  echo "lanegeo: run as root or install sudo, or install them yourself: apt-get install$missing" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
# A fresh machine has no package lists yet: update once, then install.
$run apt-get update -qq
# shellcheck disable=SC2086
$run apt-get install -y -qq --no-install-recommends $missing
