#!/usr/bin/env bash
# pipelines/track-sequence.sh on real sequences with differently numbered
# frames (0001.jpg, img000001.jpg), with each tracker, with an overlay, and
# on bad input.
#   test-track-sequence.sh SCRIPT   (MCVT_SHARED_DIR: the shared folder)
set -euo pipefail
script=$1
data=${MCVT_SHARED_DIR:?}/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Every line four numbers (or NaN), as many lines as frames.
check_results() {
  local file=$1 frames=$2 first=$3
  [ "$(wc -l < "$file")" -eq "$frames" ] || fail "$file: $(wc -l < "$file") lines, not $frames"
  grep -Evq '^(-?[0-9.e+-]+|NaN),(-?[0-9.e+-]+|NaN),(-?[0-9.e+-]+|NaN),(-?[0-9.e+-]+|NaN)$' "$file" \
    && fail "$file: a line is not x,y,w,h"
  [ -z "$first" ] || [ "$(head -n 1 "$file")" = "$first" ] \
    || fail "$file: first line $(head -n 1 "$file"), not $first"
}

crossing=$data/OTB100/Crossing     # 0001.jpg ... 0120.jpg
s0601=$data/UAVDT/S0601            # img000001.jpg ... img000082.jpg

"$script" "$crossing" "$tmp/mcvt" > "$tmp/mcvt.out"
check_results "$tmp/mcvt/results.txt" 120 "205,151,17,50"
[ "$(wc -l < "$tmp/mcvt/results.jsonl")" -eq 120 ] || fail "results.jsonl: not 120 lines"
grep -q "wrote $tmp/mcvt/results.txt (120 lines" "$tmp/mcvt.out" || fail "no report of what was written"

"$script" --tracker mcvt "$s0601" "$tmp/s0601" > /dev/null
check_results "$tmp/s0601/results.txt" 82 "$(head -n 1 "$s0601/groundtruth_rect.txt" | tr -d '\r')"

# cvtracker gives no box on the frame it starts on: NaN there, boxes after.
"$script" --tracker cvtracker-csrt "$crossing" "$tmp/csrt" > /dev/null
check_results "$tmp/csrt/results.txt" 120 "NaN,NaN,NaN,NaN"
grep -q '^[0-9]' <(sed -n 2p "$tmp/csrt/results.txt") || fail "cvtracker's boxes are not written"

"$script" --tracker none "$crossing" "$tmp/none" > /dev/null
[ ! -e "$tmp/none/results.txt" ] || fail "--tracker none wrote results"

# The overlay recorded to H.264 in sync mode (mcvtbin waits for each verdict
# while x264enc holds its lookahead of frames and the sink has not
# prerolled; issue 12): the video is written and the boxes are those of the
# run without the overlay. setup.sh installs x264enc
# (gstreamer1.0-plugins-ugly).
gst-inspect-1.0 x264enc > /dev/null 2>&1 \
  || fail "x264enc is missing (setup.sh installs gstreamer1.0-plugins-ugly)"
"$script" --mode sync --overlay "$tmp/overlay/crossing.mp4" "$crossing" "$tmp/overlay" > /dev/null 2>&1 \
  || fail "the sync pipeline into x264enc failed: $(tail -n 3 "$tmp/overlay/gst-launch.log")"
[ -s "$tmp/overlay/crossing.mp4" ] || fail "no video written"
cmp -s "$tmp/overlay/results.txt" "$tmp/mcvt/results.txt" \
  || fail "the boxes with the H.264 overlay differ from those without"
# An overlay FILE that is not .mp4 is a folder of PNG frames.
"$script" --overlay "$tmp/overlay/frames" "$crossing" "$tmp/overlay-png" > /dev/null 2>&1
pngs=("$tmp"/overlay/frames/*.png)
[ ${#pngs[@]} -eq 120 ] || fail "${#pngs[@]} overlay frames, not 120"

# Bad input: a non-zero exit and a message naming the folder.
for bad in "$tmp/no-such-sequence" "$tmp"; do
  if "$script" "$bad" "$tmp/bad" 2> "$tmp/err"; then fail "$bad accepted"; fi
  grep -q "$bad" "$tmp/err" || fail "the error does not name $bad: $(cat "$tmp/err")"
done
if "$script" --tracker kcf "$crossing" "$tmp/bad" 2> /dev/null; then fail "unknown tracker accepted"; fi
echo "ok"
