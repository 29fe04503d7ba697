#!/usr/bin/env python3
"""The pipeline throughput benchmark.

Every 1280x720 sequence under DATA (default ../shared/data) goes through
pipelines/track-sequence.sh with each tracker: mcvt (jpegdec ! mcvtbin
mode=sync, the whole MCVT with its verifier branch, the library's boxes),
mcvt-cf (jpegdec ! mcvttrack, the correlation filters), cvtracker-csrt
(gst-plugins-bad's cvtracker algorithm=CSRT) and none (decoding only).
Prints the wall time of each and the ratios the project's bars are written
in: mcvt's frames per second against CSRT's, and mcvt's time against
decoding alone. The four run one after the other on each
sequence, so a slow spell of the machine hits all four alike; still, run it
on a quiet machine.

usage: bench-pipelines.py [DATA]
"""

import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TRACKERS = ["mcvt", "mcvt-cf", "cvtracker-csrt", "none"]


def jpeg_size(path):
    """(width, height) from the JPEG's SOF marker."""
    data = open(path, "rb").read()
    i = 2
    while i + 9 < len(data):
        if data[i] != 0xFF:
            i += 1
            continue
        marker, length = data[i + 1], int.from_bytes(data[i + 2:i + 4], "big")
        if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
            return int.from_bytes(data[i + 7:i + 9], "big"), int.from_bytes(data[i + 5:i + 7], "big")
        i += 2 + length
    return None


def sequences(data):
    for root, dirs, files in sorted(os.walk(data)):
        dirs.sort()
        if os.path.basename(root) != "img":
            continue
        frames = sorted(f for f in files if f.endswith(".jpg"))
        if frames and jpeg_size(os.path.join(root, frames[0])) == (1280, 720):
            yield os.path.dirname(root), len(frames)


def main():
    if len(sys.argv) > 2 or (len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help")):
        print(__doc__.strip())
        sys.exit(0 if len(sys.argv) == 2 else 2)
    data = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "shared", "data")
    if not os.path.isdir(data):
        sys.exit(f"bench-pipelines.py: no {data}")
    total = {t: 0.0 for t in TRACKERS}
    frames = 0
    print(f"{'sequence':14s} {'frames':>7s}" + "".join(f" {t + ' s':>16s}" for t in TRACKERS))
    with tempfile.TemporaryDirectory() as out:
        for seq, n in sequences(data):
            frames += n
            row = f"{os.path.basename(seq):14s} {n:7d}"
            for t in TRACKERS:
                t0 = time.monotonic()
                mode = ["--mode", "sync"] if t == "mcvt" else []
                subprocess.run([os.path.join(HERE, "track-sequence.sh"), "--tracker", t] + mode
                               + [seq, os.path.join(out, t)], check=True, stdout=subprocess.DEVNULL)
                s = time.monotonic() - t0
                total[t] += s
                row += f" {s:16.2f}"
            print(row, flush=True)
    if not frames:
        sys.exit(f"bench-pipelines.py: no 1280x720 sequence under {data}")
    print(f"{'all':14s} {frames:7d}" + "".join(f" {total[t]:16.2f}" for t in TRACKERS))
    for t in TRACKERS:
        print(f"{t:16s} {frames / total[t]:6.1f} fps (JPEG decoding and pipeline start-up included)")
    print(f"mcvt / cvtracker-csrt fps: {total['cvtracker-csrt'] / total['mcvt']:.2f} (bar: at least 2)")
    print(f"mcvt / none time:          {total['mcvt'] / total['none']:.2f} (bar: at most 2)")
    print(f"mcvt-cf / cvtracker-csrt fps: {total['cvtracker-csrt'] / total['mcvt-cf']:.2f}, "
          f"mcvt-cf / none time: {total['mcvt-cf'] / total['none']:.2f}")


if __name__ == "__main__":
    main()
