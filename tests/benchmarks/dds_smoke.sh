#!/usr/bin/env bash
# Runs octotrav_bench_dds once against a real octotrav-server on a tiny map (loopback, its own
# domain): the DDS benchmark cannot rot. Usage: dds_smoke.sh BIN_DIR CONFIG_DIR SCANS WORK_DIR
# Exits 1 when a check fails (ctest's benchmarks.dds needs exit 0 and the JSON line).
set -euo pipefail
bin="$1" config="$2" scans="$3" work="$4"
export CYCLONEDDS_URI="file://$config/cyclonedds-loopback.xml"
mkdir -p "$work"
rm -f "$work/dds_smoke_out.ot"
"$bin/octotrav_bench_ingest" --engine ours --resolution 0.1 --scans "$scans" \
  --save "$work/dds_smoke.ot" >/dev/null
"$bin/octotrav-server" --map "$work/dds_smoke.ot" --save-to "$work/dds_smoke_out.ot" \
  --domain 196 >"$work/dds_smoke_server.log" 2>&1 &
server=$!
trap 'kill -INT $server 2>/dev/null || true; wait $server 2>/dev/null || true' EXIT
out=$("$bin/octotrav_bench_dds" --domain 196 --scans "$scans" --x0 -3 --y0 -3 --size 6 --count 20 \
  --seconds 0)
echo "$out"
# The measurements made while scans stream, too: a number each, not nan.
for key in streaming_p99_ms query_10k_streaming_p50_ms; do
  echo "$out" | grep -Eq "\"$key\":[0-9]" || { echo "dds_smoke: no $key" >&2; exit 1; }
done
# Without scans those are null, and the line is still JSON (benchmarks/run parses it).
idle=$("$bin/octotrav_bench_dds" --domain 196 --x0 -3 --y0 -3 --size 6 --count 20 --seconds 0)
echo "$idle"
for line in "$out" "$idle"; do
  echo "$line" | tail -n 1 | /usr/bin/python3 -c 'import json, sys; json.loads(sys.stdin.read())' ||
    { echo "dds_smoke: not JSON: $line" >&2; exit 1; }
done
echo "$idle" | grep -q '"streaming_p99_ms":null' || { echo "dds_smoke: streaming p99 without scans" >&2; exit 1; }
# The server stops on SIGINT with exit 0, having saved the map it kept up to date.
trap - EXIT
kill -INT "$server"
status=0
wait "$server" || status=$?
if [[ $status -ne 0 ]]; then
  echo "dds_smoke: octotrav-server exited $status on SIGINT" >&2
  cat "$work/dds_smoke_server.log" >&2
  exit 1
fi
[[ -s "$work/dds_smoke_out.ot" ]] ||
  { echo "dds_smoke: octotrav-server saved no map on SIGINT" >&2; exit 1; }
