#!/usr/bin/env bash
# Runs benchmarks/kitti_labels.py once on three simulated labelled scans (make_labelled_scans.py)
# at 0.1 m: the labelled LiDAR benchmark cannot rot. Its figures are not checked (--exit-zero);
# the tables, the failing places' CSV and the picture must be there.
# Usage: kitti_labels_smoke.sh OCTOTRAV SOURCE_DIR WORK_DIR
# Exits 77 (skipped) when Debian's python3 lacks a package the benchmark needs.
set -euo pipefail
octotrav="$1" src="$2" work="$3"
rm -rf "$work"
status=0
/usr/bin/python3 "$src/tests/benchmarks/make_labelled_scans.py" "$work/data" 3 || status=$?
[[ $status -eq 0 ]] || exit "$status"
/usr/bin/python3 "$src/benchmarks/kitti_labels.py" --octotrav "$octotrav" "$work/data" \
  --dump "$work/dump" --exit-zero -- --resolution 0.1
for f in failing.csv 00.png; do
  [[ -s "$work/dump/$f" ]] || { echo "kitti_labels_smoke: no $work/dump/$f" >&2; exit 1; }
done
# The CSV holds a header and the failing places, each with the columns of the header.
/usr/bin/python3 - "$work/dump/failing.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0][:5] == ["x", "y", "z", "seq", "measure"], rows[0]
assert all(len(r) == len(rows[0]) for r in rows), "ragged rows"
PY
