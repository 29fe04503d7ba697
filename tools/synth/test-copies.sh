#!/usr/bin/env bash
# mcvt-occlude-sequence and mcvt-scale-sequence end to end: on a synthetic
# sequence (which frames and truth lines change, and that nothing else
# does), on a real one of ../shared/data read by mcvt-bench, and their
# errors.
# usage: test-copies.sh SYNTH OCCLUDE SCALE BENCH SHARED_DIR WORK_DIR
set -euo pipefail
synth=$1 occlude=$2 scale=$3 bench=$4 shared=$5 work=$6
passed=0 failed=0

check() {  # check DESCRIPTION COMMAND...: one pass or fail line per check
  local what=$1; shift
  if "$@"; then passed=$((passed + 1)); echo "ok: $what"
  else failed=$((failed + 1)); echo "FAILED: $what"; fi
}
fails_naming() {  # fails_naming PATH COMMAND...: non-zero exit, PATH in stderr
  local path=$1; shift
  local err
  if err=$("$@" 2>&1 >/dev/null); then return 1; fi
  [[ $err == *"$path"* ]]
}

rm -rf "$work"
mkdir -p "$work"
"$synth" --frames 40 --size 320x180 "$work/src/seq" > /dev/null
"$occlude" "$work/src/seq" "$work/out" > "$work/log"

# 40 frames: hidden from floor(0.4 x 40) = 16 (0-based) for clamp(6, 8, 30) = 8
# frames, i.e. frames and truth lines 17 to 24.
hidden() { [ "$1" -ge 17 ] && [ "$1" -le 24 ]; }
same_frames=0 changed_frames=0 same_lines=0 nan_lines=0
for i in $(seq 1 40); do
  f=$(printf '%06d.jpg' "$i")
  if cmp -s "$work/src/seq/img/$f" "$work/out/img/$f"; then
    hidden "$i" || same_frames=$((same_frames + 1))
  else
    hidden "$i" && changed_frames=$((changed_frames + 1))
  fi
  src_line=$(sed -n "${i}p" "$work/src/seq/groundtruth_rect.txt")
  out_line=$(sed -n "${i}p" "$work/out/groundtruth_rect.txt")
  if hidden "$i"; then
    [ "$out_line" = "NaN,NaN,NaN,NaN" ] && nan_lines=$((nan_lines + 1))
  else
    [ "$out_line" = "$src_line" ] && same_lines=$((same_lines + 1))
  fi
done
check "the 32 frames outside the stretch are copied byte for byte" test "$same_frames" -eq 32
check "the 8 frames of the stretch are occluded" test "$changed_frames" -eq 8
check "the truth of the stretch is NaN" test "$nan_lines" -eq 8
check "the other truth lines are unchanged" test "$same_lines" -eq 32
check "no other frame is written" test "$(ls "$work/out/img" | wc -l)" -eq 40
check "the log names the stretch" grep -q "frames 17-24 hidden under" "$work/log"

# The occluder is still and hides the target: inside it, frames 17 and 24
# agree up to JPEG's rounding; the source frames, where the target moves
# through it, do not.
raw() {  # raw JPEG OUT: the frame's RGB bytes
  gst-launch-1.0 -q filesrc location="$1" ! jpegdec ! videoconvert \
    ! video/x-raw,format=RGB ! filesink location="$2"
}
region_diff() {  # region_diff A.rgb B.rgb: mean absolute difference inside the occluder
  python3 - "$1" "$2" "$(grep -o 'under [0-9x+]*' "$work/log")" <<'PY'
import re, sys
a, b = open(sys.argv[1], 'rb').read(), open(sys.argv[2], 'rb').read()
w, h, x, y = map(int, re.findall(r'\d+', sys.argv[3]))
total = 0
for row in range(y, y + h):
    start = (row * 320 + x) * 3
    total += sum(abs(p - q) for p, q in zip(a[start:start + w * 3], b[start:start + w * 3]))
print(total / (w * h * 3))
PY
}
for f in 17 24; do
  raw "$work/out/img/0000$f.jpg" "$work/out$f.rgb"
  raw "$work/src/seq/img/0000$f.jpg" "$work/src$f.rgb"
done
check "the occluder is the same on the stretch's first and last frame" \
  python3 -c "import sys; sys.exit(not $(region_diff "$work/out17.rgb" "$work/out24.rgb") < 2)"
check "the source differs there (the target moves under it)" \
  python3 -c "import sys; sys.exit(not $(region_diff "$work/src17.rgb" "$work/src24.rgb") > 4)"

"$occlude" "$work/src/seq" "$work/again" > /dev/null
check "a rerun gives the same files" diff -r "$work/out" "$work/again"

# A data root: sequences one and two levels down, mirrored.
mkdir -p "$work/root/set"
cp -r "$work/src/seq" "$work/root/set/a"
cp -r "$work/src/seq" "$work/root/b"
"$occlude" "$work/root" "$work/root-out" > "$work/root-log"
check "a data root's sequences are all written" \
  test -s "$work/root-out/set/a/groundtruth_rect.txt" -a -s "$work/root-out/b/groundtruth_rect.txt"
check "the count is said" grep -q "^2 sequences written, 0 left out" "$work/root-log"

# A real sequence: mcvt-bench reads the copy and scores the frames outside
# the stretch only (S0601: 82 frames, 33-44 hidden).
real=$shared/data/UAVDT/S0601
"$occlude" "$real" "$work/S0601" > /dev/null
"$bench" -t mcvt-cf --json "$work/S0601.json" "$work/S0601" > /dev/null 2>&1
check "mcvt-bench scores the 70 frames outside the stretch" \
  grep -q '"scored_frames": 70' "$work/S0601.json"
check "the real frames outside the stretch are the originals" \
  cmp -s "$real/img/img000032.jpg" "$work/S0601/img/img000032.jpg"
cp -r "$work/S0601" "$work/S0601-first"
check "a copy made again over itself (attributes.txt there) gives the same files" \
  sh -c '"$1" "$2" "$3" > /dev/null && diff -r "$3" "$4"' _ "$occlude" "$real" "$work/S0601" "$work/S0601-first"

check "a missing folder is an error naming it" \
  fails_naming "$work/nowhere" "$occlude" "$work/nowhere" "$work/x"
check "writing onto SRC is refused" \
  fails_naming "$work/src/seq" "$occlude" "$work/src/seq" "$work/src/seq"
cp -r "$work/src/seq" "$work/bad"
sed -i '5s/.*/12,oops,3,4/' "$work/bad/groundtruth_rect.txt"
check "a bad truth line is an error naming the file and line" \
  fails_naming "$work/bad/groundtruth_rect.txt: line 5" "$occlude" "$work/bad" "$work/x"
head -n 3 "$work/src/seq/groundtruth_rect.txt" > "$work/short.txt"
mkdir -p "$work/few/img"
cp "$work/src/seq/img/000001.jpg" "$work/few/img/"
cp "$work/src/seq/groundtruth_rect.txt" "$work/few/"
check "fewer frames than truth lines is an error naming img/" \
  fails_naming "$work/few/img" "$occlude" "$work/few" "$work/x"

# mcvt-scale-sequence: every frame at 0.4 of its size, every box at 0.4.
"$scale" "$work/src/seq" "$work/small" > "$work/small-log"
size_of() {  # size_of JPEG: WIDTHxHEIGHT from its start-of-frame marker
  python3 - "$1" <<'PY'
import struct, sys
d = open(sys.argv[1], 'rb').read()
i = 2
while d[i + 1] not in (0xC0, 0xC1, 0xC2):
    i += 2 + struct.unpack('>H', d[i + 2:i + 4])[0]
h, w = struct.unpack('>HH', d[i + 5:i + 9])
print(f'{w}x{h}')
PY
}
check "the small copy has every frame" test "$(ls "$work/small/img" | wc -l)" -eq 40
check "its frames are 0.4 of 320x180" test "$(size_of "$work/small/img/000040.jpg")" = "128x72"
check "its boxes are 0.4 of the truth" python3 - "$work/src/seq/groundtruth_rect.txt" \
  "$work/small/groundtruth_rect.txt" <<'PY'
import sys
a = [list(map(float, l.split(','))) for l in open(sys.argv[1])]
b = [list(map(float, l.split(','))) for l in open(sys.argv[2])]
sys.exit(not (len(a) == len(b) == 40
              and all(abs(p * 0.4 - q) < 1e-3 for r, s in zip(a, b) for p, q in zip(r, s))))
PY
"$scale" --factor 0.5 "$work/out" "$work/half" > /dev/null
check "NaN lines stay NaN" test "$(grep -c '^NaN,NaN,NaN,NaN$' "$work/half/groundtruth_rect.txt")" -eq 8
check "--factor 0.5 halves the frames" test "$(size_of "$work/half/img/000001.jpg")" = "160x90"
"$scale" "$real" "$work/S0601-small" > /dev/null
"$bench" -t mcvt-cf --json "$work/S0601-small.json" "$work/S0601-small" > /dev/null 2>&1
check "mcvt-bench scores the small S0601's 82 frames" \
  grep -q '"scored_frames": 82' "$work/S0601-small.json"
check "a small copy made again over itself succeeds" \
  sh -c '"$1" "$2" "$3" > /dev/null' _ "$scale" "$real" "$work/S0601-small"
check "S0601's car is 8 x 9 px there" test "$(head -n 1 "$work/S0601-small/groundtruth_rect.txt")" = "224.800,50.400,8.000,9.200"
check "a factor of 1 or more is refused" fails_naming "'1.5'" "$scale" --factor 1.5 "$work/src/seq" "$work/x"
check "a frame smaller than 16 px is refused, naming it" \
  fails_naming "$work/src/seq/img/000001.jpg" "$scale" --factor 0.05 "$work/src/seq" "$work/x"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
