#!/usr/bin/env bash
# Target selection from the ground (issue 14, item 3), over 127.0.0.1:
# stream-ground.sh sends boat5's first 80 frames without a track; once the
# ground has shown frame 15, pipelines/select-target.sh sends the board a
# box (boat5's ground truth on frame 15) naming that frame by its capture
# time. The board must start the track on frame 15 (within a frame), and
# the ground's next frames must carry it, on the boat; then a garbage
# datagram (a warning, nothing else), a cancel (the ground's frames carry
# no track again), and a point on the newest frame (a 64x64 track again).
# The ground's results stay the board's, line for line.
#
#   test-ground-select.sh PIPELINES_DIR   (MCVT_SHARED_DIR: the shared folder)
set -euo pipefail
dir=$1
seq=${MCVT_SHARED_DIR:?}/data/UAV123_10fps/boat5
[ -d "$seq" ] || { echo "no $seq"; exit 77; }
tmp=$(mktemp -d)
ground= board=
cleanup() {
  for p in $ground $board; do kill -TERM "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$tmp"/*.log; do echo "--- $f"; grep -v "^Got message" "$f" | tail -n 20; done >&2; exit 1; }

port=$((20000 + $$ % 20000))
select_port=$((port + 1))
wait_for() {
  local i
  for ((i = 0; i < $2 * 20; i++)); do eval "$1" && return 0; sleep 0.05; done
  return 1
}
lines() { wc -l < "$tmp/ground.jsonl" 2>/dev/null || echo 0; }
# the capture time of the ground's frame $1 (from 0)
capture_time() {
  sed -n "$(($1 + 1))p" "$tmp/ground.jsonl" \
    | /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["capture-time"])'
}

"$dir/ground-station.sh" --port "$port" --sink none --results "$tmp/ground.txt" \
  --json "$tmp/ground.jsonl" > "$tmp/ground.log" 2>&1 &
ground=$!
wait_for "grep -q 'Setting pipeline to PLAYING' '$tmp/ground.log'" 10 || fail "the ground did not start"
"$dir/stream-ground.sh" --sequence "$seq" --frames 80 --fps 20 --init-box none --port "$port" \
  --select-port "$select_port" --messages --results "$tmp/board.txt" --json "$tmp/board.jsonl" \
  > "$tmp/board.log" 2>&1 &
board=$!

wait_for "[ \$(lines) -ge 16 ]" 20 || fail "the ground did not get 16 frames"
selected=$(capture_time 15)
box=$(sed -n 16p "$seq/groundtruth_rect.txt" | tr -d '\r')
"$dir/select-target.sh" --board "127.0.0.1:$select_port" --frame-time "$selected" --box "$box"
wait_for "grep -q 'mcvt-select, action=(string)SELECT' '$tmp/board.log'" 5 || fail "the board did not take the box"
printf 'MCVT1 ZOOM 3\n' > "/dev/udp/127.0.0.1/$select_port"
wait_for "[ \$(lines) -ge 42 ]" 20 || fail "the ground did not get 42 frames"
"$dir/select-target.sh" --board "127.0.0.1:$select_port" --cancel
wait_for "grep -q 'mcvt-select, action=(string)CANCEL' '$tmp/board.log'" 5 || fail "the board did not cancel"
wait_for "[ \$(lines) -ge 58 ]" 20 || fail "the ground did not get 58 frames"
"$dir/select-target.sh" --board "127.0.0.1:$select_port" --point 640,360
wait "$board" || fail "the board's pipeline failed"
board=
wait_for "[ \$(lines) -ge 80 ]" 15 || fail "the ground has $(lines) of 80 frames"
kill -TERM "$ground"
wait "$ground" || fail "the ground station did not end cleanly"
ground=

cmp "$tmp/board.txt" "$tmp/ground.txt" || fail "the ground's boxes are not the board's"
grep -q "Datagram from 127.0.0.1:[0-9]* ignored: unknown command 'ZOOM'" "$tmp/board.log" \
  || fail "no warning for the bad datagram"
/usr/bin/python3 - "$tmp/board.log" "$tmp/ground.jsonl" "$selected" "$box" <<'PY' || fail "the selection went wrong"
import json, re, sys
log, ground, selected = open(sys.argv[1]).read(), [json.loads(l) for l in open(sys.argv[2])], int(sys.argv[3])
gt = [float(v) for v in sys.argv[4].split(",")]
frame = 50_000_000  # ns, at 20 fps

def message(name, action=None):
    for line in log.splitlines():
        if f": {name}," in line and (action is None or f"action=(string){action}" in line):
            return line
    raise AssertionError(f"no {name} {action or ''} message")

def field(line, key):
    return int(re.search(key + r"=\(g?uint(?:64)?\)(\d+)", line).group(1))

def iou(a, b):
    w = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    h = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    inter = max(w, 0) * max(h, 0)
    return inter / (a[2] * a[3] + b[2] * b[3] - inter)

# The board: the track starts on the frame named (frame 15 of the board's
# 20 fps PTS), or within a frame of it.
select, init = message("mcvt-select", "SELECT"), message("mcvt-init")
assert field(select, "requested-time") == selected
assert abs(field(select, "frame-time") - selected) <= 50_000, "not the frame named"
assert abs(field(init, "pts") - 15 * frame) <= frame, f"track started at pts {field(init, 'pts')}"
assert "source=(GstMcvtInitSource)signal" in init
print(f"board: track started on the frame of pts {field(init, 'pts') / 1e9:.2f} s "
      f"(frame 15 is 0.75 s), {field(select, 'replayed')} frames replayed to catch up")

# The ground: no track before; from the first frame after the selection
# arrived every frame carries it, on the boat, until the cancel.
first = next(g["frame"] for g in ground if g.get("track-id") is not None)
assert 15 < first <= 30, f"the track reached the ground on frame {first}"
cancel = message("mcvt-cancel")
cancelled = field(cancel, "pts") // frame
assert first < cancelled <= 60, cancelled
for g in ground[:first]:
    assert g["state"] is None, g
for g in ground[first:cancelled]:
    assert g["track-id"] == 0 and g["state"] not in (None, "lost"), g
assert iou(ground[first]["box"], gt) > 0.5, (ground[first]["box"], gt)
print(f"ground: the track on frames {first}..{cancelled - 1}, IoU "
      f"{iou(ground[first]['box'], gt):.2f} with the ground truth on frame {first}")

# The cancel: no track from its frame; the point: a track again, 64x64.
point = message("mcvt-select", "POINT")
again = field(point, "pts") // frame
for g in ground[cancelled:again]:
    assert g["state"] is None, g
tail = [g for g in ground[again:] if g["state"] is not None]
assert tail and abs(tail[0]["box"][2] - 64) < 8 and abs(tail[0]["box"][3] - 64) < 8, tail[:1]
print(f"ground: no track on frames {cancelled}..{again - 1}, the point's from frame {tail[0]['frame']}")
PY
echo "selection: the board started on the frame named, the ground's frames carried the track, cancel and point too"
