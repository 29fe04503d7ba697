#!/usr/bin/env python3
"""Reads GstMcvtMeta from Python: tracks one sequence with mcvttrack and
prints, for each frame, the box, state and confidence of the meta on it.

    read-meta.py [SEQ_DIR]

SEQ_DIR is a sequence in the OTB layout (img/ with numbered JPEG frames,
groundtruth_rect.txt whose first line is the initial box); the default is
UAV123_10fps/wakeboard7 in the shared data folder ($MCVT_SHARED_DIR/data, or
../shared/data beside the checkout). One line per frame:

    frame=0 box=435,223,46,96 state=tracking confidence=1

the box as x,y,w,h in the frame's pixels, numbers as mcvtresults writes them
(%.10g). Needs the plugin and GstMcvt-1.0.typelib: installed, or from the
build tree (see docs/plugins.md, "Reading the meta from Python").
"""
import os
import re
import sys

import gi

gi.require_version("Gst", "1.0")
gi.require_version("GstMcvt", "1.0")
from gi.repository import Gst, GstMcvt  # noqa: E402

USAGE = "usage: read-meta.py [SEQ_DIR]"


def default_sequence():
    shared = os.environ.get("MCVT_SHARED_DIR") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared")
    return os.path.join(shared, "data", "UAV123_10fps", "wakeboard7")


def frames_pattern(seq):
    """The multifilesrc location and first index of SEQ/img's frames."""
    names = sorted(n for n in os.listdir(os.path.join(seq, "img")) if n.endswith(".jpg"))
    if not names:
        sys.exit(f"{seq}/img: no .jpg frames")
    m = re.fullmatch(r"(.*?)(\d+)\.jpg", names[0])
    if not m:
        sys.exit(f"{seq}/img/{names[0]}: no frame number before .jpg")
    prefix, digits = m.groups()
    return os.path.join(seq, "img", f"{prefix}%0{len(digits)}d.jpg"), int(digits), len(names)


def init_box(seq):
    with open(os.path.join(seq, "groundtruth_rect.txt")) as f:
        values = re.split(r"[,\s]+", f.readline().strip())
    if len(values) != 4:
        sys.exit(f"{seq}/groundtruth_rect.txt:1: expected x,y,w,h")
    return ",".join(values)


def on_buffer(pad, info):
    # The meta belongs to the buffer: read it here, while the buffer lives.
    meta = GstMcvt.buffer_get_meta(info.get_buffer())
    if meta is None:
        print("frame=? no GstMcvtMeta", flush=True)
        return Gst.PadProbeReturn.OK
    b = meta.box
    box = ",".join(format(v, ".10g") for v in (b.x, b.y, b.width, b.height))
    print(f"frame={meta.frame} box={box} state={GstMcvt.State.get_name(meta.state)} "
          f"confidence={meta.confidence:.10g}", flush=True)
    return Gst.PadProbeReturn.OK


def main():
    if len(sys.argv) > 2 or (len(sys.argv) == 2 and sys.argv[1].startswith("-")):
        sys.exit(USAGE)
    seq = sys.argv[1] if len(sys.argv) == 2 else default_sequence()
    if not os.path.isdir(os.path.join(seq, "img")):
        sys.exit(f"{seq}: no img/ folder (expected the OTB layout)")
    location, start, count = frames_pattern(seq)

    Gst.init(None)
    pipeline = Gst.Pipeline.new("read-meta")
    src = Gst.ElementFactory.make("multifilesrc")
    dec = Gst.ElementFactory.make("jpegdec")
    track = Gst.ElementFactory.make("mcvttrack")
    sink = Gst.ElementFactory.make("fakesink")
    if not track:
        sys.exit("no mcvttrack: the mcvt plugin is not found (GST_PLUGIN_PATH?)")
    src.set_property("location", location)
    src.set_property("index", start)
    src.set_property("stop-index", start + count - 1)
    src.set_property("caps", Gst.Caps.from_string("image/jpeg,framerate=10/1"))
    Gst.util_set_object_arg(track, "init-box", init_box(seq))
    for e in (src, dec, track, sink):
        pipeline.add(e)
    src.link(dec)
    dec.link(track)
    track.link(sink)
    sink.get_static_pad("sink").add_probe(Gst.PadProbeType.BUFFER, on_buffer)

    pipeline.set_state(Gst.State.PLAYING)
    msg = pipeline.get_bus().timed_pop_filtered(Gst.CLOCK_TIME_NONE,
                                                Gst.MessageType.EOS | Gst.MessageType.ERROR)
    pipeline.set_state(Gst.State.NULL)
    if msg.type == Gst.MessageType.ERROR:
        err, debug = msg.parse_error()
        sys.exit(f"{msg.src.get_name()}: {err.message} ({debug})")


if __name__ == "__main__":
    main()
