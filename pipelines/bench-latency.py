#!/usr/bin/env python3
"""Glass-to-glass latency of the track over a loopback link (issue 14,
item 4). The board is pipelines/stream-ground.sh on a live source
(videotestsrc is-live=true pattern=ball, 1280x720 at 30 fps, the track
started on the ball), H.264 and the KLV in MPEG-TS over UDP to 127.0.0.1;
the ground is pipelines/ground-station.sh's own pipeline (its --print),
run here with two probes on its mcvtklvdec:

- KLV: when each frame's KLV buffer reaches mcvtklvdec, minus the capture
  time it carries (ST 0601 tag 2: the pipeline clock's time of the frame,
  on the wall clock): the track's metadata on the ground;
- frame: when the decoded frame leaves mcvtklvdec with its track on it
  (what mcvtoverlay draws next), minus the same capture time.

Both processes read the same wall clock (one machine). Runs the board with
the verifier (mcvtbin, async on a live source), without it (mcvttrack),
and with the verifier and mcvtselect (target selection: a copy of every
frame kept), FRAMES frames each, the first WARMUP left out, and prints
p50 / p99 / max in milliseconds as a markdown table, with the load average
of the machine (the tools share its cores with whatever else runs). A
measurement, not a test.

  pipelines/bench-latency.py [--frames N] [--warmup N] [--port P]   (in `meson devenv -C build -w .`)

Needs python3-gi (setup.sh installs it).
"""
import argparse
import os
import subprocess
import sys
import time

import gi

gi.require_version("Gst", "1.0")
from gi.repository import GLib, Gst  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = "videotestsrc is-live=true pattern=ball"
CAPS = "video/x-raw,width=1280,height=720,framerate=30/1"
INIT_BOX = "600,320,80,80"
# (label, stream-ground.sh's arguments)
BOARDS = (("mcvtbin, with the verifier", ["--tracker", "mcvt"]),
          ("mcvttrack, without it", ["--tracker", "mcvt-cf"]),
          ("mcvtbin and mcvtselect (its 30 frames kept)", ["--tracker", "mcvt", "--select-port", "0"]))


def klv_capture_us(data):
    """The ST 0601 precision time stamp (tag 2) of mcvtklvenc's first
    packet: 16-byte key, BER length, then the tag 2 item first."""
    i = 16
    i += 1 + (data[i] & 0x7f if data[i] & 0x80 else 0)
    if data[i] != 2 or data[i + 1] != 8:
        return None
    return int.from_bytes(data[i + 2:i + 10], "big")


def now_us():
    return time.time_ns() // 1000


def ground_pipeline(port):
    desc = subprocess.run([os.path.join(HERE, "ground-station.sh"), "--print", "--sink", "none",
                           "--port", str(port)], check=True, capture_output=True, text=True).stdout
    return Gst.parse_launch(desc.strip())


def add_probes(pipeline, klv, frames):
    dec = pipeline.get_by_name("k")
    unix = Gst.Caps.from_string("timestamp/x-unix")

    def on_klv(pad, info):
        buf = info.get_buffer()
        ok, m = buf.map(Gst.MapFlags.READ)
        if ok:
            t = klv_capture_us(bytes(m.data))
            buf.unmap(m)
            if t:
                klv.append(now_us() - t)
        return Gst.PadProbeReturn.OK

    def on_frame(pad, info):
        meta = info.get_buffer().get_reference_timestamp_meta(unix)
        if meta:
            frames.append(now_us() - meta.timestamp // 1000)
        return Gst.PadProbeReturn.OK

    dec.get_static_pad("klv").add_probe(Gst.PadProbeType.BUFFER, on_klv)
    dec.get_static_pad("src").add_probe(Gst.PadProbeType.BUFFER, on_frame)


def run(board_args, frames, port):
    """One board run; the latencies (us) of the KLV and of the frames."""
    klv, shown = [], []
    ground = ground_pipeline(port)
    add_probes(ground, klv, shown)
    ground.set_state(Gst.State.PLAYING)
    ground.get_state(5 * Gst.SECOND)
    board = subprocess.Popen(
        [os.path.join(HERE, "stream-ground.sh"), "--source", SOURCE, "--caps", CAPS,
         "--num-buffers", str(frames), "--fps", "30", "--init-box", INIT_BOX,
         "--port", str(port)] + board_args,
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    loop = GLib.MainLoop()

    def check():
        if board.poll() is None:
            return True
        GLib.timeout_add(1000, loop.quit)  # what is still on the way
        return False

    GLib.timeout_add(100, check)
    loop.run()
    ground.set_state(Gst.State.NULL)
    if board.returncode != 0:
        sys.exit(f"bench-latency.py: the board failed: {board.stderr.read()}")
    return klv, shown


def percentile(values, p):
    s = sorted(values)
    return s[min(len(s) - 1, max(0, round(p / 100 * len(s) + 0.5) - 1))]


def row(label, what, values, frames):
    ms = [v / 1000 for v in values]
    return (f"| {label} | {what} | {len(values)} of {frames} | {percentile(ms, 50):.1f} | "
            f"{percentile(ms, 99):.1f} | {max(ms):.1f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=330)
    ap.add_argument("--warmup", type=int, default=30)
    ap.add_argument("--port", type=int, default=5700)
    args = ap.parse_args()
    Gst.init(None)
    lines = ["| board | latency of | frames | p50 ms | p99 ms | max ms | load average |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for label, board_args in BOARDS:
        klv, shown = run(board_args, args.frames, args.port)
        # the machine's other work, which the two pipelines share its cores with
        load = f"{os.getloadavg()[0]:.1f}"
        measured = args.frames - args.warmup
        lines.append(row(label, "the KLV, arriving", klv[args.warmup:], measured) + f" {load} |")
        lines.append(row(label, "the frame with its track", shown[args.warmup:], measured)
                     + f" {load} |")
    print(f"{os.cpu_count()} cores")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
