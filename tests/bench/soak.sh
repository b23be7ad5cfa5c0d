#!/bin/sh
# make soak: `lanegeo bench soak` on the rural drive of seed 3, looped to FRAMES frames
# through a lanegeo-service it spawns (loopback profile, a domain of its own), closed loop.
# Usage: tests/bench/soak.sh BUILD_DIR FRAMES SAMPLE_FRAMES
set -eu
build=${1:?build dir}
frames=${2:-864000}
sample=${3:-5000}
src=$(cd "$(dirname "$0")/../.." && pwd)
out="$build/soak"
mkdir -p "$out"
out=$(cd "$out" && pwd)
"$build/bin/lanegeo" sim rural --seed 3 --out "$out/ds" > /dev/null
cat > "$out/lanegeo.yaml" <<YAML
service:
  diagnostics_period_s: 1.0
maps:
  startup: "$out/ds/map.osm"
  allowed_dirs:
    - "$out"
  projection:
    type: local
    origin:
      lat: 49.0
      lon: 8.4
YAML
exec "$build/bin/lanegeo" bench soak --dataset "$out/ds" --frames "$frames" --sample-frames "$sample" \
  --spawn-service "$build/bin/lanegeo-service" --service-config "$out/lanegeo.yaml" \
  --dds-profile "$src/config/fastdds/loopback.xml" --domain 211 \
  --csv "$out/soak.csv" --svg "$out/soak.svg"
