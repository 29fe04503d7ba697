#!/usr/bin/env bash
# The board's end of the ground link: tracks a camera (or a sequence, played
# in real time as a camera would give it) and sends the video and the track
# to the ground station as MPEG-TS: H.264 at low latency and the track as
# KLV (mcvtklvenc: ST 0601 with ST 0903 VMTI), frame-accurate, over UDP or
# SRT (docs/ground-station.md).
#
#   pipelines/stream-ground.sh [--sequence SEQ_DIR [--frames N] [--fps N] | --source "ELEMENT PROP=V ..." [--caps CAPS] [--num-buffers N]] [--init-box x,y,w,h|none] [--tracker mcvt|mcvt-cf] [--mode auto|sync|async] [--transport udp|srt] [--host HOST] [--port PORT] [--bitrate KBPS] [--results FILE] [--json FILE] [--select-port PORT] [--messages]
#
# --sequence SEQ_DIR: the frames of a sequence in the OTB layout, decoded by
#   jpegdec and paced at --fps (default 10, the rate of ../shared/data's) by
#   identity sync=true, like a camera; --frames N sends the first N only. The
#   init box defaults to the first ground-truth line.
# --source: a live source (default v4l2src device=/dev/video0), a chain
#   allowed ("A ! B"), then --caps; --num-buffers goes to its first element.
#   When the board cannot keep up with it, frames are dropped before the
#   tracker (the newest two wait), so the latency stays bounded.
# --init-box x,y,w,h starts the track on the first frame; none: no track
#   until one is selected (a camera without --init-box starts without).
# --tracker mcvt (default): mcvtbin, the verifier on its own branch;
#   mcvt-cf: mcvttrack, the correlation filters without the verifier.
# --transport udp (default): udpsink to --host (127.0.0.1) : --port (5600);
#   srt: srtsink calling the ground station's SRT listener there (it waits
#   for the connection: nothing is sent before the ground answers).
# --results FILE / --json FILE: the board's own mcvtresults files (the
#   boxes before encoding, to compare with the ground's).
# --select-port PORT: target selection from the ground (mcvtselect before
#   the tracker listens there for pipelines/select-target.sh's commands; 0:
#   a port the system picks).
# --messages: gst-launch -m, the bus messages on stdout (mcvt-select,
#   mcvt-init, mcvt-state, ...).
#
# Runs until the source ends (gst-launch -e: Ctrl-C or SIGTERM ends the
# stream cleanly, so the results files are complete).
set -euo pipefail

die() { echo "stream-ground.sh: $*" >&2; exit 1; }
usage() { sed -n '8p' "$0" | sed 's/^#   /usage: /'; }
here=$(dirname "${BASH_SOURCE[0]}")

sequence= frames= fps=10 source="v4l2src device=/dev/video0" caps= num_buffers=
init_box= tracker=mcvt mode=auto transport=udp host=127.0.0.1 port=5600 bitrate=2000
results= json= select_port= messages=
while [ $# -gt 0 ]; do
  case "$1" in
    --sequence|--frames|--fps|--source|--caps|--num-buffers|--init-box|--tracker|--mode|--transport|--host|--port|--bitrate|--results|--json|--select-port)
      [ $# -ge 2 ] || die "$1 needs a value"
      v=$2; opt=${1#--}; shift 2
      case "$opt" in
        num-buffers) num_buffers=$v ;; init-box) init_box=$v ;; select-port) select_port=$v ;;
        *) printf -v "$opt" '%s' "$v" ;;
      esac ;;
    --messages) messages=-m; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument $1" ;;
  esac
done
case "$tracker" in mcvt|mcvt-cf) ;; *) die "unknown tracker '$tracker' (mcvt or mcvt-cf)" ;; esac
case "$mode" in auto|sync|async) ;; *) die "unknown mode '$mode' (auto, sync or async)" ;; esac
case "$transport" in udp|srt) ;; *) die "unknown transport '$transport' (udp or srt)" ;; esac
for n in "$fps" "$port" "$bitrate" ${frames:+"$frames"} ${num_buffers:+"$num_buffers"}; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || die "'$n' is not a positive whole number"
done
[ -z "$select_port" ] || [[ $select_port =~ ^[0-9]+$ ]] || die "--select-port '$select_port' is not a port (0: any)"

. "$here/find-plugin.sh"
mcvt_find_plugin
for e in x264enc mpegtsmux $([ "$transport" = srt ] && echo srtsink); do
  gst-inspect-1.0 "$e" >/dev/null 2>&1 || die "$e is not installed (setup.sh installs it)"
done

# ------------------------------------------------------------- the source
if [ -n "$sequence" ]; then
  . "$here/sequence.sh"
  mcvt_sequence "${sequence%/}"
  stop=$seq_stop
  [ -z "$frames" ] || stop=$((seq_start + frames - 1 < seq_stop ? seq_start + frames - 1 : seq_stop))
  [ -n "$init_box" ] || init_box=$seq_init_box
  pipeline=(multifilesrc "location=$seq_pattern" "index=$seq_start" "stop-index=$stop"
    "caps=image/jpeg,framerate=$fps/1" ! jpegdec ! identity sync=true)
else
  read -r -a src <<< "$source"
  [ -z "$num_buffers" ] || src=("${src[0]}" "num-buffers=$num_buffers" "${src[@]:1}")
  pipeline=("${src[@]}")
  [ -z "$caps" ] || pipeline+=(! "$caps")
  pipeline+=(! videoconvert)
fi
[ "$init_box" != none ] || init_box=
[ -z "$init_box" ] || mcvt_check_box "$init_box"

# ------------------------------------------------------------ the tracker
# The queue decodes the next frame while the tracker works on this one.
# From a live source it keeps the newest two frames and drops the older
# ones: a board slower than its camera then skips frames, instead of
# falling further behind with every frame (the latency grew without bound
# with the verifier on 2 busy cores, docs/ground-station.md). A sequence
# keeps every frame. mcvtselect goes right before the tracker: the box it
# hands over must apply to the frame it pushes next.
if [ -n "$sequence" ]; then
  pipeline+=(! queue max-size-buffers=4)
else
  pipeline+=(! queue max-size-buffers=2 max-size-bytes=0 max-size-time=0 leaky=downstream)
fi
[ -z "$select_port" ] || pipeline+=(! mcvtselect tracker=tracker "port=$select_port")
case "$tracker" in
  mcvt) pipeline+=(! mcvtbin name=tracker "mode=$mode") ;;
  mcvt-cf) pipeline+=(! mcvttrack name=tracker) ;;
esac
[ -z "$init_box" ] || pipeline+=("init-box=$init_box")
if [ -n "$results$json" ]; then
  pipeline+=(! mcvtresults ${results:+"location=$results"} ${json:+"json-location=$json"})
fi

# ------------------------------------------------- video + KLV, the link
# zerolatency: no B-frames, no lookahead, a frame out for each frame in; a
# key frame every second and the SPS/PPS before each, for a ground station
# that joins late; 7 TS packets a datagram (1316 bytes, under any MTU).
pipeline+=(! tee name=t
  t. ! queue max-size-buffers=4 ! videoconvert ! x264enc tune=zerolatency speed-preset=ultrafast
    "bitrate=$bitrate" "key-int-max=$fps" ! video/x-h264,profile=constrained-baseline
    ! h264parse config-interval=-1 ! mux.
  t. ! queue max-size-buffers=8 ! mcvtklvenc ! mux.
  mpegtsmux name=mux alignment=7)
case "$transport" in
  udp) pipeline+=(! udpsink "host=$host" "port=$port" sync=false) ;;
  srt) pipeline+=(! srtsink "uri=srt://$host:$port" mode=caller sync=false) ;;
esac

echo "stream-ground.sh: ${sequence:-$source} -> $transport $host:$port" >&2
exec gst-launch-1.0 -e $messages "${pipeline[@]}"
