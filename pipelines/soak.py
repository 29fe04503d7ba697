#!/usr/bin/env python3
"""Soak: does a long live run leak? A live videotestsrc (a ball) runs
through mcvtbin mode=async with the verifier asked on every frame
(gate-g1=100: the gate fails everywhere, the worst case for the verifier's
branch and its mailbox) into a clock-synced fakesink, for FRAMES frames,
in this process. Every SAMPLE frames it records the process's resident
memory (VmRSS), its threads and its open file descriptors. The run fails
(exit 1) when any of them grows: the last quarter's largest value above
the second quarter's largest (the first quarter is the warm-up: the
networks' buffers, OpenCV's thread pool, GStreamer's) by more than the
tolerance (--rss-mb, default 8 MB; threads and fds: not at all).

A benchmark, not a unit test: it runs for minutes (a 320x240 frame every
5 ms: 100,000 frames take about 8 minutes). The result goes to stdout as a
table of the samples and a verdict; docs/robustness.md has the last long
run.

  pipelines/soak.py [--frames N] [--sample N] [--rss-mb MB] [--width W --height H --fps F]

Run from the source tree it uses the plugin built in build/plugins (or
$MCVT_BUILD_DIR/plugins) and the checkout's assets/ (as the other
pipeline scripts do, find-plugin.sh).
"""
import argparse
import os
import sys

import gi

gi.require_version("Gst", "1.0")
from gi.repository import GLib, Gst  # noqa: E402


def process_sample():
    """(RSS MB, threads, fds) of this process now."""
    rss_kb = 0
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                rss_kb = int(line.split()[1])
    threads = len(os.listdir("/proc/self/task"))
    fds = len(os.listdir("/proc/self/fd"))
    return rss_kb / 1024.0, threads, fds


def use_build_tree():
    """GST_PLUGIN_PATH and MCVT_ASSETS_DIR for the build tree, as
    find-plugin.sh sets them, unless the caller did."""
    here = os.path.dirname(os.path.abspath(__file__))
    build = os.environ.get("MCVT_BUILD_DIR", os.path.join(here, "..", "build"))
    plugins = os.path.join(build, "plugins")
    if os.path.exists(os.path.join(plugins, "libgstmcvt.so")):
        os.environ["GST_PLUGIN_PATH"] = os.path.abspath(plugins) + (
            ":" + os.environ["GST_PLUGIN_PATH"] if os.environ.get("GST_PLUGIN_PATH") else "")
        os.environ.setdefault("MCVT_ASSETS_DIR", os.path.abspath(os.path.join(here, "..", "assets")))


def run(args):
    centre_x, centre_y = args.width // 2, args.height // 2
    side = max(16, min(args.width, args.height) // 5)
    description = (
        f"videotestsrc is-live=true pattern=ball num-buffers={args.frames} ! "
        f"video/x-raw,format=I420,width={args.width},height={args.height},framerate={args.fps}/1 ! "
        f"mcvtbin name=bin mode=async gate-g1=100 "
        f"init-box={centre_x - side // 2},{centre_y - side // 2},{side},{side} ! "
        f"fakesink name=sink sync=true")
    pipeline = Gst.parse_launch(description)
    loop = GLib.MainLoop()
    state = {"frames": 0, "samples": [], "error": None}

    def on_buffer(pad, info):
        state["frames"] += 1
        if state["frames"] % args.sample == 0:
            state["samples"].append((state["frames"],) + process_sample())
        return Gst.PadProbeReturn.OK

    def on_message(bus, message):
        if message.type == Gst.MessageType.EOS:
            loop.quit()
        elif message.type == Gst.MessageType.ERROR:
            error, debug = message.parse_error()
            state["error"] = f"{error.message} ({debug})"
            loop.quit()

    pipeline.get_by_name("sink").get_static_pad("sink").add_probe(Gst.PadProbeType.BUFFER, on_buffer)
    bus = pipeline.get_bus()
    bus.add_signal_watch()
    bus.connect("message", on_message)
    pipeline.set_state(Gst.State.PLAYING)
    loop.run()
    verifications = pipeline.get_by_name("bin").get_property("verifications")
    pipeline.set_state(Gst.State.NULL)
    bus.remove_signal_watch()
    return state, verifications


def verdict(samples, rss_tolerance):
    """The growth found, as lines; empty when nothing grew."""
    n = len(samples)
    if n < 8:
        return [f"only {n} samples: run more frames or sample more often"]
    second = samples[n // 4:n // 2]
    last = samples[3 * n // 4:]
    growth = []
    for index, name, tolerance in ((1, "resident memory (MB)", rss_tolerance), (2, "threads", 0),
                                   (3, "file descriptors", 0)):
        before = max(s[index] for s in second)
        after = max(s[index] for s in last)
        if after > before + tolerance:
            growth.append(f"{name} grew: at most {before:g} in the second quarter, "
                          f"{after:g} in the last (tolerance {tolerance:g})")
    return growth


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=20000)
    parser.add_argument("--sample", type=int, default=500, help="frames between samples")
    parser.add_argument("--rss-mb", type=float, default=8.0)
    parser.add_argument("--width", type=int, default=320)
    parser.add_argument("--height", type=int, default=240)
    parser.add_argument("--fps", type=int, default=200)
    args = parser.parse_args()
    if args.frames < 1 or args.sample < 1:
        parser.error("--frames and --sample must be positive")

    use_build_tree()
    Gst.init(None)
    if not Gst.ElementFactory.find("mcvtbin"):
        sys.exit("soak.py: the mcvt plugin is not found: build it (ninja -C build) or install it")
    state, verifications = run(args)
    if state["error"]:
        sys.exit(f"soak.py: the pipeline failed: {state['error']}")
    print(f"soak: {state['frames']} frames of {args.width}x{args.height} at {args.fps} fps, "
          f"mcvtbin mode=async gate-g1=100: {verifications} verifications")
    print(f"{'frame':>8} {'RSS MB':>8} {'threads':>8} {'fds':>5}")
    for frame, rss, threads, fds in state["samples"]:
        print(f"{frame:>8} {rss:>8.1f} {threads:>8} {fds:>5}")
    if state["frames"] != args.frames:
        sys.exit(f"soak.py: {state['frames']} frames reached the sink, not {args.frames}")
    growth = verdict(state["samples"], args.rss_mb)
    for line in growth:
        print("soak: FAIL:", line)
    if growth:
        sys.exit(1)
    print("soak: no growth of memory, threads or file descriptors")


if __name__ == "__main__":
    main()
