#!/usr/bin/env bash
# Tracks one target live from a camera with the whole MCVT (mcvtbin) and
# shows the overlay on a display, or sinks it.
#
#   pipelines/track-camera.sh --init-box x,y,w,h [--source "ELEMENT PROP=V ..."]
#       [--caps CAPS] [--mode auto|sync|async] [--sink display|fakesink]
#       [--results FILE] [--num-buffers N]
#
# --source: the camera element and its properties, as in gst-launch
#   (default "v4l2src device=/dev/video0"; a Raspberry Pi CSI camera:
#   "libcamerasrc"; a Jetson CSI camera: "nvarguscamerasrc sensor-id=0";
#   for a test without a camera: "videotestsrc is-live=true pattern=ball").
# --caps: what to ask of the camera (default
#   video/x-raw,width=1280,height=720,framerate=30/1); videoconvert then
#   gives the tracker I420 unless the camera gives a format it takes itself
#   (I420, NV12, YUY2, UYVY, RGB, BGR, RGBx, BGRx, GRAY8: a USB webcam's
#   YUY2, a thermal camera's GRAY8), in which case it is passed as it is.
# --mode: mcvtbin's (auto: async, since a camera is live: the streaming
#   thread never waits for the verifier).
# --sink display (default): autovideosink; fakesink: sync=true, for a
#   board without a display or a test.
# --results FILE: the boxes as OTB lines (mcvtresults), and FILE.jsonl with
#   the state of each frame.
# --num-buffers N: stop after N frames (default: run until interrupted;
#   gst-launch -e sends EOS on Ctrl-C, so the results file is complete).
set -euo pipefail

die() { echo "track-camera.sh: $*" >&2; exit 1; }
usage() { sed -n '5,7p' "$0" | sed '1s/^#   /usage: /; 2,$s/^#/ /'; }

source_desc="v4l2src device=/dev/video0"
caps=video/x-raw,width=1280,height=720,framerate=30/1
mode=auto sink=display results= num_buffers= init_box=
while [ $# -gt 0 ]; do
  case "$1" in
    --init-box|--source|--caps|--mode|--sink|--results|--num-buffers)
      [ $# -ge 2 ] || die "$1 needs a value" ;;&
    --init-box) init_box=$2; shift 2 ;;
    --source) source_desc=$2; shift 2 ;;
    --caps) caps=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --sink) sink=$2; shift 2 ;;
    --results) results=$2; shift 2 ;;
    --num-buffers) num_buffers=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument $1" ;;
  esac
done
. "$(dirname "${BASH_SOURCE[0]}")/find-plugin.sh"
[ -n "$init_box" ] || { usage >&2; die "--init-box is required: the target's box on the first frame"; }
mcvt_check_box "$init_box"
case "$mode" in auto|sync|async) ;; *) die "unknown mode '$mode' (auto, sync or async)" ;; esac
case "$sink" in display) sink_desc=(autovideosink) ;; fakesink) sink_desc=(fakesink sync=true) ;;
  *) die "unknown sink '$sink' (display or fakesink)" ;; esac
[ -z "$num_buffers" ] || [[ $num_buffers =~ ^[1-9][0-9]*$ ]] || die "--num-buffers '$num_buffers' is not a positive number"

read -r -a source_args <<< "$source_desc"
case "${source_args[0]}" in
  v4l2src)
    device=/dev/video0
    for a in "${source_args[@]}"; do [[ $a == device=* ]] && device=${a#device=}; done
    [ -e "$device" ] || die "no camera at $device (pass --source, e.g. \"libcamerasrc\" or \"videotestsrc is-live=true\")" ;;
esac
gst-inspect-1.0 "${source_args[0]}" >/dev/null 2>&1 || die "no GStreamer element ${source_args[0]} (from --source)"
mcvt_find_plugin
[ -z "$num_buffers" ] || source_args+=("num-buffers=$num_buffers")

pipeline=("${source_args[@]}" ! "$caps" ! videoconvert
  ! "video/x-raw,format={I420,NV12,YUY2,UYVY,RGB,BGR,RGBx,BGRx,GRAY8}"
  ! mcvtbin "init-box=$init_box" "mode=$mode")
[ -z "$results" ] || pipeline+=(! mcvtresults "location=$results" "json-location=$results.jsonl")
pipeline+=(! mcvtoverlay show-text=true ! videoconvert ! "${sink_desc[@]}")

echo "track-camera.sh: gst-launch-1.0 -e ${pipeline[*]}"
gst-launch-1.0 -e "${pipeline[@]}"
[ -z "$results" ] || echo "track-camera.sh: wrote $results ($(wc -l < "$results") lines) and $results.jsonl"
