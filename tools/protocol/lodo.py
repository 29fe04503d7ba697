#!/usr/bin/env python3
"""Leave-one-dataset-out choice of one MCVT parameter (docs/protocol.md).

For every candidate value the benchmark is run once per decoding (bgr, i420;
with --other-idct also each with the other inverse DCT, a grey level off)
over all of ../shared/data. For each dataset D, the value is chosen on the
other datasets (the best frame-weighted AUC, the decodings averaged) and
scored on D alone, where it was not chosen. With --cpu-paths every decoding
also runs with OpenCV's AVX-512 kernels turned off (OPENCV_CPU_DISABLE), on
a processor that has them: the network's float rounding then changes, as
on another machine. A sequence whose result turns on a decoder's (or a
processor's) rounding weighs in by its mean over the runs, not by the one
it happened to get. --starts 0,0.5 adds every run from the middle of each
sequence (OTB's TRE), where a fork of the first half does not weigh. The held-out scores of all folds
together say what the choosing does on footage it did not see; a value is
kept only when that beats the current default's score on the same frames.

  tools/protocol/lodo.py --bench build/tools/mcvt-bench --data ../shared/data \\
      --param network_interval --values 1,2,3 --default 2 --other-idct --cpu-paths --out out/lodo

Runs that already have their JSON in --out are read, not run again.
"""
import argparse
import json
import os
import subprocess
import sys

# A decoding's name in the JSON files' names, and its mcvt-bench options.
DECODINGS = {"bgr": ["--pixels", "bgr"], "i420": ["--pixels", "i420"]}
OTHER_IDCT = {"bgr-fast-idct": ["--pixels", "bgr", "--idct", "fast"],
              "i420-slow-idct": ["--pixels", "i420", "--idct", "slow"]}
# The second processor path of --cpu-paths: its suffix in the JSON files'
# names, and the environment of its runs. OpenCV 4.6 dispatches its
# convolutions and matrix products to AVX-512 where the processor has it,
# and to AVX2 otherwise; each rounds differently (docs/protocol.md).
NO_AVX512 = ("no-avx512", {"OPENCV_CPU_DISABLE": "AVX512-SKX"})


def has_avx512():
    try:
        with open("/proc/cpuinfo") as f:
            return any(line.startswith("flags") and "avx512f" in line.split() for line in f)
    except OSError:
        return False


def with_starts(runs, starts):
    """Each run also from every later start of --starts (mcvt-bench --start)."""
    out = dict(runs)
    for start in starts:
        if start != "0":
            out.update({f"{d}-start{start}": (o + ["--start", start], env) for d, (o, env) in runs.items()})
    return out


def with_cpu_paths(runs):
    """Each run also on the second processor path (NO_AVX512)."""
    suffix, env = NO_AVX512
    return dict(runs, **{f"{d}-{suffix}": (o, dict(e, **env)) for d, (o, e) in runs.items()})


def run_bench(args, value, decoding, options, env=None):
    path = os.path.join(args.out, f"{args.param}={value}-{decoding}.json")
    if not os.path.exists(path):
        cmd = [args.bench, "-t", args.tracker] + options + ["--json", path,
               "--param", f"{args.param}={value}"]
        for extra in args.fixed:
            cmd += ["--param", extra]
        cmd.append(args.data)
        print("running:", " ".join(cmd), file=sys.stderr, flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL,
                       env=dict(os.environ, **(env or {})))
    with open(path) as f:
        return json.load(f)


# The fields of a per_sequence() row.
DATASET, FRAMES, AUC, P20 = range(4)


def per_sequence(report, tracker):
    """{sequence: (dataset, scored frames, auc, p20)}"""
    out = {}
    for name, seq in report["sequences"].items():
        dataset = os.path.basename(os.path.dirname(os.path.normpath(seq["path"])))
        cell = report["trackers"][tracker]["sequences"][name]
        out[name] = (dataset, cell["scored_frames"], cell["auc"], cell["p20"])
    return out


# A sequence whose AUC ranges over more than this across the runs of one
# value forks: its result turns on rounding (issue 11's bar counts the
# sequences that move by more than this between bgr and i420).
FORK = 0.10


def forked(tables, value, runs, names):
    """The sequences of names whose AUC ranges over more than FORK across runs."""
    return [n for n in names
            if max(tables[(value, d)][n][AUC] for d in runs) - min(tables[(value, d)][n][AUC] for d in runs) > FORK]


def print_forks(args, tables, values, runs, names):
    print(f"\nforks per value (sequences whose AUC ranges over more than {FORK} across the runs;"
          " the bar's count: more than that apart between bgr and i420):")
    for v in values:
        # a later start scores other frames: forks are counted on the runs from frame 1
        forks = forked(tables, v, [d for d in runs if "-start" not in d], names)
        splits = []
        for suffix in [""] + ([f"-{NO_AVX512[0]}"] if args.cpu_paths else []):
            bgr, i420 = f"bgr{suffix}", f"i420{suffix}"
            moved = [n for n in names if abs(tables[(v, bgr)][n][AUC] - tables[(v, i420)][n][AUC]) > FORK]
            splits.append(f"{bgr}/{i420} {len(moved)}")
        print(f"  {args.param}={v:<8} {len(forks)} ({', '.join(forks) or '-'}); {'; '.join(splits)}")


def weighted(table, names, field):
    frames = sum(table[n][FRAMES] for n in names)
    return sum(table[n][FRAMES] * table[n][field] for n in names) / frames if frames else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--tracker", default="mcvt")
    ap.add_argument("--param", required=True)
    ap.add_argument("--values", required=True, help="comma-separated candidates, fixed before the run")
    ap.add_argument("--default", required=True, help="the value in the code now")
    ap.add_argument("--fixed", action="append", default=[], help="NAME=VALUE set on every run")
    ap.add_argument("--other-idct", action="store_true",
                    help="also decode with the other inverse DCT (four decodings)")
    ap.add_argument("--cpu-paths", action="store_true",
                    help="also run every decoding with OpenCV's AVX-512 kernels off "
                         "(a processor that has AVX-512 only)")
    ap.add_argument("--starts", default="0",
                    help="comma-separated fractions each run also starts at (mcvt-bench --start; "
                         "OTB's TRE segments), 0 being the first frame; e.g. 0,0.5")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    if args.cpu_paths and not has_avx512():
        ap.error("--cpu-paths: this processor has no AVX-512, so both paths would be AVX2's")
    decodings = dict(DECODINGS, **(OTHER_IDCT if args.other_idct else {}))
    # {run name: (mcvt-bench options, environment)}
    runs = {d: (o, {}) for d, o in decodings.items()}
    if args.cpu_paths:
        runs = with_cpu_paths(runs)
    starts = args.starts.split(",")
    if "0" not in starts:
        ap.error("--starts must hold 0, the runs from the first frame (the benchmark's own)")
    runs = with_starts(runs, starts)
    os.makedirs(args.out, exist_ok=True)

    values = args.values.split(",")
    if args.default not in values:
        values.append(args.default)
    tables = {(v, d): per_sequence(run_bench(args, v, d, o, env), args.tracker)
              for v in values for d, (o, env) in runs.items()}
    any_table = tables[(values[0], "bgr")]
    datasets = sorted({row[DATASET] for row in any_table.values()})
    names_of = {D: [n for n, row in any_table.items() if row[DATASET] == D] for D in datasets}
    everything = list(any_table)

    def score(v, names, field=AUC):
        return sum(weighted(tables[(v, d)], names, field) for d in runs) / len(runs)

    def best(names):
        # On a tie (a value that moves none of these sequences) the default
        # stays, whatever the order of --values.
        return max(values, key=lambda v: (score(v, names), v == args.default))

    print(f"parameter {args.param}, candidates {','.join(values)}, default {args.default}")
    print(f"frame-weighted AUC, mean of {', '.join(runs)}; per value over all datasets:")
    for v in values:
        parts = "  ".join(f"{d} {weighted(tables[(v, d)], everything, AUC):.3f}/{weighted(tables[(v, d)], everything, P20):.3f}"
                          for d in runs)
        print(f"  {args.param}={v:<8} AUC {score(v, everything):.3f}   (AUC/P@20 {parts})")

    print_forks(args, tables, values, runs, everything)

    print("\nper dataset (AUC, mean of the decodings):")
    print("  " + " " * 16 + "".join(f"{v:>9}" for v in values))
    for D in datasets:
        print(f"  {D:<16}" + "".join(f"{score(v, names_of[D]):9.3f}" for v in values))

    print("\nfold (held out)   chosen on the rest   held-out AUC chosen / default")
    held_chosen, held_default = {d: [] for d in runs}, {d: [] for d in runs}
    for D in datasets:
        rest = [n for n in everything if n not in names_of[D]]
        chosen = best(rest)
        print(f"  {D:<16} {args.param}={chosen:<12} {score(chosen, names_of[D]):.3f} / {score(args.default, names_of[D]):.3f}")
        for d in runs:
            for n in names_of[D]:
                held_chosen[d].append(tables[(chosen, d)][n])
                held_default[d].append(tables[(args.default, d)][n])

    def pooled(rows):
        frames = sum(r[FRAMES] for r in rows)
        return sum(r[FRAMES] * r[AUC] for r in rows) / frames

    lodo = sum(pooled(held_chosen[d]) for d in runs) / len(runs)
    base = sum(pooled(held_default[d]) for d in runs) / len(runs)
    final = best(everything)
    print(f"\nheld-out AUC of the choosing: {lodo:.3f} "
          f"({', '.join(f'{d} {pooled(held_chosen[d]):.3f}' for d in runs)}); "
          f"default {args.default}: {base:.3f}")
    print(f"best on all 16: {args.param}={final}; "
          + ("keep the change" if lodo > base and final != args.default else "keep the default"))


if __name__ == "__main__":
    main()
