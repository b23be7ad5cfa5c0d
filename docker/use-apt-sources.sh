#!/bin/sh
# Inside the image build: when /tmp/apt-sources holds APT source files (copied from the
# building host by docker/smoke-test.sh), make them the image's only APT sources, so apt
# uses the same Debian mirror as the host. Otherwise keep the base image's sources.
set -eu
dir=${1:-/tmp/apt-sources}
found=$(find "$dir" -maxdepth 1 -type f \( -name '*.sources' -o -name '*.list' \) | sort)
if [ -z "$found" ]; then
  echo "use-apt-sources: none in $dir, keeping the base image's APT sources"
  exit 0
fi
rm -f /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources
for f in $found; do
  cp "$f" /etc/apt/sources.list.d/
  echo "use-apt-sources: $(basename "$f")"
done
