#!/usr/bin/env bash
# docs/examples/read-meta.py from the build tree: GstMcvt-1.0.typelib
# imports, and on a real sequence the example prints one line per frame
# whose box, state and confidence are those mcvtresults writes from the same
# GstMcvtMeta (pipelines/track-sequence.sh --tracker mcvt-cf: the same
# jpegdec ! mcvttrack), number for number.
#   test-read-meta.sh PYTHON EXAMPLE TRACK_SEQUENCE_SH
# (GI_TYPELIB_PATH, LD_LIBRARY_PATH, GST_PLUGIN_PATH: the build tree's;
# MCVT_SHARED_DIR: the shared folder)
set -euo pipefail
py=$1 example=$2 track_sequence=$3
seq=${MCVT_SHARED_DIR:?}/data/UAV123_10fps/wakeboard7
[ -d "$seq/img" ] || { echo "no $seq/img: cannot run the example on a real sequence"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$py" -c "import gi; gi.require_version('GstMcvt', '1.0'); from gi.repository import GstMcvt" \
  || fail "GstMcvt-1.0 does not import (GI_TYPELIB_PATH=${GI_TYPELIB_PATH:-})"

"$py" "$example" "$seq" > "$tmp/example.txt" || fail "the example failed"
"$track_sequence" --tracker mcvt-cf "$seq" "$tmp/pipeline" > /dev/null

frames=$(ls "$seq/img" | grep -c '\.jpg$')
lines=$(wc -l < "$tmp/example.txt")
[ "$lines" -eq "$frames" ] || fail "the example printed $lines lines for $frames frames"

"$py" - "$tmp/example.txt" "$tmp/pipeline/results.txt" "$tmp/pipeline/results.jsonl" \
    "$seq/groundtruth_rect.txt" <<'PY'
import json, math, re, sys

example, results, jsonl, groundtruth = sys.argv[1:]
rows = []
for n, line in enumerate(open(example)):
    m = re.fullmatch(r"frame=(\d+) box=(\S+) state=(\S+) confidence=(\S+)\n", line)
    if not m:
        sys.exit(f"example line {n + 1} is not 'frame= box= state= confidence=': {line!r}")
    rows.append(m.groups())
boxes = [l.strip() for l in open(results)]
states = [json.loads(l) for l in open(jsonl)]
if not (len(rows) == len(boxes) == len(states)):
    sys.exit(f"{len(rows)} example lines, {len(boxes)} results lines, {len(states)} JSON lines")
gt = [float(v) for v in re.split(r"[,\s]+", open(groundtruth).readline().strip())]
for n, ((frame, box, state, confidence), want_box, j) in enumerate(zip(rows, boxes, states)):
    where = f"frame {n}"
    if int(frame) != n:
        sys.exit(f"{where}: the example says frame={frame}")
    if box != want_box:
        sys.exit(f"{where}: the example's box {box}, mcvtresults' {want_box}")
    x, y, w, h = (float(v) for v in box.split(","))
    if not all(math.isfinite(v) for v in (x, y, w, h)) or w <= 0 or h <= 0:
        sys.exit(f"{where}: box {box} is not a box")
    if state != j["state"]:
        sys.exit(f"{where}: the example's state {state}, mcvtresults' {j['state']}")
    c = float(confidence)
    if not 0 <= c <= 1 or abs(c - j["confidence"]) > 1e-9:
        sys.exit(f"{where}: the example's confidence {confidence}, mcvtresults' {j['confidence']}")
if [float(v) for v in rows[0][1].split(",")] != gt or rows[0][2] != "tracking":
    sys.exit(f"frame 0: {rows[0][1]} {rows[0][2]}, not the init box {gt} tracking")
tracked = sum(s != "lost" for _, _, s, _ in rows)
print(f"{len(rows)} frames, boxes and states those of mcvtresults, {tracked} not lost")
PY
