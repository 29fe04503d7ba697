#!/bin/bash
# Builds the libFuzzer targets (-Dfuzzing=true, clang) and runs each for
# SECONDS seconds (default 60) on seed corpora made at run time from the
# shared data (docs/robustness.md, Fuzzing). Nothing of the shared data is
# kept in the repository: the seeds are copied into a temporary folder.
#
#   fuzz/run.sh [SECONDS] [TARGET...]
#
# Environment: SHARED_DIR (default ../shared beside the checkout),
# BUILD_DIR (default build-fuzz in the checkout), WORK_DIR (where corpora,
# logs and crash inputs go; default a new folder under $TMPDIR, kept),
# JOBS (ninja -j, default 1), FUZZ_TMPDIR (where the targets write their
# temporary input files; default WORK_DIR, e.g. /dev/shm to spare the disk).
#
# Prints per target the executions, the coverage and whether it found
# anything; exits 1 if any target crashed (its input is left in WORK_DIR).
set -u -o pipefail

SRC_DIR=$(cd "$(dirname "$0")/.." && pwd)
SECONDS_PER_TARGET=${1:-60}
shift || true
SHARED_DIR=${SHARED_DIR:-$SRC_DIR/../shared}
BUILD_DIR=${BUILD_DIR:-$SRC_DIR/build-fuzz}
JOBS=${JOBS:-1}
ALL_TARGETS=(fuzz-init-box fuzz-boxfile fuzz-colornames fuzz-patch fuzz-init-routes
  fuzz-gpio-pair fuzz-sequence fuzz-jpeg fuzz-siamese-load)
if [ $# -gt 0 ]; then TARGETS=("$@"); else TARGETS=("${ALL_TARGETS[@]}"); fi

WORK_DIR=${WORK_DIR:-$(mktemp -d "${TMPDIR:-/tmp}/mcvt-fuzz.XXXXXX")}
mkdir -p "$WORK_DIR"
echo "fuzz: work folder $WORK_DIR, $SECONDS_PER_TARGET s a target"

# ------------------------------------------------------------------ build
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  CC=clang CXX=clang++ meson setup "$BUILD_DIR" "$SRC_DIR" -Dfuzzing=true \
      > "$WORK_DIR/setup.log" 2>&1 \
    || { cat "$WORK_DIR/setup.log"; echo "fuzz: meson setup failed" >&2; exit 2; }
fi
ninja -C "$BUILD_DIR" -j "$JOBS" "${TARGETS[@]/#/fuzz/}" > "$WORK_DIR/build.log" 2>&1 \
  || { tail -30 "$WORK_DIR/build.log"; echo "fuzz: build failed" >&2; exit 2; }

# ------------------------------------------------------------ seed corpora
# A few ground-truth files of each dataset (the box files), their first
# lines (the init boxes), and the first 4 KB of the Colour-Names table.
seed () { mkdir -p "$WORK_DIR/corpus/$1"; }
for t in "${ALL_TARGETS[@]}"; do seed "$t"; done
n=0
while IFS= read -r gt; do
  n=$((n + 1))
  name=$(echo "${gt#"$SHARED_DIR"/data/}" | tr '/' '_')
  # box files: the first 50 lines keep the seeds small
  head -n 50 "$gt" > "$WORK_DIR/corpus/fuzz-boxfile/$name"
  # init box: the first line, without its line end
  head -n 1 "$gt" | tr -d '\r\n' > "$WORK_DIR/corpus/fuzz-init-box/$name"
  # a sequence folder (fuzz-sequence.c): five frame names, five boxes,
  # attributes.txt when there is one (bit 7 of the first byte)
  seq=$(dirname "$gt")
  attributes=$([ -f "$seq/attributes.txt" ] && echo 1 || echo 0)
  { printf "\\x$(printf %02x $((5 + 128 * attributes - 1)))"
    ls "$seq/img" | head -n 5
    head -n 5 "$gt"; printf '\000'
    [ "$attributes" = 1 ] && cat "$seq/attributes.txt"; } > "$WORK_DIR/corpus/fuzz-sequence/$name"
  # a frame under 64 KB, whole and cut after 2 KB, as BGR and as I420
  frame=$(ls "$seq/img"/* | head -n 1)
  if [ "$(stat -c %s "$frame")" -lt 65536 ]; then
    { printf '\000'; cat "$frame"; } > "$WORK_DIR/corpus/fuzz-jpeg/$name-bgr"
    { printf '\001'; cat "$frame"; } > "$WORK_DIR/corpus/fuzz-jpeg/$name-i420"
    { printf '\000'; head -c 2048 "$frame"; } > "$WORK_DIR/corpus/fuzz-jpeg/$name-cut"
  fi
done < <(for d in "$SHARED_DIR"/data/*/; do
           find "$d" -name groundtruth_rect.txt 2>/dev/null | sort | head -n 3
         done)
table="$SHARED_DIR/assets/colornames/w2crs.f32"
if [ -f "$table" ]; then
  head -c 4096 "$table" > "$WORK_DIR/corpus/fuzz-colornames/w2crs-head"      # the file as it is
  { printf '\001\000'; head -c 4096 "$table"; } > "$WORK_DIR/corpus/fuzz-colornames/w2crs-tiled"
fi
# The v2 networks as they are, as backbone (first byte 0) and head (1).
models="$SHARED_DIR/assets/models/nanotrackv2"
if [ -f "$models/nanotrack_backbone_sim.onnx" ]; then
  { printf '\000'; cat "$models/nanotrack_backbone_sim.onnx"; } > "$WORK_DIR/corpus/fuzz-siamese-load/backbone"
  { printf '\001'; cat "$models/nanotrack_head_sim_ocv46.onnx"; } > "$WORK_DIR/corpus/fuzz-siamese-load/head"
fi
# The init routes (fuzz-init-routes.c): policy, IoU, state, ROI count,
# track id, track box, frame size, then the ROI metas and the event text.
# One seed per policy, with two ROI metas (one of the init type) and an
# mcvt-init event for track 0; one with no event.
event='mcvt-init, x=(double)10, y=(double)20, w=(double)30, h=(double)40, track-id=(uint)0'
rois='\x00\x0a\x00\x00\x00\x14\x00\x00\x00\x1e\x00\x00\x00\x28\x00\x00\x00\x01\x00\x00\x00'
rois="$rois\\x01\\x05\\x00\\x00\\x00\\x05\\x00\\x00\\x00\\x0a\\x00\\x00\\x00\\x0a\\x00\\x00\\x00\\x02\\x00\\x00\\x00"
for p in 0 1 2; do
  head="\\x0$p\\x80\\x01\\x02\\x00\\x0a\\x00\\x14\\x00\\x1e\\x00\\x28\\x00\\x40\\x01\\xf0\\x00"
  printf "$head$rois" > "$WORK_DIR/corpus/fuzz-init-routes/roi-policy-$p"
  { printf "$head$rois"; printf '%s' "$event"; } > "$WORK_DIR/corpus/fuzz-init-routes/event-policy-$p"
done
# mcvtgpio's trigger-box-size and trigger-box-centre, as documented.
printf '64,64' > "$WORK_DIR/corpus/fuzz-gpio-pair/size"
printf ' 0.5 , 0.5 ' > "$WORK_DIR/corpus/fuzz-gpio-pair/centre"
# mcvt_sample_patch takes no file: a handful of hand-made inputs, one per
# format, sampling a 16x16 patch of a 64x48 frame around its centre.
for f in 0 1 2 3 4 5 6 7 8; do
  printf "\\x$(printf %02x $f)\\x3f\\x00\\x2f\\x00\\x00\\x00\\x0f\\x0f\\x00\\x00\\x20\\x00\\x00\\x00\\x18\\x00\\x00\\x00\\x10\\x00\\x00\\x00\\x10\\x00\\x00" \
    > "$WORK_DIR/corpus/fuzz-patch/format-$f"
done
echo "fuzz: seeds from $SHARED_DIR: $n ground-truth files," \
  "$([ -f "$table" ] && echo "the Colour-Names table's first 4 KB" || echo "no Colour-Names table")"

# ------------------------------------------------------------------- run
status=0
printf '%-18s %12s %8s %8s  %s\n' target executions cov corpus result
for t in "${TARGETS[@]}"; do
  mkdir -p "$WORK_DIR/artifacts/$t"
  # LeakSanitizer: GLib's by-design leaks (fuzz/lsan.supp) are matched on
  # their whole stack, which only the slow unwinder gives through the
  # uninstrumented libglib; only the GStreamer target needs it.
  asan=detect_leaks=1
  [ "$t" = fuzz-init-routes ] && asan=$asan:fast_unwind_on_malloc=0
  ( cd "$WORK_DIR" && TMPDIR="${FUZZ_TMPDIR:-$WORK_DIR}" ASAN_OPTIONS=$asan \
      LSAN_OPTIONS=suppressions="$SRC_DIR/fuzz/lsan.supp" MCVT_ASSETS_DIR="$SHARED_DIR/assets" \
      "$BUILD_DIR/fuzz/$t" -max_total_time="$SECONDS_PER_TARGET" \
      -print_final_stats=1 -artifact_prefix="$WORK_DIR/artifacts/$t/" \
      "$WORK_DIR/corpus/$t" > "$WORK_DIR/$t.log" 2>&1 )
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$WORK_DIR/$t.log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$WORK_DIR/$t.log" | tail -1)
  cov=$(echo "$last" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
  corp=$(echo "$last" | sed -n 's/.* corp: \([0-9]*\)\/.*/\1/p')
  if [ $rc -eq 0 ]; then
    result="nothing found"
  else
    status=1
    crash=$(ls "$WORK_DIR/artifacts/$t/" 2>/dev/null | head -1)
    why=$(grep -m1 -E 'check failed|runtime error|ERROR: (AddressSanitizer|libFuzzer)' "$WORK_DIR/$t.log")
    result="FOUND (exit $rc): $why; input $WORK_DIR/artifacts/$t/$crash"
  fi
  printf '%-18s %12s %8s %8s  %s\n' "$t" "${execs:-?}" "${cov:-?}" "${corp:-?}" "$result"
done
echo "fuzz: logs in $WORK_DIR"
exit $status
