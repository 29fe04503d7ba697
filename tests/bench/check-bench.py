#!/usr/bin/env python3
"""Runs mcvt-bench on real sequences and checks what it wrote.

usage: check-bench.py MODE MCVT_BENCH SHARED_DIR

MODE is one of:
  run             mcvt-cf and kcf on wakeboard7 and Deer with --json, --results
                  and --plots; checks the result files, the JSON schema, the
                  scores (recomputed here from the result files) and the PNGs
  memory          mcvt-cf alone on wakeboard7 (1280x720): peak_rss_mb is in the
                  JSON (printed, not judged), mcvt-bench-opencv.so was not
                  loaded, and mcvt-bench itself links no OpenCV library
  no-module       MCVT_BENCH_MODULE pointing nowhere: kcf and --plots fail
                  naming the path, before tracking; mcvt-cf alone still runs
  reference       reference=<anchors> on wakeboard7 (and Deer, which has no
                  stored result and must be skipped)
  reference-all   reference=<anchors> on all 123 UAV123@10fps sequences, made
                  from annotations/ with empty placeholder frames (stored
                  results need no pixels): the scores must be the published
                  0.640 / 0.478 (frame-weighted) and 0.598 / 0.443 (mean)
  not-a-sequence  folders without img/ or without groundtruth_rect.txt
  short-gt        a ground truth with fewer lines than frames
  bad-line        a ground truth line that is not four numbers
  bad-frame       frames that are not JPEG images, a truncated JPEG, and a PNG
                  frame file; a JPEG with a harmless warning must run, noted
  peers           mcvt with --param beside nanotrack (the network alone) on
                  Gull2: network runs, confidence measures, --param errors
  bad-tree        frames that do not belong (an unnumbered name among numbered
                  ones, a frame of another size): refused naming the file when
                  the sequence is given, skipped and reported when it is one of
                  the folders of a tree, whose good sequences still run
  decodings       tools/protocol/decodings.py on mcvt-cf's bgr and i420 runs of
                  wakeboard7 and Deer: the AUCs, ranges and forks of the
                  JSONs, an SVG with a row per sequence
  start           --start 0.5 on wakeboard7 and Deer: each runs and is scored
                  from the first frame at its half with a true box; bad
                  fractions, stored results and a segment without a box to
                  start from are refused
  lodo            tools/protocol/lodo.py with mcvt-cf on wakeboard7 and Deer
                  (two datasets): its scores are the runs' JSON, each fold
                  chooses on the other dataset, a tie keeps the default,
                  --starts adds runs from the half, --cpu-paths turns
                  OpenCV's AVX-512 off (or is refused)
  pixels          --pixels bgr and i420 on wakeboard7: both run, the boxes
                  differ a little; i420 with csrt and an unknown value are
                  usage errors; --idct slow on i420 runs and differs a little,
                  an unknown --idct is a usage error
The error modes expect a non-zero exit that is not a signal, and a message
naming the offending path. No timing or memory is checked anywhere.
"""

import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zlib

TRACKERS = ["mcvt-cf", "kcf"]
SEQUENCES = {"wakeboard7": "UAV123_10fps/wakeboard7", "Deer": "OTB100/Deer"}

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)
    return ok


def read_boxes(path):
    boxes = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                boxes.append([float(v) for v in re.split(r"[,\s]+", line)])
    return boxes


def run(bench, args):
    proc = subprocess.run([bench] + args, capture_output=True, text=True)
    sys.stderr.write(proc.stderr)
    return proc


# ----------------------------------------------------------------- scoring
# Written from the OTB protocol independently of score.c, so that a mistake
# in one shows up as a disagreement.

def scored(t):
    return all(math.isfinite(v) for v in t) and t[2] > 0 and t[3] > 0


def centre_error(a, b):
    if not all(math.isfinite(v) for v in a + b):
        return math.inf
    return math.hypot((a[0] + a[2] / 2) - (b[0] + b[2] / 2),
                      (a[1] + a[3] / 2) - (b[1] + b[3] / 2))


def iou(a, b):
    if not all(math.isfinite(v) for v in a + b) or min(a[2], a[3], b[2], b[3]) <= 0:
        return 0.0
    iw = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    ih = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    if iw <= 0 or ih <= 0:
        return 0.0
    inter = iw * ih
    return inter / (a[2] * a[3] + b[2] * b[3] - inter)


def counts(results, truth):
    """(scored frames, frames within 20 px, sum over thresholds of successes)"""
    n = hits20 = succ = 0
    for r, t in zip(results, truth):
        if not scored(t):
            continue
        n += 1
        hits20 += centre_error(r, t) <= 20
        o = iou(r, t)
        succ += sum(o > i / 20 for i in range(21))
    return n, hits20, succ


def near(a, b, tol=1e-6):
    return a is not None and b is not None and abs(a - b) <= tol


# -------------------------------------------------------------------- PNGs

def check_png(path):
    if not check(os.path.isfile(path), f"{path} exists"):
        return
    data = open(path, "rb").read()
    check(len(data) > 10000, f"{path} has a non-trivial size ({len(data)} bytes)")
    if not check(data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} has the PNG signature"):
        return
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])[0]
        check(zlib.crc32(kind + body) == crc, f"{path}: chunk {kind} CRC")
        if kind == b"IHDR":
            width, height = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    check(width >= 400 and height >= 300, f"{path} is {width}x{height}, a real plot size")
    pixels = zlib.decompress(idat)
    check(len(set(pixels)) > 16, f"{path} holds a drawing, not a blank image")


# ------------------------------------------------------------------- modes

def check_tracker_json(name, entry, truth, results_dir, expect_fps):
    overall = entry.get("overall", {})
    for key in ("p20", "auc", "p20_seq_mean", "auc_seq_mean", "fps", "frames"):
        check(key in overall, f"{name}: overall has {key}")
    for key in ("p20", "auc", "p20_seq_mean", "auc_seq_mean"):
        v = overall.get(key)
        check(isinstance(v, (int, float)) and 0 <= v <= 1, f"{name}: overall {key} = {v} in [0, 1]")
    if expect_fps:
        check(isinstance(overall.get("fps"), (int, float)) and overall["fps"] > 0,
              f"{name}: overall fps is a number")
    else:
        check(overall.get("fps", 0) is None, f"{name}: fps is null for stored results")

    total = [0, 0, 0]
    seq_p20, seq_auc = [], []
    for seq, boxes_truth in truth.items():
        s = entry.get("sequences", {}).get(seq)
        if not check(s is not None, f"{name}: sequences has {seq}"):
            continue
        for key in ("p20", "auc", "fps", "frames"):
            check(key in s, f"{name}/{seq} has {key}")
        check(s.get("frames") == len(boxes_truth),
              f"{name}/{seq}: frames {s.get('frames')} == {len(boxes_truth)} frames in the sequence")
        for key in ("p20", "auc"):
            v = s.get(key)
            check(isinstance(v, (int, float)) and 0 <= v <= 1, f"{name}/{seq}: {key} = {v} in [0, 1]")
        if expect_fps:
            check(isinstance(s.get("fps"), (int, float)) and s["fps"] > 0, f"{name}/{seq}: fps is a number")
        else:
            check(s.get("fps", 0) is None, f"{name}/{seq}: fps is null for stored results")

        if results_dir is None:
            continue
        path = os.path.join(results_dir, seq + ".txt")
        if not check(os.path.isfile(path), f"{path} exists"):
            continue
        boxes = read_boxes(path)
        check(len(boxes) == len(boxes_truth), f"{path}: {len(boxes)} lines for {len(boxes_truth)} frames")
        check(all(len(b) == 4 and all(math.isfinite(v) for v in b) for b in boxes),
              f"{path}: every line holds 4 finite numbers")
        if expect_fps and boxes:
            check(boxes[0] == boxes_truth[0], f"{path}: line 1 {boxes[0]} is the first ground-truth box {boxes_truth[0]}")
        n, hits20, succ = counts(boxes, boxes_truth)
        check(near(s.get("p20"), hits20 / n), f"{name}/{seq}: p20 {s.get('p20')} == {hits20 / n} recomputed")
        check(near(s.get("auc"), succ / (21 * n)), f"{name}/{seq}: auc {s.get('auc')} == {succ / (21 * n)} recomputed")
        total = [total[0] + n, total[1] + hits20, total[2] + succ]
        seq_p20.append(hits20 / n)
        seq_auc.append(succ / (21 * n))

    check(overall.get("frames") == sum(len(t) for t in truth.values()),
          f"{name}: overall frames {overall.get('frames')} == total frames")
    if results_dir is not None and total[0]:
        check(near(overall.get("p20"), total[1] / total[0]), f"{name}: overall p20 frame-weighted")
        check(near(overall.get("auc"), total[2] / (21 * total[0])), f"{name}: overall auc frame-weighted")
        check(near(overall.get("p20_seq_mean"), sum(seq_p20) / len(seq_p20)), f"{name}: p20_seq_mean")
        check(near(overall.get("auc_seq_mean"), sum(seq_auc) / len(seq_auc)), f"{name}: auc_seq_mean")


def load_truth(shared, names):
    return {n: read_boxes(os.path.join(shared, "data", SEQUENCES[n], "groundtruth_rect.txt")) for n in names}


def first_cpu():
    """/proc/cpuinfo's first processor: {field: value}."""
    with open("/proc/cpuinfo") as f:
        first = f.read().split("\n\n")[0]
    fields = dict(line.split(":", 1) for line in first.splitlines() if ":" in line)
    return {k.strip(): v.strip() for k, v in fields.items()}


def cpu_has_avx512():
    return "avx512f" in first_cpu().get("flags", "").split()


def check_cpu(cpu):
    """The report's processor: what /proc/cpuinfo and OPENCV_CPU_DISABLE say."""
    if not check(isinstance(cpu, dict), f"JSON has a cpu object: {cpu}"):
        return
    fields = first_cpu()
    avx512 = cpu_has_avx512()
    check(cpu.get("model") == fields.get("model name"), f"cpu.model is /proc/cpuinfo's model name: {cpu.get('model')}")
    check(cpu.get("avx512") is avx512, f"cpu.avx512 is {avx512}, as /proc/cpuinfo's flags say")
    disabled = os.environ.get("OPENCV_CPU_DISABLE")
    check(cpu.get("opencv_cpu_disable") == disabled, f"cpu.opencv_cpu_disable is the environment's: {disabled}")
    on = avx512 and "AVX512-SKX" not in (disabled or "")
    check(cpu.get("opencv_avx512") is on, f"cpu.opencv_avx512 is {on}")


def mode_run(bench, shared, tmp):
    paths = [os.path.join(shared, "data", SEQUENCES[n]) for n in SEQUENCES]
    out_json = os.path.join(tmp, "bench.json")
    results = os.path.join(tmp, "results")
    plots = os.path.join(tmp, "plots")
    proc = run(bench, ["--trackers", ",".join(TRACKERS), "--json", out_json,
                       "--results", results, "--plots", plots] + paths)
    if not check(proc.returncode == 0, f"mcvt-bench exits 0 (got {proc.returncode})"):
        return
    for name in TRACKERS:
        check(name in proc.stdout, f"stdout table names {name}")
    check("P@20" in proc.stdout and "AUC" in proc.stdout, "stdout table has P@20 and AUC columns")

    report = json.load(open(out_json))
    for key in ("trackers", "peak_rss_mb", "threads", "command"):
        check(key in report, f"JSON has top-level {key}")
    check(report.get("threads") == 1, "threads defaults to 1")
    check(report.get("pixels") == "bgr" and report.get("idct") == "slow",
          f"the default decoding is bgr with the slow IDCT ({report.get('pixels')}, {report.get('idct')})")
    # kcf and --plots load mcvt-bench-opencv.so.
    check(isinstance(report.get("opencv_version"), str), "opencv_version is given when OpenCV is loaded")
    check(report.get("opencv_threads") == 1, "OpenCV runs on the 1 thread asked for")
    check_cpu(report.get("cpu"))
    check(isinstance(report.get("peak_rss_mb"), (int, float)) and report["peak_rss_mb"] > 0, "peak_rss_mb is a number")
    check(report.get("command", [None])[1:3] == ["--trackers", ",".join(TRACKERS)], "command holds the command line")
    check(list(report.get("trackers", {})) == TRACKERS, f"trackers are keyed by name: {list(report.get('trackers', {}))}")

    truth = load_truth(shared, SEQUENCES)
    for name in TRACKERS:
        entry = report["trackers"].get(name, {})
        check_tracker_json(name, entry, truth, os.path.join(results, name), expect_fps=True)
        check(isinstance(entry.get("overall", {}).get("failures"), int), f"{name}: overall failures")
        # wakeboard7 is SV, ARC and VC; Deer has no attributes.txt.
        sv = entry.get("attributes", {}).get("SV", {})
        check(sv.get("sequences") == 1 and sv.get("frames") == len(truth["wakeboard7"]),
              f"{name}: attribute SV covers wakeboard7 only: {sv}")
        check(near(sv.get("p20"), entry["sequences"]["wakeboard7"]["p20"]), f"{name}: SV p20 is wakeboard7's")
        check("OCC" not in entry.get("attributes", {}), f"{name}: no attribute without a flagged sequence")

    check_png(os.path.join(plots, "precision.png"))
    check_png(os.path.join(plots, "success.png"))


def mode_reference(bench, shared, tmp):
    anchors = os.path.join(shared, "anchors", "mcvt-reference", "UAV123_10fps")
    name = "reference=" + anchors
    out_json = os.path.join(tmp, "bench.json")
    results = os.path.join(tmp, "results")
    proc = run(bench, ["--trackers", name, "--json", out_json, "--results", results,
                       os.path.join(shared, "data", SEQUENCES["wakeboard7"]),
                       os.path.join(shared, "data", SEQUENCES["Deer"])])
    if not check(proc.returncode == 0, f"mcvt-bench exits 0 (got {proc.returncode})"):
        return
    check("Deer" in proc.stderr and "skipped" in proc.stderr, "a note says Deer is skipped")
    report = json.load(open(out_json))
    check(list(report.get("trackers", {})) == [name], "the tracker key is the name as given")
    entry = report["trackers"].get(name, {})
    check(list(entry.get("sequences", {})) == ["wakeboard7"], "only wakeboard7 is scored")
    check(entry.get("skipped") == ["Deer"], "Deer is listed as skipped")
    truth = load_truth(shared, ["wakeboard7"])
    check_tracker_json(name, entry, truth, os.path.join(results, "reference"), expect_fps=False)
    # The result file written is the stored one.
    check(read_boxes(os.path.join(results, "reference", "wakeboard7.txt"))
          == read_boxes(os.path.join(anchors, "wakeboard7.txt")), "results/reference holds the stored boxes")


def mode_reference_all(bench, shared, tmp):
    anchors = os.path.join(shared, "anchors", "mcvt-reference", "UAV123_10fps")
    annotations = os.path.join(shared, "data", "annotations", "UAV123_10fps")
    tree = os.path.join(tmp, "UAV123_10fps")
    n_frames = 0
    names = sorted(f[:-4] for f in os.listdir(annotations) if f.endswith(".txt"))
    for name in names:
        lines = [l for l in open(os.path.join(annotations, name + ".txt")).read().splitlines() if l.strip()]
        img = os.path.join(tree, name, "img")
        os.makedirs(img)
        for i in range(1, len(lines) + 1):
            open(os.path.join(img, "%06d.jpg" % i), "w").close()
        with open(os.path.join(tree, name, "groundtruth_rect.txt"), "w") as f:
            f.write("\n".join(lines) + "\n")
        n_frames += len(lines)
    check(len(names) == 123, f"123 annotated sequences (found {len(names)})")

    name = "reference=" + anchors
    out_json = os.path.join(tmp, "bench.json")
    proc = run(bench, ["--trackers", name, "--json", out_json, tree])
    if not check(proc.returncode == 0, f"mcvt-bench exits 0 (got {proc.returncode})"):
        return
    overall = json.load(open(out_json))["trackers"][name]["overall"]
    check(overall["frames"] == n_frames and overall["sequences"] == 123,
          f"all {n_frames} frames of 123 sequences scored: {overall['frames']}, {overall['sequences']}")
    for key, published in (("p20", 0.640), ("auc", 0.478), ("p20_seq_mean", 0.598), ("auc_seq_mean", 0.443)):
        check(near(overall[key], published, 0.0005), f"{key} {overall[key]} rounds to the published {published}")


def expect_error(bench, args, path_named, what, trackers="kcf", env=None):
    proc = subprocess.run([bench, "--trackers", trackers] + args, capture_output=True, text=True,
                          env=env)
    sys.stderr.write(proc.stderr)
    check(proc.returncode > 0, f"{what}: exit status {proc.returncode} is non-zero and not a signal")
    check(path_named in proc.stderr, f"{what}: the message names {path_named}")
    return proc


def make_sequence(shared, tmp, name, n_frames, n_truth):
    """A sequence of the first @n_frames frames of wakeboard7 (symlinked) and
    its first @n_truth ground-truth lines."""
    src = os.path.join(shared, "data", SEQUENCES["wakeboard7"])
    seq = os.path.join(tmp, name)
    os.makedirs(os.path.join(seq, "img"))
    for i in range(1, n_frames + 1):
        f = "%06d.jpg" % i
        os.symlink(os.path.join(src, "img", f), os.path.join(seq, "img", f))
    lines = open(os.path.join(src, "groundtruth_rect.txt")).read().splitlines()[:n_truth]
    with open(os.path.join(seq, "groundtruth_rect.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return seq


def mode_not_a_sequence(bench, shared, tmp):
    empty = os.path.join(tmp, "empty")
    os.makedirs(os.path.join(empty, "nothing-here"))
    expect_error(bench, [empty], empty, "a folder holding no sequence")
    no_gt = os.path.join(tmp, "no-gt")
    os.makedirs(os.path.join(no_gt, "img"))
    expect_error(bench, [no_gt], no_gt, "a folder with img/ but no groundtruth_rect.txt")
    expect_error(bench, [os.path.join(shared, "data", "annotations")],
                 os.path.join(shared, "data", "annotations"), "the annotations folder")


def mode_short_gt(bench, shared, tmp):
    seq = make_sequence(shared, tmp, "short", 5, 3)
    expect_error(bench, [seq], os.path.join(seq, "groundtruth_rect.txt"), "3 ground-truth lines for 5 frames")


def mode_bad_line(bench, shared, tmp):
    seq = make_sequence(shared, tmp, "bad-line", 5, 5)
    gt = os.path.join(seq, "groundtruth_rect.txt")
    lines = open(gt).read().splitlines()
    lines[2] = "623,299,eleven,38"
    open(gt, "w").write("\n".join(lines) + "\n")
    expect_error(bench, [seq], gt, "an unparsable ground-truth line")


def replace_frame(seq, name, data):
    frame = os.path.join(seq, "img", name)
    if os.path.lexists(frame):
        os.unlink(frame)
    open(frame, "wb").write(data)
    return frame


def mode_bad_frame(bench, shared, tmp):
    seq = make_sequence(shared, tmp, "bad-frame", 5, 5)
    frame = replace_frame(seq, "000003.jpg", b"this is not a JPEG\n" * 10)
    expect_error(bench, [seq], frame, "a frame that is not an image")
    expect_error(bench, [seq], frame, "a frame that is not an image (MCVT)", trackers="mcvt-cf")

    jpeg = open(os.path.join(shared, "data", SEQUENCES["wakeboard7"], "img", "000003.jpg"), "rb").read()
    seq = make_sequence(shared, tmp, "truncated-frame", 5, 5)
    frame = replace_frame(seq, "000003.jpg", jpeg[:len(jpeg) // 2])
    proc = expect_error(bench, [seq], frame, "a truncated JPEG", trackers="mcvt-cf")
    check("Premature end of JPEG file" in proc.stderr, "a truncated JPEG: libjpeg's reason is given")

    png = (b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0))
    seq = make_sequence(shared, tmp, "png-content", 5, 5)
    frame = replace_frame(seq, "000003.jpg", png)
    proc = expect_error(bench, [seq], frame, "a PNG named .jpg", trackers="mcvt-cf")
    check("only JPEG frames are supported" in proc.stderr, "a PNG named .jpg: the message says only JPEG")

    # Bytes before the EOI marker: libjpeg warns, the image is whole; the run
    # goes on and the warning is noted on the tracker's line.
    seq = make_sequence(shared, tmp, "extraneous-bytes", 5, 5)
    frame = replace_frame(seq, "000003.jpg", jpeg[:-2] + b"\x00\x11\x22" + jpeg[-2:])
    proc = run(bench, ["--trackers", "mcvt-cf", seq])
    check(proc.returncode == 0, f"a JPEG with extraneous bytes decodes (exit {proc.returncode})")
    check(frame in proc.stderr and "extraneous bytes" in proc.stderr,
          "a JPEG with extraneous bytes: the warning is noted with the file")

    seq = make_sequence(shared, tmp, "png-frame", 5, 5)
    os.unlink(os.path.join(seq, "img", "000003.jpg"))
    frame = replace_frame(seq, "000003.png", png)
    proc = expect_error(bench, [seq], frame, "a .png frame", trackers="mcvt-cf")
    check("only JPEG frames" in proc.stderr, "a .png frame: the message says only JPEG")


def mode_bad_tree(bench, shared, tmp):
    tree = os.path.join(tmp, "tree")
    good = make_sequence(shared, tree, "good", 5, 5)
    stray = make_sequence(shared, tree, "stray-frame", 5, 5)
    cover = os.path.join(stray, "img", "cover.jpg")
    os.symlink(os.path.join(stray, "img", "000002.jpg"), cover)
    resized = make_sequence(shared, tree, "other-size", 5, 5)
    other = replace_frame(resized, "000004.jpg",
                          open(os.path.join(shared, "data", SEQUENCES["Deer"], "img", "img00004.jpg"), "rb").read())

    proc = expect_error(bench, [stray], cover, "an unnumbered frame among numbered ones", trackers="mcvt-cf")
    check("no frame number" in proc.stderr, "an unnumbered frame: the message says why")
    proc = expect_error(bench, [resized], other, "a frame of another size", trackers="mcvt-cf")
    check("frame 4 is 704x400" in proc.stderr and "1280x720" in proc.stderr,
          "a frame of another size: both sizes are given")

    report = os.path.join(tmp, "tree.json")
    proc = run(bench, ["--trackers", "mcvt-cf", "--json", report, tree])
    check(proc.returncode == 0, f"a tree with two bad sequences still runs (exit {proc.returncode})")
    for path in (cover, other):
        check(f"skipped: {path}" in proc.stderr, f"the skipped folder is said at once on stderr: {path}")
        check(path in proc.stdout, f"the report lists the skipped folder: {path}")
    data = json.load(open(report))
    check(list(data["sequences"]) == ["good"], f"only the good sequence is scored: {list(data['sequences'])}")
    check(len(data["skipped_sequences"]) == 2 and all(
        any(p in m for m in data["skipped_sequences"]) for p in (cover, other)),
        f"the JSON lists both skipped folders with their reasons: {data['skipped_sequences']}")


def mode_memory(bench, shared, tmp):
    out_json = os.path.join(tmp, "bench.json")
    proc = run(bench, ["--trackers", "mcvt-cf", "--json", out_json,
                       os.path.join(shared, "data", SEQUENCES["wakeboard7"])])
    if not check(proc.returncode == 0, f"mcvt-bench exits 0 (got {proc.returncode})"):
        return
    report = json.load(open(out_json))
    rss = report.get("peak_rss_mb")
    check(isinstance(rss, (int, float)) and rss > 0, f"peak_rss_mb is a number: {rss}")
    print(f"peak_rss_mb of mcvt-cf on wakeboard7 (1280x720): {rss} (reported, not judged)")
    check(f"peak memory {rss:.1f} MB" in proc.stdout, "stdout gives the same peak memory")
    check(report.get("opencv_version") is None and report.get("opencv_threads") is None,
          "the OpenCV module was not loaded: opencv_version and opencv_threads are null")
    check("OpenCV module not loaded" in proc.stdout, "stdout says the OpenCV module was not loaded")

    # What mcvt-bench itself links (its DT_NEEDED entries): no OpenCV, which
    # lives in mcvt-bench-opencv.so. What libmcvt brings in is the library's
    # business; it is printed, not judged.
    readelf = shutil.which("readelf")
    if readelf:
        dynamic = subprocess.run([readelf, "-d", bench], capture_output=True, text=True).stdout
        needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dynamic)
        check(any(n.startswith("libjpeg") for n in needed), f"mcvt-bench links libjpeg: {needed}")
        check(not any("opencv" in n for n in needed), f"mcvt-bench links no OpenCV library: {needed}")
    else:
        print("no readelf: what mcvt-bench links is not checked")
    ldd = shutil.which("ldd")
    if ldd:
        libs = subprocess.run([ldd, bench], capture_output=True, text=True).stdout.splitlines()
        opencv = [l.split()[0] for l in libs if "opencv" in l]
        print(f"mcvt-bench maps {len(libs)} libraries at start, OpenCV's through its dependencies: "
              f"{' '.join(opencv) or 'none'}")


def mode_no_module(bench, shared, tmp):
    missing = os.path.join(tmp, "nowhere", "mcvt-bench-opencv.so")
    env = dict(os.environ, MCVT_BENCH_MODULE=missing)
    seq = os.path.join(shared, "data", SEQUENCES["wakeboard7"])
    for trackers, args in (("kcf", []), ("mcvt-cf", ["--plots", os.path.join(tmp, "plots")])):
        what = f"--trackers {trackers} {' '.join(args)} without the module"
        proc = expect_error(bench, args + [seq], missing, what, trackers=trackers, env=env)
        check("MCVT_BENCH_MODULE" in proc.stderr, f"{what}: the message names the variable")
        check("[1/1]" not in proc.stderr, f"{what}: it fails before tracking")
    proc = subprocess.run([bench, "--trackers", "mcvt-cf", seq], capture_output=True, text=True, env=env)
    check(proc.returncode == 0, f"mcvt-cf alone does not need the module (exit {proc.returncode})")


def mode_pixels(bench, shared, tmp):
    """--pixels i420 decodes as jpegdec does: MCVT tracks on those planes, the
    boxes are close to the BGR run's (the same frames, another decoding) but
    not the same; OpenCV's trackers are refused; a bad value is a usage error.
    --idct slow on those planes: close to the fast IDCT's boxes, not the same;
    a bad --idct is a usage error."""
    seq = os.path.join(shared, "data", SEQUENCES["wakeboard7"])
    out = {}
    for pixels in ("bgr", "i420"):
        results = os.path.join(tmp, pixels)
        proc = run(bench, ["--trackers", "mcvt-cf", "--pixels", pixels, "--results", results, seq])
        check(proc.returncode == 0, f"--pixels {pixels} runs (exit {proc.returncode})")
        out[pixels] = read_boxes(os.path.join(results, "mcvt-cf", "wakeboard7.txt"))
    check(len(out["bgr"]) == len(out["i420"]) == 67, "one box per frame either way")
    check(out["bgr"] != out["i420"], "the two decodings give different boxes")
    close = sum(1 for a, b in zip(out["bgr"], out["i420"]) if centre_error(a, b) <= 20)
    check(close >= 0.8 * len(out["bgr"]), f"{close} of 67 boxes within 20 px of the BGR run's")
    proc = expect_error(bench, ["--pixels", "i420", seq], "csrt", "--pixels i420 with csrt",
                        trackers="mcvt-cf,csrt")
    check(proc.returncode == 2, f"a usage error (exit {proc.returncode})")
    proc = expect_error(bench, ["--pixels", "nv12", seq], "nv12", "--pixels nv12")
    check(proc.returncode == 2, f"a usage error (exit {proc.returncode})")

    # --idct slow on jpegdec's planes: the same frames a grey level apart.
    results = os.path.join(tmp, "i420-slow")
    report = os.path.join(tmp, "i420-slow.json")
    proc = run(bench, ["--trackers", "mcvt-cf", "--pixels", "i420", "--idct", "slow",
                       "--results", results, "--json", report, seq])
    check(proc.returncode == 0, f"--pixels i420 --idct slow runs (exit {proc.returncode})")
    with open(report) as f:
        decoding = json.load(f)
    check(decoding.get("pixels") == "i420" and decoding.get("idct") == "slow",
          f"the JSON names the decoding ({decoding.get('pixels')}, {decoding.get('idct')})")
    slow = read_boxes(os.path.join(results, "mcvt-cf", "wakeboard7.txt"))
    check(len(slow) == 67 and slow != out["i420"], "the other IDCT gives other boxes")
    close = sum(1 for a, b in zip(out["i420"], slow) if centre_error(a, b) <= 20)
    check(close >= 0.8 * len(slow), f"{close} of 67 boxes within 20 px of the fast IDCT's")
    proc = expect_error(bench, ["--idct", "medium", seq], "medium", "--idct medium")
    check(proc.returncode == 2, f"a usage error (exit {proc.returncode})")


def lodo_output(tool, bench, data, out, extra):
    proc = subprocess.run([sys.executable, tool, "--bench", bench, "--data", data, "--tracker", "mcvt-cf",
                           "--out", out] + extra, capture_output=True, text=True)
    return proc


def mode_start(bench, shared, tmp):
    """--start 0.5 on wakeboard7 and Deer: each runs from the first frame at
    or after its half whose truth is a box, its result file starts there on
    that box, the JSON says where, and its scores are those of the result
    file against the truth from there; bad fractions, stored results and a
    segment with no box to start from are refused."""
    paths = [os.path.join(shared, "data", SEQUENCES[n]) for n in SEQUENCES]
    out_json, results = os.path.join(tmp, "start.json"), os.path.join(tmp, "results")
    proc = run(bench, ["--trackers", "mcvt-cf", "--start", "0.5", "--json", out_json,
                       "--results", results] + paths)
    if not check(proc.returncode == 0, f"--start 0.5 runs (exit {proc.returncode})"):
        return
    check("each from 0.5 of its frames (TRE)" in proc.stdout, "the table's first line says where the runs start")
    report = json.load(open(out_json))
    check(report.get("start") == 0.5, f"the JSON's start is 0.5: {report.get('start')}")
    truth = load_truth(shared, SEQUENCES)
    for name in SEQUENCES:
        gt = truth[name]
        first = len(gt) // 2
        while not scored(gt[first]):
            first += 1
        entry = report["sequences"][name]
        check(entry.get("first_frame") == first + 1 and entry.get("frames") == len(gt) - first,
              f"{name}: starts on frame {first + 1} of {len(gt)} ({entry.get('first_frame')}, {entry.get('frames')} frames)")
        boxes = read_boxes(os.path.join(results, "mcvt-cf", name + ".txt"))
        check(len(boxes) == len(gt) - first, f"{name}: a box per frame from there ({len(boxes)})")
        if not boxes:
            continue
        check(all(near(a, b, 1e-3) for a, b in zip(boxes[0], gt[first])), f"{name}: the first box is the truth there")
        n, hits20, succ = counts(boxes, gt[first:])
        cell = report["trackers"]["mcvt-cf"]["sequences"][name]
        check(cell["scored_frames"] == n and near(cell["p20"], hits20 / n, 1e-6)
              and near(cell["auc"], succ / (21 * n), 1e-6),
              f"{name}: P@20 and AUC are the result file's from there ({cell['p20']:.3f}, {cell['auc']:.3f})")
    for bad in ("1", "-0.1", "half", "nan"):
        proc = run(bench, ["--trackers", "mcvt-cf", "--start", bad, paths[0]])
        check(proc.returncode == 2 and "--start" in proc.stderr, f"--start {bad} is a usage error (exit {proc.returncode})")
    stored = os.path.join(tmp, "stored")
    os.makedirs(stored)
    proc = run(bench, ["--trackers", "reference=" + stored, "--start", "0.5", paths[0]])
    check(proc.returncode == 2 and "stored results" in proc.stderr,
          f"--start with stored results is a usage error (exit {proc.returncode})")
    seq = make_sequence(shared, tmp, "nan-tail", 6, 6)
    gt_path = os.path.join(seq, "groundtruth_rect.txt")
    lines = open(gt_path).read().splitlines()
    open(gt_path, "w").write("\n".join(lines[:3] + ["NaN,NaN,NaN,NaN"] * 3) + "\n")
    expect_error(bench, ["--start", "0.5", seq], seq, "no box to start from after the half", trackers="mcvt-cf")


def check_lodo_starts(tool, bench, data, tmp):
    """--starts 0,0.5: every decoding also from the half (mcvt-bench --start),
    the value scored on the mean of the four runs; without 0 it is refused."""
    out = os.path.join(tmp, "starts")
    proc = lodo_output(tool, bench, data, out, ["--param", "padding", "--values", "2", "--default", "2",
                                                "--starts", "0,0.5"])
    if not check(proc.returncode == 0, f"lodo.py --starts 0,0.5 runs (exit {proc.returncode})"):
        return
    means = []
    for run_name in ("bgr", "i420", "bgr-start0.5", "i420-start0.5"):
        path = os.path.join(out, f"padding=2-{run_name}.json")
        if not check(os.path.exists(path), f"--starts runs {os.path.basename(path)}"):
            return
        with open(path) as f:
            report = json.load(f)
        check(report.get("start") == (0.5 if "start" in run_name else 0), f"{run_name}: its start {report.get('start')}")
        cells = report["trackers"]["mcvt-cf"]["sequences"]
        means.append(sum(c["auc"] * c["scored_frames"] for c in cells.values())
                     / sum(c["scored_frames"] for c in cells.values()))
    match = re.search(r"padding=2 +AUC ([0-9.]+)", proc.stdout)
    check(match and near(float(match.group(1)), sum(means) / 4, 6e-4),
          f"the value's score is the mean of its four runs ({match and match.group(1)}, {sum(means) / 4:.4f})")
    proc = lodo_output(tool, bench, data, out, ["--param", "padding", "--values", "2", "--default", "2",
                                                "--starts", "0.5"])
    check(proc.returncode == 2 and "--starts" in proc.stderr, f"--starts without 0 is refused (exit {proc.returncode})")


def mode_lodo(bench, shared, tmp):
    """tools/protocol/lodo.py on two sequences of two datasets (mcvt-cf): the
    scores it prints are the means over the decodings of the runs' JSON, each
    fold chooses on the other dataset, a tie goes to the default whatever
    the order of --values, and --cpu-paths runs with OpenCV's AVX-512 off
    (or is refused on a processor without it)."""
    tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "protocol",
                        "lodo.py")
    data = os.path.join(tmp, "data")
    for name, rel in SEQUENCES.items():
        os.makedirs(os.path.join(data, os.path.dirname(rel)))
        os.symlink(os.path.join(shared, "data", rel), os.path.join(data, rel))
    out = os.path.join(tmp, "padding")
    proc = lodo_output(tool, bench, data, out, ["--param", "padding", "--values", "1.5,2", "--default", "2"])
    sys.stderr.write(proc.stderr)
    if not check(proc.returncode == 0, f"lodo.py runs (exit {proc.returncode})"):
        return
    auc = {}
    for value in ("1.5", "2"):
        for decoding in ("bgr", "i420"):
            path = os.path.join(out, f"padding={value}-{decoding}.json")
            if not check(os.path.exists(path), f"the run's JSON {os.path.basename(path)}"):
                return
            with open(path) as f:
                report = json.load(f)
            cells = report["trackers"]["mcvt-cf"]["sequences"]
            auc[(value, decoding)] = {n: (cells[n]["auc"], cells[n]["scored_frames"]) for n in cells}

    def score(value, names):
        return sum(sum(auc[(value, d)][n][0] * auc[(value, d)][n][1] for n in names)
                   / sum(auc[(value, d)][n][1] for n in names) for d in ("bgr", "i420")) / 2

    everything = list(SEQUENCES)
    for value in ("1.5", "2"):
        line = next((l for l in proc.stdout.splitlines() if l.strip().startswith(f"padding={value} ")), "")
        match = re.search(r"AUC ([0-9.]+)", line)
        check(match and near(float(match.group(1)), score(value, everything), 6e-4),
              f"padding={value}: the mean of the decodings' frame-weighted AUC ({line.strip()})")
    dataset_of = {n: os.path.dirname(SEQUENCES[n]) for n in SEQUENCES}
    for name in SEQUENCES:
        rest = [n for n in everything if n != name]
        expected = max(("1.5", "2"), key=lambda v: (score(v, rest), v == "2"))
        check(re.search(rf"^  {dataset_of[name]} +padding={expected} ", proc.stdout, re.M) is not None,
              f"the {dataset_of[name]} fold chooses padding={expected}, the best on the other dataset")
    moved = [n for n in everything if abs(auc[("2", "bgr")][n][0] - auc[("2", "i420")][n][0]) > 0.10]
    check(re.search(rf"padding=2 +{len(moved)} .*bgr/i420 {len(moved)}", proc.stdout) is not None,
          f"padding=2: {len(moved)} sequences fork")

    # mcvt-cf has no network, so every interval gives the same boxes: a tie
    proc = lodo_output(tool, bench, data, os.path.join(tmp, "tie"),
                       ["--param", "network_interval", "--values", "3,2", "--default", "2"])
    check(proc.returncode == 0, f"lodo.py runs on a tie (exit {proc.returncode})")
    folds = re.findall(r"^  \S+ +network_interval=(\d+) ", proc.stdout, re.M)
    check(folds == ["2", "2"], f"on a tie both folds keep the default, listed last: {folds}")
    check("keep the default" in proc.stdout, "a tie keeps the default")

    check_lodo_starts(tool, bench, data, tmp)

    avx512 = cpu_has_avx512()
    proc = lodo_output(tool, bench, data, os.path.join(tmp, "paths"),
                       ["--param", "padding", "--values", "2", "--default", "2", "--cpu-paths"])
    if not avx512:
        check(proc.returncode == 2 and "--cpu-paths" in proc.stderr,
              f"--cpu-paths is refused without AVX-512 (exit {proc.returncode})")
        return
    check(proc.returncode == 0, f"lodo.py --cpu-paths runs (exit {proc.returncode})")
    for decoding in ("bgr", "i420"):
        path = os.path.join(tmp, "paths", f"padding=2-{decoding}-no-avx512.json")
        if check(os.path.exists(path), f"--cpu-paths runs {os.path.basename(path)}"):
            with open(path) as f:
                cpu = json.load(f).get("cpu", {})
            check(cpu.get("opencv_cpu_disable") == "AVX512-SKX" and cpu.get("opencv_avx512") is False,
                  f"its run had OpenCV's AVX-512 off: {cpu}")


def mode_decodings(bench, shared, tmp):
    """tools/protocol/decodings.py on two real runs (wakeboard7 and Deer,
    mcvt-cf, bgr and i420): a row per sequence whose AUCs and range are the
    JSONs', the forks counted at the --fork given, and an SVG that parses,
    with a row of markers per sequence and the forked ones in red."""
    tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "protocol",
                        "decodings.py")
    seqs = [os.path.join(shared, "data", SEQUENCES[n]) for n in ("wakeboard7", "Deer")]
    reports = {}
    for pixels in ("bgr", "i420"):
        path = os.path.join(tmp, pixels + ".json")
        proc = run(bench, ["--trackers", "mcvt-cf", "--pixels", pixels, "--json", path] + seqs)
        check(proc.returncode == 0, f"--pixels {pixels} runs (exit {proc.returncode})")
        with open(path) as f:
            reports[pixels] = json.load(f)["trackers"]["mcvt-cf"]["sequences"]
    spread = {n: abs(reports["bgr"][n]["auc"] - reports["i420"][n]["auc"]) for n in reports["bgr"]}
    # a threshold between the two sequences' ranges, so that one of them forks
    check(max(spread.values()) > min(spread.values()) + 1e-3,
          f"the two sequences' ranges differ ({spread}), so that one forks and one does not")
    fork = (min(spread.values()) + max(spread.values())) / 2
    svg_path = os.path.join(tmp, "plot.svg")
    proc = subprocess.run([sys.executable, tool, "--tracker", "mcvt-cf", "--fork", f"{fork:.6f}",
                           "--svg", svg_path, "bgr=" + os.path.join(tmp, "bgr.json"),
                           "i420=" + os.path.join(tmp, "i420.json")], capture_output=True, text=True)
    sys.stderr.write(proc.stderr)
    check(proc.returncode == 0, f"decodings.py runs (exit {proc.returncode})")
    rows = {line.split()[0]: line.split()[1:] for line in proc.stdout.splitlines() if line.strip()}
    for name in spread:
        row = rows.get(name, [])
        check(len(row) >= 3, f"a row for {name}")
        if len(row) >= 3:
            check(near(float(row[0]), reports["bgr"][name]["auc"], 6e-4)
                  and near(float(row[1]), reports["i420"][name]["auc"], 6e-4),
                  f"{name}: the JSONs' AUCs ({row[0]}, {row[1]})")
            check(near(float(row[2]), spread[name], 1.1e-3), f"{name}: its range {row[2]}")
            check((row[-1] == "fork") == (spread[name] > fork), f"{name}: fork marked as its range says")
    forked = sum(1 for v in spread.values() if v > fork)
    check(f"{forked} of 2 sequences" in proc.stdout, f"{forked} of 2 sequences counted as forks")
    root = ET.parse(svg_path).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    texts = {t.text: t for t in root.iter(ns + "text")}
    # bgr's markers are circles, i420's squares (the order given): each row
    # has one of each, at the x of its AUC (the axis's labels give the scale)
    x0, x1 = float(texts["0.0"].get("x")), float(texts["1.0"].get("x"))
    circles = [(float(c.get("cx")), float(c.get("cy"))) for c in root.iter(ns + "circle")]
    squares = [(float(r.get("x")) + float(r.get("width")) / 2, float(r.get("y")) + float(r.get("height")) / 2)
               for r in root.iter(ns + "rect") if r.get("fill") != "white"]  # not the background
    for name in spread:
        label = texts.get(name)
        check(label is not None, f"the SVG names {name}")
        if label is None:
            continue
        check((label.get("fill") == "#c00") == (spread[name] > fork), f"the SVG marks {name}'s fork as its range says")
        y = float(label.get("y"))
        for decoding, shapes in (("bgr", circles), ("i420", squares)):
            x = x0 + reports[decoding][name]["auc"] * (x1 - x0)
            check(any(abs(mx - x) < 0.2 and 0 < y - my < 10 for mx, my in shapes),
                  f"{name}'s {decoding} marker at its AUC ({reports[decoding][name]['auc']:.3f})")
    expected = len(reports) * (1 + len(spread))
    check(len(circles) + len(squares) == expected, f"a marker per decoding in the legend and in each "
          f"sequence's row ({len(circles) + len(squares)}, expected {expected})")
    proc = subprocess.run([sys.executable, tool, "--tracker", "csrt", "bgr=" + os.path.join(tmp, "bgr.json")],
                          capture_output=True, text=True)
    check(proc.returncode != 0 and "no tracker csrt" in proc.stderr, "a tracker not in the JSON is an error")
    proc = subprocess.run([sys.executable, tool, "--tracker", "mcvt-cf", "bgr=" + os.path.join(tmp, "bgr.json"),
                           "again=" + os.path.join(tmp, "bgr.json")], capture_output=True, text=True)
    check(proc.returncode != 0 and "both decoded as --pixels bgr --idct slow" in proc.stderr,
          f"one decoding given twice is an error ({proc.stderr.strip()})")
    check_processor_paths(bench, tool, seqs, tmp)


def check_processor_paths(bench, tool, seqs, tmp):
    """The same decoding on the other processor path (OpenCV's AVX-512 off)
    is another run, drawn hollow, where the processor has AVX-512; where it
    has not, both runs are the AVX2 path's, refused as one decoding twice."""
    path = os.path.join(tmp, "bgr-no-avx512.json")
    proc = subprocess.run([bench, "--trackers", "mcvt-cf", "--json", path] + seqs, capture_output=True,
                          text=True, env=dict(os.environ, OPENCV_CPU_DISABLE="AVX512-SKX"))
    check(proc.returncode == 0, f"mcvt-bench runs with OPENCV_CPU_DISABLE (exit {proc.returncode})")
    svg_path = os.path.join(tmp, "paths.svg")
    proc = subprocess.run([sys.executable, tool, "--tracker", "mcvt-cf", "--svg", svg_path,
                           "bgr=" + os.path.join(tmp, "bgr.json"), "bgr-no-avx512=" + path],
                          capture_output=True, text=True)
    avx512 = cpu_has_avx512()
    if not avx512:
        check(proc.returncode != 0 and "AVX-512 off" in proc.stderr,
              f"without AVX-512 both runs are one path's, refused ({proc.stderr.strip()})")
        return
    check(proc.returncode == 0, f"one decoding on two processor paths is accepted ({proc.stderr.strip()})")
    root = ET.parse(svg_path).getroot()
    circles = list(root.iter("{http://www.w3.org/2000/svg}circle"))
    hollow = [c for c in circles if c.get("fill") == "white" and c.get("stroke")]
    check(len(circles) == 6 and len(hollow) == 3,
          f"the second path's markers are hollow circles, in the legend and both rows ({len(hollow)} of {len(circles)})")


def mode_peers(bench, shared, tmp):
    """The network alone (nanotrack) beside mcvt with --param on Gull2, which
    both lose for a while (so that there are good and bad frames): nanotrack
    runs the network on every frame but the first, mcvt with
    network_interval=2 on fewer, and both report a confidence whose ROC AUC
    is a number in [0, 1];
    the JSON records the --param; an unknown field or a fraction for a whole
    number is a usage error."""
    seq = os.path.join(shared, "data", "DTB70", "Gull2")
    out = os.path.join(tmp, "peers.json")
    proc = run(bench, ["--trackers", "mcvt,nanotrack", "--param", "network_interval=2",
                       "--json", out, seq])
    if not check(proc.returncode == 0, f"mcvt and nanotrack run (exit {proc.returncode})"):
        return
    with open(out) as f:
        report = json.load(f)
    nano = report["trackers"]["nanotrack"]["overall"]
    mcvt = report["trackers"]["mcvt"]["overall"]
    check(report["trackers"]["nanotrack"]["kind"] == "network", "nanotrack is of kind network")
    check(nano["verified"] == 236, f"nanotrack ran the network on {nano['verified']} of 236 frames")
    check(0 < mcvt["verified"] < 236, f"mcvt ran it on {mcvt['verified']} of 236")
    for name, o in (("mcvt", mcvt), ("nanotrack", nano)):
        check(0 <= o["confidence_roc_auc"] <= 1, f"{name}: confidence ROC AUC {o['confidence_roc_auc']}")
        missed = o["missed_tracking"]  # null: no frame with IoU 0
        check(missed is None or 0 <= missed <= 1, f"{name}: missed_tracking {missed}")
    check("network_interval=2" in report["command"], "the JSON's command holds the --param")
    check("Confidence: ROC AUC" in proc.stdout, "stdout has the confidence table")
    for bad in ("no_such_field=1", "network_interval=1.5", "network_interval"):
        proc = expect_error(bench, ["--param", bad, seq], bad.split("=")[0], f"--param {bad}",
                            trackers="mcvt")
        check(proc.returncode == 2, f"--param {bad}: a usage error (exit {proc.returncode})")


MODES = {
    "run": mode_run,
    "peers": mode_peers,
    "reference": mode_reference,
    "reference-all": mode_reference_all,
    "not-a-sequence": mode_not_a_sequence,
    "short-gt": mode_short_gt,
    "bad-line": mode_bad_line,
    "bad-frame": mode_bad_frame,
    "bad-tree": mode_bad_tree,
    "memory": mode_memory,
    "no-module": mode_no_module,
    "pixels": mode_pixels,
    "decodings": mode_decodings,
    "lodo": mode_lodo,
    "start": mode_start,
}


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in MODES:
        print(__doc__, file=sys.stderr)
        return 2
    mode, bench, shared = sys.argv[1:]
    tmp = tempfile.mkdtemp(prefix="mcvt-bench-" + mode + "-")
    try:
        MODES[mode](bench, os.path.abspath(shared), tmp)
    finally:
        if failures:
            print(f"{len(failures)} checks failed; output kept in {tmp}", file=sys.stderr)
        else:
            shutil.rmtree(tmp)
    print("ok" if not failures else "FAILED")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
