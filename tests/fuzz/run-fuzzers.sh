#!/bin/sh
# Runs every libFuzzer target of tests/fuzz/ for a bounded time (make fuzz, make fuzz-smoke).
#   run-fuzzers.sh FUZZ_DIR SECONDS explore|smoke [TARGET...]
# explore: each target SECONDS on its working corpus FUZZ_DIR/corpus/<target>/ (kept between
#   runs; new inputs go there), the repository's seeds and regression inputs
#   (tests/fuzz/corpus/<target>/) and the seeds made now (FUZZ_DIR/seeds/<target>/: CDR
#   samples, pieces of the shared maps of LANEGEO_DATA_DIR as OSM and GeoJSON, written by
#   lanegeo-fuzz-seeds, and config/lanegeo.yaml).
# smoke: each target SECONDS on the repository's corpus only, new inputs to a scratch dir.
# A crash, leak, timeout (> 10 s per input), out-of-memory (> 2 GB) or sanitizer report
# stops that target; its reproducer is left in FUZZ_DIR/findings/<target>/ and the script
# exits 1 after the other targets ran. A table of executions and coverage per target goes
# to FUZZ_DIR/fuzz-report.md, one line per run is appended to FUZZ_DIR/fuzz-runs.tsv.
set -u
dir=$1 seconds=$2 mode=$3
shift 3
src=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$src/../.." && pwd)
dir=$(cd "$dir" && pwd)
bin=$dir/bin
data=${LANEGEO_DATA_DIR:-$root/../shared/data}
targets=${*:-"fuzz_osm_map fuzz_geojson_map fuzz_dataset_yaml fuzz_service_config fuzz_detections_jsonl fuzz_tum fuzz_cdr_odometry fuzz_cdr_lane_markings fuzz_cdr_load_map_request fuzz_map_path_policy"}

dict_of() {
  case $1 in
    fuzz_osm_map) echo osm_xml ;;
    fuzz_geojson_map|fuzz_detections_jsonl) echo json ;;
    fuzz_dataset_yaml|fuzz_service_config) echo yaml ;;
    fuzz_map_path_policy|fuzz_cdr_load_map_request) echo map_path ;;
    *) echo "" ;;
  esac
}

# Seeds made at run time (explore only).
if [ "$mode" = explore ]; then
  rm -rf "$dir/seeds"
  mkdir -p "$dir/seeds/fuzz_service_config"
  [ -d "$data" ] || echo "run-fuzzers: no shared maps at $data (LANEGEO_DATA_DIR): map seeds from the repository only"
  "$bin/lanegeo-fuzz-seeds" "$dir/seeds" "$data" || exit 1
  cp "$root/config/lanegeo.yaml" "$dir/seeds/fuzz_service_config/"
fi

report=$dir/fuzz-report.md
echo "| target | mode | seconds | executions | exec/s | cov | ft | corpus | result |" > "$report"
echo "|---|---|---|---|---|---|---|---|---|" >> "$report"
status=0
for t in $targets; do
  [ -x "$bin/$t" ] || { echo "run-fuzzers: $bin/$t missing (make fuzz-build)"; status=1; continue; }
  mkdir -p "$dir/findings/$t" "$src/corpus/$t"
  log=$dir/logs/$t.$mode.log
  mkdir -p "$dir/logs"
  d=$(dict_of "$t")
  set -- -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
         -artifact_prefix="$dir/findings/$t/"
  [ -n "$d" ] && set -- "$@" -dict="$src/dict/$d.dict"
  case $t in fuzz_osm_map|fuzz_geojson_map) set -- "$@" -max_len=16384 ;; esac
  if [ "$mode" = explore ]; then
    mkdir -p "$dir/corpus/$t"
    set -- "$@" "$dir/corpus/$t" "$src/corpus/$t"
    [ -d "$dir/seeds/$t" ] && set -- "$@" "$dir/seeds/$t"
  else
    scratch=$(mktemp -d)
    set -- "$@" "$scratch" "$src/corpus/$t"
  fi
  "$bin/$t" "$@" > "$log" 2>&1
  rc=$?
  [ "$mode" = explore ] || rm -rf "$scratch"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
  ft=$(echo "$last" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
  units=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\)\/.*/\1/p')
  if [ $rc -eq 0 ]; then result=clean; else result="FINDING (exit $rc, see $log)"; status=1; fi
  echo "| $t | $mode | $seconds | ${execs:-?} | ${rate:-?} | ${cov:-?} | ${ft:-?} | ${units:-?} | $result |" >> "$report"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$t" "$mode" "$seconds" \
    "${execs:-?}" "${cov:-?}" "${ft:-?}" "$result" >> "$dir/fuzz-runs.tsv"
  echo "run-fuzzers: $t: ${execs:-?} executions, cov ${cov:-?}, ft ${ft:-?}: $result"
done
cat "$report"
exit $status
