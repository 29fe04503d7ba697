#!/usr/bin/env bash
# The pipelines give the library's boxes: every sequence under DATA through
# pipelines/track-sequence.sh against mcvt-bench --pixels i420 (the planes
# jpegdec gives, through mcvt_tracker_track on one thread), result files
# compared byte for byte:
#   --tracker mcvt --mode sync (jpegdec ! mcvtbin: the stage elements, the
#     verifier on its tee branch)         against mcvt-bench's mcvt
#   --tracker mcvt-cf (jpegdec ! mcvttrack) against mcvt-bench's mcvt-cf
#
#   test-library-equality.sh MCVT_BENCH TRACK_SEQUENCE_SH DATA
set -euo pipefail

bench=$1 script=$2 data=$3
[ -d "$data" ] || { echo "no $data: nothing to compare"; exit 77; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$bench" --pixels i420 --trackers mcvt,mcvt-cf --json "$out/bench.json" --results "$out/bench" \
  "$data" > "$out/bench.log"
n=0
while IFS= read -r img; do
  seq=$(dirname "$img")
  name=$(basename "$seq")
  for tracker in mcvt mcvt-cf; do
    expected=$out/bench/$tracker/$name.txt
    [ -f "$expected" ] || { echo "mcvt-bench wrote no $expected"; exit 1; }
    args=(--tracker "$tracker")
    [ "$tracker" = mcvt ] && args+=(--mode sync)
    "$script" "${args[@]}" "$seq" "$out/pipeline/$tracker/$name" > /dev/null
    if ! cmp -s "$expected" "$out/pipeline/$tracker/$name/results.txt"; then
      echo "FAIL $name, $tracker: the pipeline's boxes differ from the library's:"
      diff "$expected" "$out/pipeline/$tracker/$name/results.txt" | head -6
      exit 1
    fi
  done
  verified=$(grep -c '"verified": *true' "$out/pipeline/mcvt/$name/results.jsonl" || true)
  echo "$name: $(wc -l < "$expected") boxes, identical for mcvt ($verified frames verified) and mcvt-cf"
  n=$((n + 1))
done < <(find "$data" -type d -name img | sort)
[ "$n" -gt 0 ] || { echo "no sequence found under $data"; exit 1; }
python3 - "$out/bench.json" <<'PY'
import json, sys
o = json.load(open(sys.argv[1]))["trackers"]["mcvt"]["overall"]
print(f"mcvt-bench's mcvt verified {o['verified']}, corrected {o['corrected']} and found the target hidden on {o['hidden']} of {o['frames']} frames")
assert o["verified"] > 0, "no frame was verified: the comparison would not test the verifier's branch"
assert o["hidden"] > 0, "no frame was found hidden: the comparison would not test the hold of the track"
PY
echo "$n sequences: the pipelines' boxes are the library's, byte for byte"
