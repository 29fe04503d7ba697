#!/usr/bin/env bash
# The ground link for real, over 127.0.0.1 (issue 14): pipelines/
# stream-ground.sh sends boat5's first 60 frames (tracked by mcvtbin,
# H.264 and the track as KLV in MPEG-TS) to pipelines/ground-station.sh,
# which puts the track back on the decoded frames and writes its results
# file. The ground's results must be the board's, line for line and byte
# for byte (the KLV carries the box as doubles), and its states,
# confidences and track ids too; over UDP, then over SRT (50 frames sent,
# of which SRT's live mode drops what is still in flight when the board
# closes the connection: its 125 ms of latency and what the ground had not
# read yet, up to 12 frames seen under load; the 20 at the end are the
# slack, the first 30 must be there and equal); then a live source, 45
# frames at 30 fps, where the board's leaky queue may skip frames under
# load: the ground must have every frame the board wrote, equal.
#
#   test-ground-loopback.sh PIPELINES_DIR   (MCVT_SHARED_DIR: the shared folder)
set -euo pipefail
dir=$1
seq=${MCVT_SHARED_DIR:?}/data/UAV123_10fps/boat5
[ -d "$seq" ] || { echo "no $seq"; exit 77; }
tmp=$(mktemp -d)
ground=
cleanup() {
  [ -z "$ground" ] || kill -TERM "$ground" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$tmp"/*.log; do echo "--- $f"; tail -n 20 "$f"; done >&2; exit 1; }

# A port of this run's own, free now (the system's pick), so that runs in
# parallel do not meet.
free_port() {
  /usr/bin/python3 -c 'import socket
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", 0))
print(s.getsockname()[1])'
}

# waits up to $2 seconds for the command $1 to succeed
wait_for() {
  local i
  for ((i = 0; i < $2 * 10; i++)); do eval "$1" && return 0; sleep 0.1; done
  return 1
}

lines() { wc -l < "$1"; }

# run NAME TRANSPORT SENT COMPARED SOURCE-ARGUMENTS...
# SENT frames go; a sequence's the board tracks all, a live source's the
# ones its leaky queue let through (at least a third). COMPARED: how many
# of the board's first lines the ground must have, equal; "all": every
# line the board wrote.
run() {
  local name=$1 transport=$2 sent=$3 compared=$4 board_lines need port
  shift 4
  port=$(free_port)
  "$dir/ground-station.sh" --transport "$transport" --port "$port" --sink none --max-behind 0 \
    --results "$tmp/$name-ground.txt" --json "$tmp/$name-ground.jsonl" > "$tmp/$name-ground.log" 2>&1 &
  ground=$!
  wait_for "grep -q 'Setting pipeline to PLAYING' '$tmp/$name-ground.log'" 30 \
    || fail "$name: the ground station did not start"
  "$dir/stream-ground.sh" "$@" --transport "$transport" \
    --port "$port" --results "$tmp/$name-board.txt" --json "$tmp/$name-board.jsonl" \
    > "$tmp/$name-board.log" 2>&1 || fail "$name: the board's pipeline failed"
  board_lines=$(lines "$tmp/$name-board.txt")
  if [ "$name" = live ]; then
    [ "$board_lines" -le "$sent" ] && [ "$board_lines" -ge $((sent / 3)) ] \
      || fail "$name: the board wrote $board_lines lines of $sent frames"
  else
    [ "$board_lines" -eq "$sent" ] || fail "$name: the board wrote $board_lines lines, not $sent"
  fi
  need=$([ "$compared" = all ] && echo "$board_lines" || echo "$compared")
  # Frames still on their way: the ground has them within seconds (over
  # SRT those in flight at the end may never come).
  wait_for "[ \$(lines '$tmp/$name-ground.txt') -ge $board_lines ]" $([ "$compared" = all ] && echo 60 || echo 5) \
    || [ "$(lines "$tmp/$name-ground.txt")" -ge "$need" ] \
    || fail "$name: the ground has $(lines "$tmp/$name-ground.txt") of the board's $board_lines frames"
  # (over SRT the ground ends by itself, with EOS, when the board hangs up)
  kill -TERM "$ground" 2>/dev/null || true
  wait "$ground" || fail "$name: the ground station did not end cleanly"
  ground=
  received=$(lines "$tmp/$name-ground.txt")
  [ "$received" -ge "$need" ] || fail "$name: the ground has $received of the board's $board_lines frames"
  # (what SRT did deliver of the frames in flight may lack its KLV)
  cmp <(head -n "$need" "$tmp/$name-board.txt") <(head -n "$need" "$tmp/$name-ground.txt") \
    || fail "$name: the ground's boxes are not the board's: $(diff "$tmp/$name-board.txt" "$tmp/$name-ground.txt" | head -n 4)"
  /usr/bin/python3 - "$tmp/$name-board.jsonl" "$tmp/$name-ground.jsonl" "$need" <<'PY' || fail "$name: the states differ"
import json, sys
need = int(sys.argv[3])
board = [json.loads(l) for l in open(sys.argv[1])][:need]
ground = {}
for l in open(sys.argv[2]):
    g = json.loads(l)
    ground.setdefault(g.get("frame"), g)
# frame by frame, by the board's frame numbers (a live board may skip some)
for b in board:
    g = ground.get(b["frame"])
    assert g is not None, (b["frame"], "not on the ground")
    for key in ("frame", "track-id", "state", "confidence", "initialised", "box", "verified", "corrected"):
        assert b.get(key) == g.get(key), (b["frame"], key, b.get(key), g.get(key))
assert board[0]["initialised"] and all(b["state"] for b in board), "the board did not track"
states = sorted(set(b["state"] for b in board))
print(f"{len(board)} frames, states {states}: the ground's equal the board's")
PY
  echo "$name: $sent frames sent, the board wrote $board_lines, the ground has $received; the first $need are the board's"
}

run udp udp 60 all --sequence "$seq" --frames 60 --fps 20
gst-inspect-1.0 srtsink > /dev/null 2>&1 || fail "srtsink is missing (gstreamer1.0-plugins-bad)"
run srt srt 50 30 --sequence "$seq" --frames 50 --fps 20
# A live source (the camera's path: a leaky queue before the tracker), the
# correlation filters alone: the ground has what the board tracked.
run live udp 45 all --source "videotestsrc is-live=true pattern=ball" \
  --caps video/x-raw,width=640,height=360,framerate=30/1 --num-buffers 45 --fps 30 \
  --init-box 290,150,60,60 --tracker mcvt-cf
