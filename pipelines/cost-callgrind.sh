#!/usr/bin/env bash
# What a frame costs, in instructions, and what that makes on a board's
# core. Runs a 1280x720 sequence through `jpegdec ! mcvttrack` and through
# `jpegdec ! mcvtbin mode=sync` under valgrind's callgrind (one thread: the
# instruction counts do not depend on the machine's load) and reads the
# inclusive instruction counts of each element's per-frame function and of
# the library's stages. The verifier's cost is given per network run
# (mcvt_siamese_evaluate), apart from the frames'. Then, for a 30 fps
# camera, the share of one core of a Raspberry Pi 4 (Cortex-A72) and 5
# (Cortex-A76) it needs, under the assumptions printed with the table.
#
#   pipelines/cost-callgrind.sh [SEQ_DIR] [FRAMES]
#       (default ../shared/data/UAV123_10fps/boat5, 40 frames; needs valgrind)
set -euo pipefail
die() { echo "cost-callgrind.sh: $*" >&2; exit 1; }
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/find-plugin.sh"
case "${1:-}" in -h|--help) sed -n '12,13p' "$0" | sed 's/^#   /usage: /; s/^#//'; exit 0 ;; esac
seq=${1:-$here/../../shared/data/UAV123_10fps/boat5}
frames=${2:-40}
[[ $frames =~ ^[1-9][0-9]*$ ]] && [ "$frames" -ge 3 ] || die "FRAMES '$frames' is not a number of at least 3"
[ -f "$seq/groundtruth_rect.txt" ] || die "$seq: no groundtruth_rect.txt"
command -v valgrind > /dev/null && command -v callgrind_annotate > /dev/null \
  || die "valgrind is not installed (apt-get install valgrind)"
mcvt_find_plugin
pattern=$(ls "$seq/img" | head -n 1 | sed -E 's/[0-9]+\.jpe?g$//')
digits=$(ls "$seq/img" | head -n 1 | sed -E 's/^[^0-9]*([0-9]+)\.jpe?g$/\1/' | tr -d '\n' | wc -c)
first=$(ls "$seq/img" | head -n 1 | sed -E 's/^[^0-9]*0*([0-9]+)\.jpe?g$/\1/')
ext=$(ls "$seq/img" | head -n 1 | sed -E 's/.*\.//')
box=$(head -n 1 "$seq/groundtruth_rect.txt" | tr -d '\r' | tr '\t ' ',,')
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Profiles ELEMENT...; writes $tmp/NAME.out (callgrind) and NAME.jsonl.
profile() {
  local name=$1
  shift
  GST_REGISTRY_FORK=no valgrind --tool=callgrind --callgrind-out-file="$tmp/$name.out" \
    gst-launch-1.0 -q multifilesrc "location=$seq/img/$pattern%0${digits}d.$ext" "index=$first" \
    "stop-index=$((first + frames - 1))" caps=image/jpeg,framerate=30/1 ! jpegdec \
    ! "$@" "init-box=$box" ! mcvtresults "json-location=$tmp/$name.jsonl" ! fakesink \
    > "$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log" >&2; die "the $name pipeline failed"; }
  callgrind_annotate --inclusive=yes --threshold=100 "$tmp/$name.out" > "$tmp/$name.txt" 2>/dev/null
}

# The inclusive instructions of FUNCTION in profile NAME (0 when absent).
ir() {
  # lines: "453,043,152 (45.01%)  ???:function [library]", the share
  # padded ("( 5.26%)") when short
  awk -v f="$2" '{ for (i = 2; i <= NF; i++) if ($i ~ ("[:]" f "$")) { gsub(",", "", $1); print $1; found = 1; exit } }
    END { if (!found) print 0 }' "$tmp/$1.txt"
}

profile track mcvttrack
# valgrind runs the network some 50 times slower: the wait for its verdicts too
profile bin mcvtbin mode=sync verdict-timeout=3600000
runs=$(grep -c '"verified":true' "$tmp/bin.jsonl" || true)
tracked=$((frames - 1))   # the first frame starts the track

# Assumptions for the boards: instructions per cycle for this code (FFTs,
# OpenCV's resize and DNN, scalar feature loops) and the clock.
a72_ghz=1.8 a72_ipc=1.0   # Raspberry Pi 4 (BCM2711, 1.8 GHz since 2020)
a76_ghz=2.4 a76_ipc=2.0   # Raspberry Pi 5 (BCM2712)

python3 - "$tracked" "$runs" "$a72_ghz" "$a72_ipc" "$a76_ghz" "$a76_ipc" \
  "$(ir track gst_mcvt_track_transform_frame_ip)" "$(ir track mcvt_tracker_init)" \
  "$(ir track mcvt_tracker_extract)" "$(ir track mcvt_tracker_respond)" \
  "$(ir track mcvt_tracker_fuse)" "$(ir track mcvt_tracker_gate)" "$(ir track mcvt_tracker_finish)" \
  "$(ir bin gst_mcvt_features_transform_frame_ip)" "$(ir bin gst_mcvt_cf_track_transform_frame_ip)" \
  "$(ir bin gst_mcvt_fusion_transform_frame_ip)" "$(ir bin gst_mcvt_gate_transform_frame_ip)" \
  "$(ir bin gst_mcvt_update_transform_frame_ip)" "$(ir bin gst_mcvt_verify_transform_frame_ip)" \
  "$(ir bin mcvt_siamese_evaluate)" "$(ir bin mcvt_siamese_set_template)" "$seq" <<'PY'
import sys
a = sys.argv[1:]
tracked, runs = int(a[0]), int(a[1])
a72_ghz, a72_ipc, a76_ghz, a76_ipc = map(float, a[2:6])
(track, init, extract, respond, fuse, gate, finish,
 features, cftrack, fusion, gate_el, update, verify, evaluate, template) = map(int, a[6:21])
seq = a[21]
M = 1e6
def share(ir_per_frame, ghz, ipc):
    return 100 * ir_per_frame * 30 / (ghz * 1e9 * ipc)
print(f"{seq}: {tracked + 1} frames at 1280x720 under callgrind (one thread); "
      f"mcvtbin's network ran on {runs} of the {tracked} tracked frames")
print()
print("| element, stage | instructions per tracked frame (M) |")
print("| --- | --- |")
print(f"| mcvttrack, whole (gst_mcvt_track_transform_frame_ip, the start frame apart) | {(track - init) / tracked / M:.1f} |")
for name, v in (("extract (features of the search patch)", extract), ("respond (the filters' responses)", respond),
                ("fuse", fuse), ("gate (ISLR)", gate), ("finish (scale filter, model update)", finish)):
    print(f"| - {name} | {v / tracked / M:.1f} |")
cf = features + cftrack + fusion + gate_el + update - template
print(f"| mcvtbin, the filters' stages (features to update, the start frame's template apart) | {cf / tracked / M:.1f} |")
print(f"| mcvtbin, the verifier (mcvtverify), per tracked frame | {(verify - template) / tracked / M:.1f} |")
per_run = evaluate / max(1, runs)
print(f"| one network run (mcvt_siamese_evaluate: crop, backbone, head) | {per_run / M:.1f} |")
print()
whole_track = (track - init) / tracked
whole_bin = (cf + verify - template) / tracked
print("At 30 fps, the share of one core (instructions x 30 / (clock x IPC)):")
print()
print("| | per frame (M instr.) | Pi 4, Cortex-A72 | Pi 5, Cortex-A76 |")
print("| --- | --- | --- | --- |")
for label, v in (("mcvttrack (the filters)", whole_track), ("mcvtbin (filters + network on its schedule)", whole_bin),
                 ("the network on every frame (NanoTrack alone)", per_run)):
    print(f"| {label} | {v / M:.1f} | {share(v, a72_ghz, a72_ipc):.0f} % | {share(v, a76_ghz, a76_ipc):.0f} % |")
print()
print(f"Assumptions: Cortex-A72 at {a72_ghz} GHz retiring {a72_ipc} instruction per cycle, Cortex-A76 at "
      f"{a76_ghz} GHz retiring {a76_ipc}; the x86-64 instruction counts measured here taken as the arm64 "
      "counts (see docs/design.md, \"On a board\").")
PY
