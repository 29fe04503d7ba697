#!/usr/bin/env bash
# Runs one sequence in the OTB layout through a GStreamer pipeline and
# writes the tracker's boxes as an OTB results file.
#
#   pipelines/track-sequence.sh [--tracker mcvt|mcvt-cf|cvtracker-csrt|none] [--mode auto|sync|async] [--overlay FILE] SEQ_DIR OUT_DIR
#
# SEQ_DIR holds img/ (JPEG frames numbered from any start, with any number
# of digits and an optional prefix: 0001.jpg, 000001.jpg, img00001.jpg)
# and groundtruth_rect.txt; its first line is the initial box.
#
# --tracker mcvt (default): jpegdec ! mcvtbin, the whole MCVT stage by stage
#   with the Siamese verifier on its own branch and thread; --mode picks how
#   the model update takes its verdicts (auto, the default: sync for these
#   files, which are not a live source; sync gives the library's boxes byte
#   for byte; async never waits). The frames stay in jpegdec's format.
# --tracker mcvt-cf: jpegdec ! mcvttrack, the correlation filters only.
# --tracker cvtracker-csrt: gst-plugins-bad's cvtracker algorithm=CSRT, which
#   reads RGB only (videoconvert) and gives its boxes as region-of-interest
#   meta; mcvtresults writes those.
# --tracker none: decodes and sinks, nothing else (no results file).
# --overlay FILE: draws the boxes and an inset of the fused response map
#   (mcvtoverlay) and writes FILE: an .mp4 when
#   x264enc is installed, otherwise PNG frames into the folder FILE (with
#   .mp4 stripped), one per frame.
#
# Writes OUT_DIR/results.txt (one x,y,w,h line per frame, mcvt-bench's
# format), OUT_DIR/results.jsonl (the state per frame) and
# OUT_DIR/gst-launch.log, and prints what it wrote. Run from the source
# tree, it uses the plugin built in build/plugins (or $MCVT_BUILD_DIR/plugins).
set -euo pipefail

die() { echo "track-sequence.sh: $*" >&2; exit 1; }
usage() { sed -n '5p' "$0" | sed 's/^#   /usage: /'; }

tracker=mcvt
mode=auto
overlay=
while [ $# -gt 0 ]; do
  case "$1" in
    --tracker) [ $# -ge 2 ] || die "--tracker needs a value"; tracker=$2; shift 2 ;;
    --tracker=*) tracker=${1#*=}; shift ;;
    --mode) [ $# -ge 2 ] || die "--mode needs a value"; mode=$2; shift 2 ;;
    --mode=*) mode=${1#*=}; shift ;;
    --overlay) [ $# -ge 2 ] || die "--overlay needs a file"; overlay=$2; shift 2 ;;
    --overlay=*) overlay=${1#*=}; shift ;;
    -h|--help) usage; exit 0 ;;
    --) shift; break ;;
    -*) usage >&2; die "unknown option $1" ;;
    *) break ;;
  esac
done
[ $# -eq 2 ] || { usage >&2; exit 2; }
seq=${1%/}
out=$2
case "$tracker" in mcvt|mcvt-cf|cvtracker-csrt|none) ;; *) die "unknown tracker '$tracker' (mcvt, mcvt-cf, cvtracker-csrt or none)" ;; esac
case "$mode" in auto|sync|async) ;; *) die "unknown mode '$mode' (auto, sync or async)" ;; esac
[ "$mode" = auto ] || [ "$tracker" = mcvt ] || die "--mode is for --tracker mcvt (the verifier's branch)"

# ------------------------------------------------------------ the sequence
. "$(dirname "${BASH_SOURCE[0]}")/sequence.sh"
mcvt_sequence "$seq"
frames=("${seq_frames[@]}")
box=("${seq_box[@]}")
init_box=$seq_init_box

# -------------------------------------------------------------- the plugin
. "$(dirname "${BASH_SOURCE[0]}")/find-plugin.sh"
mcvt_find_plugin

# ------------------------------------------------------------ the pipeline
mkdir -p "$out"
results=$out/results.txt
json=$out/results.jsonl
log=$out/gst-launch.log
# The queue puts decoding on a thread of its own: the next frame is decoded
# while the tracker works on this one (a board has more than one core).
pipeline=(multifilesrc "location=$seq_pattern" "index=$seq_start"
  "stop-index=$seq_stop" caps=image/jpeg,framerate=10/1 ! jpegdec ! queue max-size-buffers=4)

round() { printf '%.0f' "$1"; }
# The overlay shows the fused response map too; without one nobody looks.
with_map=$([ -n "$overlay" ] && echo true || echo false)
case "$tracker" in
  mcvt)
    pipeline+=(! mcvtbin "init-box=$init_box" "mode=$mode" "response-map=$with_map") ;;
  mcvt-cf)
    pipeline+=(! mcvttrack "init-box=$init_box" "response-map=$with_map") ;;
  cvtracker-csrt)
    gst-inspect-1.0 cvtracker >/dev/null 2>&1 \
      || die "cvtracker is not installed (Debian: gstreamer1.0-opencv)"
    pipeline+=(! videoconvert ! video/x-raw,format=RGB ! cvtracker algorithm=CSRT draw-rect=false
      "object-initial-x=$(round "${box[0]}")" "object-initial-y=$(round "${box[1]}")"
      "object-initial-width=$(round "${box[2]}")" "object-initial-height=$(round "${box[3]}")") ;;
esac
if [ "$tracker" != none ]; then
  pipeline+=(! mcvtresults "location=$results" "json-location=$json")
fi

wrote=()
if [ -n "$overlay" ]; then
  pipeline+=(! mcvtoverlay show-text=true show-response=true ! videoconvert)
  if gst-inspect-1.0 x264enc >/dev/null 2>&1 && [[ $overlay == *.mp4 ]]; then
    pipeline+=(! x264enc ! mp4mux ! filesink "location=$overlay")
    wrote+=("$overlay (H.264 video of the drawn frames)")
  else
    frames_dir=${overlay%.mp4}
    if [[ $overlay == *.mp4 ]]; then
      echo "track-sequence.sh: x264enc is not installed: writing PNG frames to $frames_dir/ instead of $overlay" >&2
    fi
    mkdir -p "$frames_dir"
    rm -f "$frames_dir"/*.png
    pipeline+=(! pngenc ! multifilesink "location=$frames_dir/%06d.png")
    wrote+=("$frames_dir/000000.png .. (${#frames[@]} PNG frames, boxes drawn)")
  fi
else
  pipeline+=(! fakesink)
fi

if ! gst-launch-1.0 -e "${pipeline[@]}" > "$log" 2>&1; then
  cat "$log" >&2
  die "the pipeline failed (log: $log)"
fi

echo "sequence: $seq (${#frames[@]} frames, ${frames[0]}..${frames[-1]}), tracker: $tracker, init box: $init_box"
if [ "$tracker" != none ]; then
  echo "wrote $results ($(wc -l < "$results") lines, one x,y,w,h per frame)"
  echo "wrote $json (the state of each frame)"
fi
for w in ${wrote[@]+"${wrote[@]}"}; do echo "wrote $w"; done
echo "wrote $log"
