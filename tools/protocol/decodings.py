#!/usr/bin/env python3
"""One tracker's AUC per sequence across several decodings (docs/protocol.md,
"Four decodings"): which sequences score alike in all of them and which fork,
scoring far apart on pixels a grey level apart.

Each NAME=FILE is a JSON report of mcvt-bench over the same sequences, run
with one decoding (--pixels, --idct) on one processor path (OpenCV's AVX-512
kernels on or off: the JSON's "cpu"); two files of one decoding on one path
are refused. Prints a row per sequence with its AUC
in each, its range, and a mark where the range is above --fork; with --svg,
draws the same as a dot plot, a row per sequence, forks in red.

  tools/protocol/decodings.py --tracker mcvt --svg docs/images/four-decodings-mcvt.svg \\
      bgr=out/bgr.json i420=out/i420.json bgr-fast-idct=out/bgrf.json i420-slow-idct=out/i420s.json
"""
import argparse
import json
import sys
from xml.sax.saxutils import escape

from lodo import AUC, per_sequence, weighted

# A marker's colour and shape per decoding, in the order they are given;
# filled on the first file's processor path, hollow on the other (styles()).
SHAPES = [("#1f77b4", "circle"), ("#ff7f0e", "square"), ("#2ca02c", "diamond"), ("#9467bd", "triangle")]
FORK_COLOUR = "#c00"
# The plot's layout, in pixels.
TITLE_Y = 18            # the title's baseline
LEGEND_Y = 37           # the legend's first row of markers' centre
LEGEND_ROW = 18         # a row of the legend, four decodings
ROW = 20                # a sequence's row
LEFT, RIGHT = 130, 40   # the names' column; the margin right of AUC 1
PLOT = 460              # AUC 0 to 1
TOP = 58                # the first row's top below a one-row legend
MARKER_R = 4.5          # a marker's half side
TEXT_DROP = 4           # a label's baseline below the centre of its marker


def load(specs, tracker):
    """[(name, lodo.per_sequence's table)], the sequences in the first's order.
    Two files of one decoding on one processor path (the JSON's "pixels",
    "idct" and "cpu"'s "opencv_avx512") are refused: their ranges would say
    nothing about the decoding."""
    runs, seen, paths = [], {}, []
    for spec in specs:
        name, sep, path = spec.partition("=")
        if not sep or not name or not path:
            sys.exit(f"decodings.py: \"{spec}\" is not NAME=FILE")
        with open(path) as f:
            report = json.load(f)
        if tracker not in report["trackers"]:
            sys.exit(f"decodings.py: {path} has no tracker {tracker} "
                     f"(it has {', '.join(report['trackers'])})")
        # reports of mcvt-bench before it wrote "pixels" and "idct" cannot be checked
        avx512 = report.get("cpu", {}).get("opencv_avx512")
        decoding = (report.get("pixels"), report.get("idct"), avx512)
        if "pixels" in report and decoding in seen:
            path_name = {True: ", OpenCV's AVX-512 on", False: ", OpenCV's AVX-512 off"}.get(avx512, "")
            sys.exit(f"decodings.py: {seen[decoding]} and {name} are both decoded as "
                     f"--pixels {decoding[0]} --idct {decoding[1]}{path_name}")
        seen[decoding] = name
        runs.append((name, per_sequence(report, tracker)))
        paths.append(avx512)
    first = set(runs[0][1])
    for name, table in runs[1:]:
        if set(table) != first:
            sys.exit(f"decodings.py: {name} holds other sequences than {runs[0][0]}")
    return runs, styles(paths)


def styles(paths):
    """A (colour, shape, hollow) per run: the runs of each processor path
    take the shapes in turn, filled on the first run's path and hollow on
    the other. None where a path has more runs than there are shapes."""
    out, taken = [], {}
    for path in paths:
        k = taken.get(path, 0)
        taken[path] = k + 1
        out.append(SHAPES[k] + (path != paths[0],) if k < len(SHAPES) else None)
    return out


def marker(style, x, y):
    """One SVG marker centred on (x, y): a circle, square, diamond or
    triangle, filled or hollow."""
    colour, shape, hollow = style
    r = MARKER_R
    paint = f'fill="white" stroke="{colour}" stroke-width="1.5"' if hollow else f'fill="{colour}"'
    if shape == "circle":
        return f'<circle cx="{x:.1f}" cy="{y:.1f}" r="{r}" {paint}/>'
    if shape == "square":
        return f'<rect x="{x - r:.1f}" y="{y - r:.1f}" width="{2 * r}" height="{2 * r}" {paint}/>'
    if shape == "diamond":
        pts = [(x, y - r - 1), (x + r + 1, y), (x, y + r + 1), (x - r - 1, y)]
    else:
        pts = [(x, y - r - 1), (x + r + 1, y + r), (x - r - 1, y + r)]
    return f'<polygon points="{" ".join(f"{a:.1f},{b:.1f}" for a, b in pts)}" {paint}/>'


def x_of(auc):
    return LEFT + auc * PLOT


def legend_rows(runs):
    return (len(runs) + len(SHAPES) - 1) // len(SHAPES)


def legend(runs, looks):
    """A marker and the name of each decoding, four to a row spread over the
    plot's width."""
    out = []
    per_row = min(len(runs), len(SHAPES))
    for i, (name, _) in enumerate(runs):
        x = LEFT + (i % per_row) * (PLOT // per_row) + 2 * MARKER_R
        y = LEGEND_Y + (i // per_row) * LEGEND_ROW
        out.append(marker(looks[i], x, y))
        out.append(f'<text x="{x + 2 * MARKER_R}" y="{y + TEXT_DROP}">{escape(name)}</text>')
    return out


def axis(top, bottom):
    """Vertical grid lines at AUC 0, 0.2, ..., 1, labelled below the rows."""
    out = []
    for tick in range(6):
        x = x_of(tick / 5)
        out.append(f'<line x1="{x:.1f}" y1="{top - 8}" x2="{x:.1f}" y2="{bottom}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{bottom + 16}" text-anchor="middle">{tick / 5:.1f}</text>')
    return out


def row(runs, looks, seq, y, fork):
    """A sequence's name, a line over the range of its AUCs (red where it
    forks) and a marker per decoding."""
    aucs = [table[seq][AUC] for _, table in runs]
    forked = max(aucs) - min(aucs) > fork
    style = f' fill="{FORK_COLOUR}" font-weight="bold"' if forked else ""
    out = [f'<text x="{LEFT - 8}" y="{y + TEXT_DROP:.1f}" text-anchor="end"{style}>{escape(seq)}</text>',
           f'<line x1="{x_of(min(aucs)):.1f}" y1="{y:.1f}" x2="{x_of(max(aucs)):.1f}" y2="{y:.1f}" '
           f'stroke="{FORK_COLOUR if forked else "#999"}" stroke-width="2"/>']
    for i, auc in enumerate(aucs):
        out.append(marker(looks[i], x_of(auc), y))
    return out


def svg(runs, looks, sequences, fork, tracker):
    top = TOP + LEGEND_ROW * (legend_rows(runs) - 1)
    bottom = top + ROW * len(sequences)
    width, height = LEFT + PLOT + RIGHT, bottom + 30
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{LEFT}" y="{TITLE_Y}" font-size="14">{escape(tracker)}: success AUC per sequence, '
           f'one marker per run</text>']
    out += legend(runs, looks) + axis(top, bottom)
    for i, seq in enumerate(sequences):
        out += row(runs, looks, seq, top + ROW * i + ROW / 2 - TEXT_DROP, fork)
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tracker", default="mcvt")
    ap.add_argument("--fork", type=float, default=0.10, help="AUC range above which a sequence forks")
    ap.add_argument("--svg", help="write the dot plot here")
    ap.add_argument("runs", nargs="+", metavar="NAME=FILE")
    args = ap.parse_args()
    runs, looks = load(args.runs, args.tracker)
    if None in looks:
        sys.exit(f"decodings.py: at most {len(SHAPES)} decodings on each processor path")
    sequences = list(runs[0][1])
    width = max([16] + [len(name) + 2 for name, _ in runs])
    print(f"{'sequence':<16}" + "".join(f"{name:>{width}}" for name, _ in runs) + "     range")
    forks = 0
    for seq in sequences:
        aucs = [table[seq][AUC] for _, table in runs]
        spread = max(aucs) - min(aucs)
        forks += spread > args.fork
        print(f"{seq:<16}" + "".join(f"{a:{width}.3f}" for a in aucs)
              + f"{spread:10.3f}" + ("  fork" if spread > args.fork else ""))
    totals = [weighted(table, sequences, AUC) for _, table in runs]
    print(f"{'all':<16}" + "".join(f"{t:{width}.3f}" for t in totals))
    print(f"{forks} of {len(sequences)} sequences range over more than {args.fork:g} AUC")
    if args.svg:
        with open(args.svg, "w") as f:
            f.write(svg(runs, looks, sequences, args.fork, args.tracker))


if __name__ == "__main__":
    main()
