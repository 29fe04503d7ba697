#!/usr/bin/env bash
# End-to-end check of mcvt-synth-sequence and mcvt-annotate on a short sequence.
# usage: test-tools.sh SYNTH ANNOTATE WORK_DIR
set -euo pipefail
synth=$1 annotate=$2 work=$3
passed=0 failed=0

check() {  # check DESCRIPTION COMMAND...: one pass or fail line per check
  local what=$1; shift
  if "$@"; then passed=$((passed + 1)); echo "ok: $what"
  else failed=$((failed + 1)); echo "FAILED: $what"; fi
}
count() { find "$1" -maxdepth 1 -name '*.jpg' | wc -l; }
lines() { grep -c . "$1"; }

rm -rf "$work"
mkdir -p "$work"
seq=$work/seq

"$synth" --frames 12 --size 320x180 "$seq"
check "synth writes 12 frames" test "$(count "$seq/img")" -eq 12
check "synth writes 12 ground-truth lines" test "$(lines "$seq/groundtruth_rect.txt")" -eq 12
check "every ground-truth line is x,y,w,h" \
  test "$(grep -Ecvx -- '-?[0-9]+,-?[0-9]+,[0-9]+,[0-9]+' "$seq/groundtruth_rect.txt")" -eq 0

"$synth" --frames 12 --size 320x180 "$work/again"
check "synth is deterministic" diff -r "$seq" "$work/again"

"$synth" --frames 5 --size 320x180 "$work/again"
check "a shorter rerun leaves no stale frames" test "$(count "$work/again/img")" -eq 5

"$annotate" --groundtruth --sheet "$work/sheet.png" --video "$work/seq.avi" \
  "$seq" "$seq/groundtruth_rect.txt" "$work/ann"
check "annotate writes 12 frames" test "$(count "$work/ann")" -eq 12
check "annotate writes the sheet" test -s "$work/sheet.png"
check "annotate writes the video" test -s "$work/seq.avi"

"$annotate" --every 5 "$seq" "$seq/groundtruth_rect.txt" "$work/every"
check "--every 5 writes frames 1, 6, 11" \
  test "$(cd "$work/every" && echo *.jpg)" = "000001.jpg 000006.jpg 000011.jpg"

# Errors must fail and name the offending path.
head -n 7 "$seq/groundtruth_rect.txt" > "$work/short.txt"
fails_naming() {  # fails_naming PATH COMMAND...: non-zero exit, PATH in stderr
  local path=$1; shift
  local err
  if err=$("$@" 2>&1 >/dev/null); then return 1; fi
  [[ $err == *"$path"* ]]
}
check "too few result lines is an error naming the file" \
  fails_naming "$work/short.txt" "$annotate" "$seq" "$work/short.txt" "$work/x"
check "a missing sequence folder is an error naming it" \
  fails_naming "$work/nowhere" "$annotate" "$work/nowhere" "$work/short.txt" "$work/x"
cp -r "$seq" "$work/broken"
echo "not a jpeg" > "$work/broken/img/000003.jpg"
check "an unreadable frame is an error naming it" \
  fails_naming "$work/broken/img/000003.jpg" "$annotate" "$work/broken" "$seq/groundtruth_rect.txt" "$work/x"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
