#!/usr/bin/env bash
# Tracks one target live from a camera with the whole MCVT (mcvtbin) and
# shows the overlay on a display, or sinks it.
#
#   pipelines/track-camera.sh --init-box x,y,w,h [--source "ELEMENT PROP=V ..."]
#       [--caps CAPS] [--decoder ELEMENT] [--convert ELEMENT] [--mode auto|sync|async]
#       [--sink display|fakesink] [--results FILE] [--num-buffers N]
#
# --source: the camera element and its properties, as in gst-launch
#   (default "v4l2src device=/dev/video0"; a Raspberry Pi CSI camera:
#   "libcamerasrc"; a Jetson CSI camera: "nvarguscamerasrc sensor-id=0";
#   for a test without a camera: "videotestsrc is-live=true pattern=ball").
#   A chain ("A ! B") is taken as it is; --num-buffers goes to its first
#   element, which must have that property.
# --caps: what to ask of the camera (default
#   video/x-raw,width=1280,height=720,framerate=30/1). image/jpeg,... asks
#   an MJPEG camera (most USB webcams at 720p and above) for its JPEG
#   frames, decoded by --decoder.
# --decoder: the JPEG decoder for image/jpeg caps (default: the board's
#   hardware decoder when GStreamer has one, v4l2jpegdec (Raspberry Pi) or
#   nvjpegdec (Jetson), else jpegdec).
# --convert: the converter between the camera and the tracker (default
#   videoconvert, which passes the formats the tracker takes as they are:
#   I420, NV12, YUY2, UYVY, RGB, BGR, RGBx, BGRx, GRAY8: a USB webcam's
#   YUY2, a thermal camera's GRAY8). Cameras that give buffers in device
#   memory need the platform's: on a Jetson, nvarguscamerasrc gives
#   video/x-raw(memory:NVMM), which --convert nvvidconv brings into system
#   memory (docs/plugins.md, "Cameras").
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
mode=auto sink=display results= num_buffers= init_box= decoder= convert=videoconvert
while [ $# -gt 0 ]; do
  case "$1" in
    --init-box|--source|--caps|--decoder|--convert|--mode|--sink|--results|--num-buffers)
      [ $# -ge 2 ] || die "$1 needs a value" ;;&
    --init-box) init_box=$2; shift 2 ;;
    --source) source_desc=$2; shift 2 ;;
    --caps) caps=$2; shift 2 ;;
    --decoder) decoder=$2; shift 2 ;;
    --convert) convert=$2; shift 2 ;;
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
first=${source_args[0]}
case "$first" in
  v4l2src)
    device=/dev/video0
    for a in "${source_args[@]}"; do
      [ "$a" = "!" ] && break
      [[ $a == device=* ]] && device=${a#device=}
    done
    [ -e "$device" ] || die "no camera at $device (pass --source, e.g. \"libcamerasrc\" or \"videotestsrc is-live=true\")" ;;
esac
gst-inspect-1.0 "$first" >/dev/null 2>&1 || die "no GStreamer element $first (from --source)"
# num-buffers belongs to the source, the chain's first element, whatever
# follows it.
if [ -n "$num_buffers" ]; then
  # read whole first: grep -q would close the pipe under gst-inspect-1.0,
  # and pipefail would take its SIGPIPE for a missing property
  page=$(gst-inspect-1.0 "$first" 2>/dev/null)
  grep -q '^  num-buffers ' <<< "$page" \
    || die "--num-buffers: $first (the first element of --source) has no num-buffers property"
  source_args=("$first" "num-buffers=$num_buffers" "${source_args[@]:1}")
fi

# A JPEG camera's frames are decoded on the board's decoder if it has one.
decode=()
if [[ $caps == image/jpeg* ]]; then
  if [ -z "$decoder" ]; then
    for d in v4l2jpegdec nvjpegdec jpegdec; do
      gst-inspect-1.0 "$d" >/dev/null 2>&1 && { decoder=$d; break; }
    done
  fi
  [ -n "$decoder" ] || die "no JPEG decoder for --caps $caps (install gstreamer1.0-plugins-good for jpegdec)"
  read -r -a decoder_args <<< "$decoder"
  gst-inspect-1.0 "${decoder_args[0]}" >/dev/null 2>&1 || die "no GStreamer element ${decoder_args[0]} (from --decoder)"
  decode=(! "${decoder_args[@]}")
elif [ -n "$decoder" ]; then
  die "--decoder is for JPEG cameras (--caps image/jpeg,...)"
fi
read -r -a convert_args <<< "$convert"
gst-inspect-1.0 "${convert_args[0]}" >/dev/null 2>&1 || die "no GStreamer element ${convert_args[0]} (from --convert)"
mcvt_find_plugin

pipeline=("${source_args[@]}" ! "$caps" "${decode[@]}" ! "${convert_args[@]}"
  ! "video/x-raw,format={I420,NV12,YUY2,UYVY,RGB,BGR,RGBx,BGRx,GRAY8}"
  ! mcvtbin "init-box=$init_box" "mode=$mode")
[ -z "$results" ] || pipeline+=(! mcvtresults "location=$results" "json-location=$results.jsonl")
pipeline+=(! mcvtoverlay show-text=true ! videoconvert ! "${sink_desc[@]}")

echo "track-camera.sh: gst-launch-1.0 -e ${pipeline[*]}"
gst-launch-1.0 -e "${pipeline[@]}"
[ -z "$results" ] || echo "track-camera.sh: wrote $results ($(wc -l < "$results") lines) and $results.jsonl"
