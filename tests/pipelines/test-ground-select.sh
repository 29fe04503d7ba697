#!/usr/bin/env bash
# Target selection from the ground (issue 14, item 3), over 127.0.0.1:
# stream-ground.sh sends boat5 (169 frames at 20 fps) without a track; once
# the ground has shown frame 15, pipelines/select-target.sh sends the board a
# box (boat5's ground truth on frame 15) naming that frame by its capture
# time. The board must start the track on frame 15 (within a frame), and
# the ground's next frames must carry it, on the boat; then a garbage
# datagram (a warning, nothing else), a cancel (the ground's frames carry
# no track again), and a point on the newest frame (a 64x64 track again).
# Each step waits for the one before to show (the board's message, the
# ground's frames), with generous deadlines; once the point's track is on
# the ground the board is stopped (EOS). The ground's results stay the
# board's, line for line.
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

# ports of this run's own, free now (the system's picks)
free_port() {
  /usr/bin/python3 -c 'import socket
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", 0))
print(s.getsockname()[1])'
}
port=$(free_port)
select_port=$(free_port)
while [ "$select_port" = "$port" ]; do select_port=$(free_port); done
wait_for() {
  local i
  for ((i = 0; i < $2 * 20; i++)); do eval "$1" && return 0; sleep 0.05; done
  return 1
}
lines() { wc -l < "$tmp/ground.jsonl" 2>/dev/null || echo 0; }
# the ground's frames with a track (a line being written is not counted)
tracked() {
  /usr/bin/python3 - "$tmp/ground.jsonl" <<'PY'
import json, sys
n = 0
try:
    for line in open(sys.argv[1]):
        try:
            n += json.loads(line).get("state") is not None
        except ValueError:
            pass
except OSError:
    pass
print(n)
PY
}
board_running() { kill -0 "$board" 2>/dev/null || fail "the board ended before $1"; }
# the capture time of the ground's frame $1 (from 0)
capture_time() {
  sed -n "$(($1 + 1))p" "$tmp/ground.jsonl" \
    | /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["capture-time"])'
}

"$dir/ground-station.sh" --port "$port" --sink none --max-behind 0 --results "$tmp/ground.txt" \
  --json "$tmp/ground.jsonl" > "$tmp/ground.log" 2>&1 &
ground=$!
wait_for "grep -q 'Setting pipeline to PLAYING' '$tmp/ground.log'" 30 || fail "the ground did not start"
"$dir/stream-ground.sh" --sequence "$seq" --fps 20 --init-box none --port "$port" \
  --select-port "$select_port" --messages --results "$tmp/board.txt" --json "$tmp/board.jsonl" \
  > "$tmp/board.log" 2>&1 &
board=$!

wait_for "[ \$(lines) -ge 16 ]" 60 || fail "the ground did not get 16 frames"
selected=$(capture_time 15)
box=$(sed -n 16p "$seq/groundtruth_rect.txt" | tr -d '\r')
board_running "the selection"
"$dir/select-target.sh" --board "127.0.0.1:$select_port" --frame-time "$selected" --box "$box"
wait_for "grep -q 'mcvt-select, action=(string)SELECT' '$tmp/board.log'" 30 || fail "the board did not take the box"
printf 'MCVT1 ZOOM 3\n' > "/dev/udp/127.0.0.1/$select_port"
wait_for "[ \$(tracked) -ge 5 ]" 60 || fail "the ground did not get 5 frames with the track"
board_running "the cancel"
"$dir/select-target.sh" --board "127.0.0.1:$select_port" --cancel
wait_for "grep -q 'mcvt-select, action=(string)CANCEL' '$tmp/board.log'" 30 || fail "the board did not cancel"
n=$(lines)
wait_for "[ \$(lines) -ge $((n + 5)) ]" 60 || fail "the ground got no frames after the cancel"
board_running "the point"
"$dir/select-target.sh" --board "127.0.0.1:$select_port" --point 640,360
wait_for "grep -q 'mcvt-select, action=(string)POINT' '$tmp/board.log'" 30 || fail "the board did not take the point"
n=$(tracked)
wait_for "[ \$(tracked) -gt $n ]" 60 || fail "the point's track did not reach the ground"
# enough: the board ends its stream (SIGINT: gst-launch -e sends EOS), the
# ground gets all it sent
kill -INT "$board" 2>/dev/null || true
wait "$board" || fail "the board's pipeline failed"
board=
sent=$(wc -l < "$tmp/board.txt")
wait_for "[ \$(lines) -ge $sent ]" 60 || fail "the ground has $(lines) of $sent frames"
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
assert first > 15, f"the track reached the ground on frame {first}"
cancel = message("mcvt-cancel")
cancelled = field(cancel, "pts") // frame
assert first < cancelled, (first, cancelled)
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
