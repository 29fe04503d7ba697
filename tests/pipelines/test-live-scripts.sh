#!/usr/bin/env bash
# pipelines/track-video.sh and pipelines/track-camera.sh for real:
# - a video file (car14's first 60 frames as Motion-JPEG AVI) through
#   filesrc ! decodebin gives, line for line, the boxes of
#   track-sequence.sh on the same frames, and writes the overlay video;
# - a live source (videotestsrc is-live=true, the camera script's --source)
#   gives one box per frame, following the ball;
# - an MJPEG camera (a live source encoding JPEG) is decoded and tracked;
# - no camera device, a bad box, a missing converter, is a clear error.
#
#   test-live-scripts.sh PIPELINES_DIR   (MCVT_SHARED_DIR: the shared folder)
set -euo pipefail
dir=$1
seq=${MCVT_SHARED_DIR:?}/data/UAV123_10fps/car14
[ -d "$seq" ] || { echo "no $seq"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

gst-launch-1.0 -q multifilesrc "location=$seq/img/%06d.jpg" index=1 stop-index=60 \
  caps=image/jpeg,framerate=10/1 ! jpegparse ! avimux ! filesink "location=$tmp/car14.avi"
box=$(head -n 1 "$seq/groundtruth_rect.txt" | tr -d '\r')
"$dir/track-video.sh" --init-box "$box" --sink "$tmp/overlay.avi" "$tmp/car14.avi" "$tmp/video" > /dev/null
"$dir/track-sequence.sh" "$seq" "$tmp/sequence" > /dev/null
cmp <(head -n 60 "$tmp/sequence/results.txt") "$tmp/video/results.txt" \
  || fail "the video's boxes differ from the sequence's"
[ -s "$tmp/overlay.avi" ] || fail "no overlay video written"
echo "video: 60 boxes, those of the same frames as a sequence; overlay video written"

"$dir/track-camera.sh" --source "videotestsrc is-live=true pattern=ball" \
  --caps video/x-raw,width=640,height=360,framerate=30/1 --init-box 290,150,60,60 \
  --num-buffers 60 --sink fakesink --results "$tmp/camera.txt" > /dev/null
[ "$(wc -l < "$tmp/camera.txt")" -eq 60 ] || fail "camera: $(wc -l < "$tmp/camera.txt") lines, not 60"
python3 - "$tmp/camera.txt" <<'PY'
import sys
boxes = [[float(v) for v in line.split(",")] for line in open(sys.argv[1])]
moved = max(abs(b[0] - boxes[0][0]) + abs(b[1] - boxes[0][1]) for b in boxes)
assert moved > 50, f"the box moved only {moved:.0f} px while the ball circles"
assert all(-30 < b[0] < 640 and -30 < b[1] < 360 for b in boxes), "a box left the frame"
print(f"camera: 60 boxes, the box moved up to {moved:.0f} px with the ball")
PY

# An MJPEG camera (issue 12: --caps image/jpeg could not link, and
# --num-buffers went to the chain's last element): a live source encoding
# JPEG stands in for it; the script decodes (jpegdec here, no hardware
# decoder) and puts num-buffers on the source.
"$dir/track-camera.sh" --source "videotestsrc is-live=true pattern=ball ! video/x-raw,width=640,height=360,framerate=30/1 ! jpegenc" \
  --caps image/jpeg --init-box 290,150,60,60 --num-buffers 30 --sink fakesink \
  --results "$tmp/mjpeg.txt" > "$tmp/mjpeg.out"
[ "$(wc -l < "$tmp/mjpeg.txt")" -eq 30 ] || fail "MJPEG camera: $(wc -l < "$tmp/mjpeg.txt") lines, not 30"
grep -q "videotestsrc num-buffers=30 is-live=true" "$tmp/mjpeg.out" \
  || fail "num-buffers is not on the source: $(grep gst-launch "$tmp/mjpeg.out")"
grep -q "image/jpeg ! jpegdec !" "$tmp/mjpeg.out" || fail "no decoder after image/jpeg: $(grep gst-launch "$tmp/mjpeg.out")"
if "$dir/track-camera.sh" --source "videotestsrc is-live=true" --decoder jpegdec --init-box 1,2,3,4 \
  2> "$tmp/err"; then fail "--decoder accepted without image/jpeg caps"; fi
grep -q "image/jpeg" "$tmp/err" || fail "the --decoder error does not say why: $(cat "$tmp/err")"
if "$dir/track-camera.sh" --source "videotestsrc is-live=true" --convert nvvidconv-nowhere --init-box 1,2,3,4 \
  2> "$tmp/err"; then fail "a missing converter accepted"; fi
grep -q "nvvidconv-nowhere" "$tmp/err" || fail "the --convert error does not name it: $(cat "$tmp/err")"

if [ ! -e /dev/video0 ]; then
  if "$dir/track-camera.sh" --init-box 1,2,3,4 2> "$tmp/err"; then fail "no camera accepted"; fi
  grep -q /dev/video0 "$tmp/err" || fail "the error does not name /dev/video0: $(cat "$tmp/err")"
fi
if "$dir/track-video.sh" --init-box 1,2,three,4 "$tmp/car14.avi" "$tmp/bad" 2> "$tmp/err"; then
  fail "a bad box accepted"
fi
grep -q "1,2,three,4" "$tmp/err" || fail "the error does not name the box"
echo ok
