#!/usr/bin/env bash
# The pipeline gives the library's boxes: every sequence under DATA through
# pipelines/track-sequence.sh (multifilesrc ! jpegdec ! mcvttrack !
# mcvtresults) against mcvt-bench --pixels i420 (the same decoded planes
# through mcvt_tracker_track), result files compared byte for byte.
#
#   test-library-equality.sh MCVT_BENCH TRACK_SEQUENCE_SH DATA
set -euo pipefail

bench=$1 script=$2 data=$3
[ -d "$data" ] || { echo "no $data: nothing to compare"; exit 77; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$bench" --pixels i420 --trackers mcvt-cf --results "$out/bench" "$data" > "$out/bench.log"
n=0
while IFS= read -r img; do
  seq=$(dirname "$img")
  name=$(basename "$seq")
  expected=$out/bench/mcvt-cf/$name.txt
  [ -f "$expected" ] || { echo "mcvt-bench wrote no $expected"; exit 1; }
  "$script" --tracker mcvt "$seq" "$out/pipeline/$name" > /dev/null
  if ! cmp -s "$expected" "$out/pipeline/$name/results.txt"; then
    echo "FAIL $name: the pipeline's boxes differ from the library's:"
    diff "$expected" "$out/pipeline/$name/results.txt" | head -6
    exit 1
  fi
  echo "$name: $(wc -l < "$expected") boxes, identical"
  n=$((n + 1))
done < <(find "$data" -type d -name img | sort)
[ "$n" -gt 0 ] || { echo "no sequence found under $data"; exit 1; }
echo "$n sequences: the pipeline's boxes are the library's, byte for byte"
