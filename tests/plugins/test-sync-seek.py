#!/usr/bin/env python3
"""mcvtbin mode=sync before elements that hold frames, on a file read
through decodebin (pull mode), with a flushing seek (issue 12, item 1).

OTB100 Crossing (120 frames, its gate doubts frame 30) is first recorded to
H.264 in MP4; then the file runs through
  filesrc ! decodebin ! videoconvert ! mcvtbin mode=sync init-box=... !
  mcvtresults ! queue2 ! x264enc ! mp4mux ! filesink
once straight through, and once with a flushing seek to 1.0 s on the 40th
frame. Both must reach EOS within the timeout with no error (a verifier
branch stuck in preroll ends in "No verdict on frame N"), the straight run
with a line per frame, the seek run with 40 + 90 lines (frames 1-40, then
30-120), its first 40 lines those of the straight run and the line after
the seek the init box again (a flush drops the track; init-box starts it
again, docs/plugins.md).

  test-sync-seek.py   (MCVT_SHARED_DIR: the shared folder)
"""
import os
import shutil
import sys
import tempfile

import gi

gi.require_version("Gst", "1.0")
from gi.repository import GLib, Gst  # noqa: E402

INIT_BOX = "205,151,17,50"
FRAMES = 120
SEEK_AT, SEEK_TO_S = 40, 1.0  # the 40th frame; 1.0 s is frame 31 at 30 fps


def fail(what):
    print("FAIL:", what, file=sys.stderr)
    sys.exit(1)


def run(description, seek=False, timeout_s=120):
    """Runs @description to EOS; a flushing seek on the SEEK_AT-th buffer
    through the element named res when @seek. Returns the buffers seen."""
    pipeline = Gst.parse_launch(description)
    loop = GLib.MainLoop()
    seen = {"buffers": 0, "error": None, "eos": False}

    def do_seek():
        if not pipeline.seek_simple(Gst.Format.TIME, Gst.SeekFlags.FLUSH | Gst.SeekFlags.ACCURATE,
                                    int(SEEK_TO_S * Gst.SECOND)):
            seen["error"] = "the seek was refused"
            loop.quit()
        return False

    def on_buffer(pad, info):
        # Between the SEEK_AT-th buffer and the seek's flush, the frames
        # already on their way (a decoder with frame threads has several)
        # are not counted: the main loop issues the seek a moment later.
        if info.type & Gst.PadProbeType.EVENT_FLUSH:
            if info.get_event().type == Gst.EventType.FLUSH_STOP:
                seen["seeking"] = False
            return Gst.PadProbeReturn.OK
        if seen.get("seeking"):
            return Gst.PadProbeReturn.DROP
        seen["buffers"] += 1
        if seek and seen["buffers"] == SEEK_AT:
            seen["seeking"] = True
            GLib.idle_add(do_seek)
        return Gst.PadProbeReturn.OK

    def on_message(bus, message):
        if message.type == Gst.MessageType.EOS:
            seen["eos"] = True
            loop.quit()
        elif message.type == Gst.MessageType.ERROR:
            error, debug = message.parse_error()
            seen["error"] = f"{error.message} ({debug})"
            loop.quit()

    res = pipeline.get_by_name("res")
    if res:
        res.get_static_pad("sink").add_probe(
            Gst.PadProbeType.BUFFER | Gst.PadProbeType.EVENT_FLUSH, on_buffer)
    bus = pipeline.get_bus()
    bus.add_signal_watch()
    bus.connect("message", on_message)
    GLib.timeout_add_seconds(timeout_s, loop.quit)
    pipeline.set_state(Gst.State.PLAYING)
    loop.run()
    pipeline.set_state(Gst.State.NULL)
    bus.remove_signal_watch()
    if seen["error"]:
        fail(f"{description}: {seen['error']}")
    if not seen["eos"]:
        fail(f"{description}: no EOS within {timeout_s} s")
    return seen["buffers"]


def lines(path):
    with open(path) as f:
        return f.read().splitlines()


def main():
    Gst.init(None)
    for factory in ("x264enc", "mp4mux", "queue2", "decodebin"):
        if not Gst.ElementFactory.find(factory):
            fail(f"{factory} is missing (setup.sh installs gstreamer1.0-plugins-ugly and -good)")
    seq = os.path.join(os.environ["MCVT_SHARED_DIR"], "data", "OTB100", "Crossing", "img")
    tmp = tempfile.mkdtemp(prefix="mcvt-sync-seek-")
    video = os.path.join(tmp, "crossing.mp4")
    run(f"multifilesrc location={seq}/%04d.jpg index=1 stop-index={FRAMES} "
        f"caps=image/jpeg,framerate=30/1 ! jpegdec ! videoconvert ! x264enc ! mp4mux ! "
        f"filesink location={video}")

    tracked = ("filesrc location={video} ! decodebin ! videoconvert ! mcvtbin mode=sync "
               f"init-box={INIT_BOX} ! mcvtresults name=res location={{out}} ! queue2 ! "
               "x264enc ! mp4mux ! filesink location={out}.mp4")
    straight = os.path.join(tmp, "straight.txt")
    run(tracked.format(video=video, out=straight))
    got = lines(straight)
    if len(got) != FRAMES:
        fail(f"straight run: {len(got)} result lines for {FRAMES} frames")
    if got[0] != INIT_BOX:
        fail(f"straight run: first line {got[0]}, not the init box")

    seeked = os.path.join(tmp, "seek.txt")
    run(tracked.format(video=video, out=seeked), seek=True)
    after = lines(seeked)
    expected = SEEK_AT + FRAMES - round(SEEK_TO_S * 30)
    if len(after) != expected:
        fail(f"seek run: {len(after)} result lines, expected {SEEK_AT} before the seek and "
             f"{expected - SEEK_AT} after")
    if after[:SEEK_AT] != got[:SEEK_AT]:
        fail("seek run: the frames before the seek differ from the straight run's")
    if after[SEEK_AT] != INIT_BOX:
        fail(f"seek run: the frame after the seek is {after[SEEK_AT]}, not the init box again")
    print(f"sync mode into queue2 ! x264enc ! mp4mux, filesrc ! decodebin: {FRAMES} frames; "
          f"with a seek on frame {SEEK_AT} to {SEEK_TO_S} s: {len(after)} frames, EOS, no error")
    shutil.rmtree(tmp)  # kept when a check fails


if __name__ == "__main__":
    main()
