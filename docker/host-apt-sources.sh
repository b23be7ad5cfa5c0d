#!/bin/sh
# Reads this machine's APT sources (/etc/apt/sources.list, sources.list.d/*.list and
# *.sources; nothing else, so disabled files are ignored) and prints the enabled Debian
# bookworm "deb" entries, one per line:  URI SUITE COMPONENT...
# A Debian entry is one for suite bookworm or bookworm-{updates,security,backports} that
# is signed by the Debian archive keyring or names no keyring (third-party repositories
# need their own keys and are left out). No host name is written anywhere: the mirror is
# whatever the machine uses.
#   host-apt-sources.sh            the entries
#   host-apt-sources.sh --mirror   the URI of the first "bookworm" entry (for debootstrap)
#   host-apt-sources.sh --deb822   the entries as one deb822 .sources file
set -eu
etc=${APT_ETC:-/etc/apt}
keyring=/usr/share/keyrings/debian-archive-keyring.gpg

entries() {
  files=""
  [ -f "$etc/sources.list" ] && files="$etc/sources.list"
  for f in "$etc"/sources.list.d/*.list; do [ -f "$f" ] && files="$files $f"; done
  for f in $files; do
    # one-line format: deb [options] URI SUITE COMPONENT...
    sed -e 's/#.*//' "$f" | awk -v keyring="$keyring" '
      $1 != "deb" { next }
      {
        i = 2; signed = ""
        if ($2 ~ /^\[/) {
          opts = ""
          for (; i <= NF; i++) { opts = opts " " $i; if ($i ~ /\]$/) { i++; break } }
          if (match(opts, /signed-by=[^] ]*/)) signed = substr(opts, RSTART + 10, RLENGTH - 10)
        }
        if (signed != "" && signed != keyring) next
        line = $i " " $(i + 1)
        for (j = i + 2; j <= NF; j++) line = line " " $j
        print line
      }'
  done
  for f in "$etc"/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    # deb822: stanzas separated by blank lines (comment lines are not blank); one entry
    # per URI x suite.
    sed -e '/^[[:space:]]*#/d' -e 's/#.*//' "$f" | awk -v keyring="$keyring" '
      function flush() {
        if (types ~ /(^| )deb( |$)/ && enabled != "no" && (signed == "" || signed == keyring)) {
          nu = split(uris, u, " "); ns = split(suites, s, " ")
          for (a = 1; a <= nu; a++) for (b = 1; b <= ns; b++) print u[a] " " s[b] " " comps
        }
        types = uris = suites = comps = signed = enabled = ""
      }
      /^[ \t]*$/ { flush(); next }
      {
        key = tolower($1); sub(/:$/, "", key); $1 = ""; sub(/^ +/, "")
        if (key == "types") types = $0
        else if (key == "uris") uris = $0
        else if (key == "suites") suites = $0
        else if (key == "components") comps = $0
        else if (key == "signed-by") signed = $0
        else if (key == "enabled") enabled = tolower($0)
      }
      END { flush() }'
  done
}

debian=$(entries | awk '$2 ~ /^bookworm(-updates|-security|-backports)?$/ && NF >= 3')
case "${1:-}" in
  --mirror)
    mirror=$(echo "$debian" | awk '$2 == "bookworm" { print $1; exit }')
    [ -n "$mirror" ] || { echo "host-apt-sources: no enabled 'deb ... bookworm' entry in $etc" >&2; exit 1; }
    echo "$mirror" ;;
  --deb822)
    [ -n "$debian" ] || { echo "host-apt-sources: no Debian bookworm entry in $etc" >&2; exit 1; }
    echo "# Generated from the building host's APT sources by docker/host-apt-sources.sh."
    echo "$debian" | while read -r uri suite comps; do
      printf '\nTypes: deb\nURIs: %s\nSuites: %s\nComponents: %s\nSigned-By: %s\n' \
        "$uri" "$suite" "$comps" "$keyring"
    done ;;
  "") echo "$debian" ;;
  *) echo "usage: $0 [--mirror|--deb822]" >&2; exit 2 ;;
esac
