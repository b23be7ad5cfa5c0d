#!/bin/sh
# Prints, one per line and sorted, the Debian packages that own the shared libraries the
# given executables link directly (their ELF NEEDED entries, resolved through ldd).
# This is how docker/runtime-packages.txt is derived; the Dockerfile's builder stage runs
# it on the freshly built binaries and fails when the two differ.
#   usage: runtime-deps.sh BINARY...            print the derived list
#          runtime-deps.sh --check LIST BINARY...   compare with LIST, exit 1 on a difference
set -eu
check=""
if [ "${1:-}" = "--check" ]; then
  check=$2
  shift 2
fi
[ $# -gt 0 ] || { echo "usage: $0 [--check LIST] BINARY..." >&2; exit 2; }

owner() {  # the package owning library path $1 (usrmerge: try /usr and / spellings)
  for p in "$1" "$(readlink -f "$1")" "${1#/usr}" "/usr$1"; do
    pkg=$(dpkg-query -S "$p" 2>/dev/null | head -n 1 | cut -d: -f1) || true
    if [ -n "$pkg" ]; then echo "$pkg"; return 0; fi
  done
  echo "runtime-deps: no Debian package owns $1" >&2
  return 1
}

derived=$(
  for bin in "$@"; do
    [ -x "$bin" ] || { echo "runtime-deps: $bin: not an executable" >&2; exit 1; }
    needed=$(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
    for so in $needed; do
      path=$(ldd "$bin" | awk -v so="$so" '$1 == so && $2 == "=>" { print $3 }')
      [ -n "$path" ] && [ "$path" != "not" ] || { echo "runtime-deps: $bin: $so not found" >&2; exit 1; }
      owner "$path"
    done
  done | sort -u
)

if [ -z "$check" ]; then
  echo "$derived"
  exit 0
fi
listed=$(sed -e 's/#.*//' -e 's/[[:space:]]//g' "$check" | grep -v '^$' | sort -u)
if [ "$derived" != "$listed" ]; then
  echo "runtime-deps: $check does not match what the binaries link:" >&2
  echo "$derived" > /tmp/runtime-deps.derived
  echo "$listed" > /tmp/runtime-deps.listed
  diff /tmp/runtime-deps.listed /tmp/runtime-deps.derived | sed -n 's/^[<>]/&/p' |
    sed -e 's/^</  only in the list (remove):/' -e 's/^>/  linked but not listed (add):/' >&2
  exit 1
fi
echo "runtime-deps: $check matches the binaries' libraries ($(echo "$derived" | wc -l) packages)"
