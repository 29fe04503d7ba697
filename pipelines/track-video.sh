#!/usr/bin/env bash
# Tracks one target through a video file with the whole MCVT (mcvtbin):
# filesrc ! decodebin, the boxes into OUT_DIR/results.txt (OTB lines) and
# OUT_DIR/results.jsonl (the state of each frame).
#
#   pipelines/track-video.sh --init-box x,y,w,h [--mode auto|sync|async]
#       [--sink none|display|FILE.avi] VIDEO OUT_DIR
#
# --mode: mcvtbin's (auto: sync, since a file is not live: the boxes are the
#   library's).
# --sink none (default): results only; display: the overlay on
#   autovideosink; FILE.avi: the overlay as Motion-JPEG video.
set -euo pipefail

die() { echo "track-video.sh: $*" >&2; exit 1; }
usage() { sed -n '6,7p' "$0" | sed '1s/^#   /usage: /; 2,$s/^#/ /'; }

mode=auto sink=none init_box=
while [ $# -gt 0 ]; do
  case "$1" in
    --init-box|--mode|--sink) [ $# -ge 2 ] || die "$1 needs a value" ;;&
    --init-box) init_box=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --sink) sink=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    -*) usage >&2; die "unknown option $1" ;;
    *) break ;;
  esac
done
[ $# -eq 2 ] || { usage >&2; exit 2; }
video=$1 out=$2
. "$(dirname "${BASH_SOURCE[0]}")/find-plugin.sh"
[ -n "$init_box" ] || { usage >&2; die "--init-box is required: the target's box on the first frame"; }
mcvt_check_box "$init_box"
[ -f "$video" ] || die "$video: no such file"
case "$mode" in auto|sync|async) ;; *) die "unknown mode '$mode' (auto, sync or async)" ;; esac
mcvt_find_plugin

mkdir -p "$out"
pipeline=(filesrc "location=$video" ! decodebin ! videoconvert
  ! "video/x-raw,format={I420,NV12,YUY2,UYVY,RGB,BGR,RGBx,BGRx,GRAY8}"
  ! mcvtbin "init-box=$init_box" "mode=$mode"
  ! mcvtresults "location=$out/results.txt" "json-location=$out/results.jsonl")
case "$sink" in
  none) pipeline+=(! fakesink) ;;
  display) pipeline+=(! mcvtoverlay show-text=true ! videoconvert ! autovideosink) ;;
  *.avi) pipeline+=(! mcvtoverlay show-text=true ! videoconvert ! jpegenc ! avimux ! filesink "location=$sink") ;;
  *) die "unknown sink '$sink' (none, display or a FILE.avi)" ;;
esac
if ! gst-launch-1.0 -e "${pipeline[@]}" > "$out/gst-launch.log" 2>&1; then
  cat "$out/gst-launch.log" >&2
  die "the pipeline failed (log: $out/gst-launch.log)"
fi
echo "track-video.sh: wrote $out/results.txt ($(wc -l < "$out/results.txt") lines), $out/results.jsonl"
[ "$sink" = none ] || [ "$sink" = display ] || echo "track-video.sh: wrote $sink"
