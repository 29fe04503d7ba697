#!/usr/bin/env python3
"""Does mcvtoverlay's text survive H.264? boat5's first 40 frames (1280x720,
played at 30 fps) are tracked by mcvttrack and drawn by mcvtoverlay
show-text=true, then encoded by x264enc (tune=zerolatency) at each bitrate
and decoded again (openh264dec). On frames 6-40, the pixels the text wrote
(white glyphs, their black plate) are compared with the decoded frame: the
share of glyph pixels still brighter than mid-grey, of plate pixels still
darker, and the mean contrast between the two. A measurement, not a test.

  pipelines/bench-overlay-text.py [SHARED_DIR]     (in `meson devenv -C build`)

Needs python3-gi (setup.sh installs it) and python3-numpy (apt-get install
python3-numpy).
"""
import os
import sys

import gi
import numpy as np

gi.require_version("Gst", "1.0")
from gi.repository import Gst  # noqa: E402

BITRATES_KBPS = (4000, 1000)
TEXT_SIZES = (1, 0)  # 1: the old size, 7-pixel glyphs; 0: from the frame (3 at 720p)


def luma_sink(pipeline, name, frames):
    def on_sample(sink):
        sample = sink.emit("pull-sample")
        s = sample.get_caps().get_structure(0)
        w, h = s.get_value("width"), s.get_value("height")
        buf = sample.get_buffer()
        ok, info = buf.map(Gst.MapFlags.READ)
        frames.append(np.frombuffer(info.data, np.uint8)[:w * h].reshape(h, w).astype(int))
        buf.unmap(info)
        return Gst.FlowReturn.OK

    sink = pipeline.get_by_name(name)
    sink.set_property("emit-signals", True)
    sink.connect("new-sample", on_sample)


def run(seq, init, text_size, bitrate):
    desc = (f"multifilesrc location={seq}/img/%06d.jpg index=1 stop-index=40 "
            f"caps=image/jpeg,framerate=30/1 ! jpegdec ! videoconvert ! video/x-raw,format=I420 ! "
            f"mcvttrack init-box={init} ! tee name=a ! queue ! appsink name=pre sync=false "
            f"a. ! queue ! mcvtoverlay show-text=true text-size={text_size} ! tee name=b ! queue ! "
            f"appsink name=post sync=false b. ! queue ! x264enc bitrate={bitrate} tune=zerolatency ! "
            f"h264parse ! openh264dec ! videoconvert ! video/x-raw,format=I420 ! appsink name=dec sync=false")
    pipeline = Gst.parse_launch(desc)
    frames = {"pre": [], "post": [], "dec": []}
    for name, store in frames.items():
        luma_sink(pipeline, name, store)
    pipeline.set_state(Gst.State.PLAYING)
    message = pipeline.get_bus().timed_pop_filtered(Gst.CLOCK_TIME_NONE,
                                                    Gst.MessageType.EOS | Gst.MessageType.ERROR)
    pipeline.set_state(Gst.State.NULL)
    if message.type == Gst.MessageType.ERROR:
        sys.exit(f"bench-overlay-text.py: {message.parse_error()[0].message}")
    glyph_ok = glyph_n = plate_ok = plate_n = 0
    contrast = []
    for pre, post, dec in list(zip(frames["pre"], frames["post"], frames["dec"]))[5:]:
        written = np.abs(post - pre) > 8
        glyph, plate = written & (post > 235), written & (post < 20)
        glyph_ok += np.sum(dec[glyph] > 128)
        glyph_n += np.sum(glyph)
        plate_ok += np.sum(dec[plate] < 128)
        plate_n += np.sum(plate)
        contrast.append(dec[glyph].mean() - dec[plate].mean())
    return glyph_ok / glyph_n, plate_ok / plate_n, float(np.mean(contrast))


def main():
    shared = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "shared")
    seq = os.path.join(shared, "data", "UAV123_10fps", "boat5")
    with open(os.path.join(seq, "groundtruth_rect.txt")) as f:
        init = f.readline().strip()
    Gst.init(None)
    print(f"{'text-size':>10} {'kb/s':>6} {'glyph bright':>13} {'plate dark':>11} {'contrast':>9}")
    for text_size in TEXT_SIZES:
        for bitrate in BITRATES_KBPS:
            glyph, plate, contrast = run(seq, init, text_size, bitrate)
            print(f"{text_size or 'auto':>10} {bitrate:>6} {100 * glyph:>12.1f}% {100 * plate:>10.1f}% "
                  f"{contrast:>9.0f}")


if __name__ == "__main__":
    main()
