#!/usr/bin/env bash
# The ground station: receives what pipelines/stream-ground.sh sends
# (MPEG-TS with H.264 and the track as KLV), decodes the video, puts the
# board's track back on each frame from the KLV (mcvtklvdec), draws it
# (mcvtoverlay: the box from the metadata, not from the pixels), shows or
# records it, and writes the results file (docs/ground-station.md).
#
#   pipelines/ground-station.sh [--transport udp|srt] [--port PORT] [--sink display|none|FILE.mp4] [--record FILE.ts] [--results FILE] [--json FILE] [--max-behind SECONDS] [--print]
#
# --transport udp (default): udpsrc on --port (5600); srt: srtsrc as an
#   SRT listener on --port, which the board calls.
# --sink display (default): autovideosink, as frames come (no clock sync:
#   the lowest latency); none: fakesink; FILE.mp4: the drawn video, H.264.
# --record FILE.ts: also the stream as received, untouched.
# --results FILE / --json FILE: mcvtresults' OTB and JSON-lines files of
#   the boxes the KLV carries.
# --max-behind SECONDS (default 2): how far the ground may fall behind the
#   stream before it drops the oldest frames; 0: it drops none (every frame
#   decoded and written, however late, as the tests need).
# --print: prints the pipeline (gst-launch-1.0's syntax) instead of running
#   it, for a tool that runs it itself (pipelines/bench-latency.py).
#
# Runs until the sender's stream is stopped here: Ctrl-C (gst-launch -e)
# or SIGTERM end it cleanly, the files complete.
set -euo pipefail

die() { echo "ground-station.sh: $*" >&2; exit 1; }
usage() { sed -n '8p' "$0" | sed 's/^#   /usage: /'; }
here=$(dirname "${BASH_SOURCE[0]}")

transport=udp port=5600 sink=display record= results= json= max_behind=2 print=
while [ $# -gt 0 ]; do
  case "$1" in
    --transport|--port|--sink|--record|--results|--json)
      [ $# -ge 2 ] || die "$1 needs a value"
      printf -v "${1#--}" '%s' "$2"; shift 2 ;;
    --max-behind)
      [ $# -ge 2 ] || die "$1 needs a value"
      max_behind=$2; shift 2 ;;
    --print) print=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument $1" ;;
  esac
done
case "$transport" in udp|srt) ;; *) die "unknown transport '$transport' (udp or srt)" ;; esac
[[ $port =~ ^[1-9][0-9]*$ ]] || die "--port '$port' is not a port number"
[[ $max_behind =~ ^[0-9]+$ ]] || die "--max-behind '$max_behind' is not a number of seconds"

. "$here/find-plugin.sh"
mcvt_find_plugin
# The board sends constrained-baseline H.264. avdec_h264 with slice threads
# gives each frame out as it comes in; with frame threads (its default) or
# openh264dec, a frame comes out only when the next one goes in: a frame
# of latency, and the last frame of a stream that is not ended never.
if gst-inspect-1.0 avdec_h264 >/dev/null 2>&1; then
  decoder=(avdec_h264 thread-type=slice)
else
  gst-inspect-1.0 openh264dec >/dev/null 2>&1 \
    || die "no H.264 decoder (setup.sh installs avdec_h264, gstreamer1.0-libav)"
  echo "ground-station.sh: avdec_h264 is missing (gstreamer1.0-libav): openh264dec keeps a frame back" >&2
  decoder=(openh264dec)
fi

# ------------------------------------------------------------ the link
# A large socket buffer: a key frame comes as a burst of datagrams.
case "$transport" in
  udp) pipeline=(udpsrc "port=$port" buffer-size=4194304
    "caps=video/mpegts,systemstream=(boolean)true,packetsize=(int)188") ;;
  srt) pipeline=(srtsrc "uri=srt://:$port" mode=listener) ;;
esac
if [ -n "$record" ]; then
  pipeline+=(! tee name=rec rec. ! queue ! filesink "location=$record" async=false rec.)
fi

# ------------------------------------------- demux, decode, the metadata
# The queues: tsdemux pushes video and KLV from one thread, and mcvtklvdec
# holds a frame until its KLV comes. ignore-pcr: the frames keep the
# board's PTS spacing; timed by the PCR, tsdemux corrects them towards the
# packets' arrival, so that they jitter with the link and the CPU load
# (by more than half a frame here) and mcvtresults, which counts frames
# by PTS, would number them wrong. Both queues hold at most --max-behind
# seconds, by time: the link is live, and a ground that falls further
# behind drops the oldest (leaky) rather than growing its latency and its
# memory without bound; with 0 they hold everything.
if [ "$max_behind" -gt 0 ]; then
  q=(queue max-size-buffers=0 max-size-bytes=0 "max-size-time=$((max_behind * 1000000000))" leaky=downstream)
else
  q=(queue max-size-buffers=0 max-size-bytes=0 max-size-time=0)
fi
pipeline+=(! tsdemux name=d ignore-pcr=true
  d. ! video/x-h264,alignment=au ! "${q[@]}" ! h264parse
    ! "${decoder[@]}" ! k.video
  d. ! meta/x-klv ! "${q[@]}" ! k.klv
  mcvtklvdec name=k)
if [ -n "$results$json" ]; then
  pipeline+=(! mcvtresults ${results:+"location=$results"} ${json:+"json-location=$json"})
fi

# ------------------------------------------------------------- the sink
case "$sink" in
  display) pipeline+=(! mcvtoverlay show-text=true ! videoconvert ! autovideosink sync=false) ;;
  none) pipeline+=(! fakesink sync=false) ;;
  *.mp4) pipeline+=(! mcvtoverlay show-text=true ! videoconvert ! x264enc ! mp4mux
    ! filesink "location=$sink") ;;
  *) die "--sink '$sink': display, none or a FILE.mp4" ;;
esac

if [ -n "$print" ]; then echo "${pipeline[*]}"; exit 0; fi
echo "ground-station.sh: $transport $port -> $sink" >&2
# gst-launch in the background, so that SIGTERM (which a script run in the
# background by another cannot turn into SIGINT itself) ends the stream
# with EOS like Ctrl-C.
gst-launch-1.0 -e "${pipeline[@]}" &
launch=$!
trap 'kill -INT $launch 2>/dev/null || true' INT TERM
status=0
wait $launch || status=$?
# A trapped signal ends the wait early (status 128 + the signal): wait
# again for the EOS to go through and for gst-launch's own status.
if [ $status -gt 128 ]; then status=0; wait $launch || status=$?; fi
exit $status
