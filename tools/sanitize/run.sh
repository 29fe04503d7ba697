#!/usr/bin/env bash
# tools/sanitize/run.sh asan|tsan [TEST...]: builds the project with a
# sanitizer in a build folder of its own and runs tests under it
# (docs/robustness.md, "Sanitizers").
#
#   asan  build-asan, -Db_sanitize=address,undefined (UBSan halting on the
#         first report); runs the whole test suite, or the TESTs named,
#         through the meson test setup 'asan'
#   tsan  build-tsan, -Db_sanitize=thread; runs the threaded plugin tests
#         (mcvtstages mcvttrack launch-lines sync-seek), or the TESTs named,
#         through the setup 'tsan'
#
# The setups (tools/sanitize/meson.build) preload the sanitizer runtime into
# the programs the tests start and point it at the suppression files beside
# this script. Run ./setup.sh once first: the tests need assets/.
#
# Environment: MCVT_SHARED_DIR as for setup.sh; MCVT_SANITIZE_JOBS, ninja's
# -j (default 2).
set -euo pipefail
[ -n "${MCVT_SHARED_DIR:-}" ] && MCVT_SHARED_DIR=$(realpath -m "$MCVT_SHARED_DIR")
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

die() { echo "run.sh: error: $*" >&2; exit 1; }
usage() { echo "usage: tools/sanitize/run.sh asan|tsan [TEST...]" >&2; exit 2; }

kind=${1:-}
[ $# -gt 0 ] && shift
case $kind in
  asan)
    dir=build-asan
    opts=(-Db_sanitize=address,undefined -Db_lundef=false
      -Dc_args=-fno-sanitize-recover=all -Dcpp_args=-fno-sanitize-recover=all)
    tests=("$@")
    ;;
  tsan)
    dir=build-tsan
    opts=(-Db_sanitize=thread -Db_lundef=false)
    if [ $# -gt 0 ]; then tests=("$@"); else tests=(mcvtstages mcvttrack launch-lines sync-seek); fi
    ;;
  *) usage ;;
esac
[ -f assets/colornames/w2crs.f32 ] || die "assets/ is not filled: run ./setup.sh first"

start=$SECONDS
# -O2 -g: stacks with line numbers, assertions on.
opts+=(-Dbuildtype=debugoptimized "-Dshared_dir=${MCVT_SHARED_DIR:-}")
if [ -f "$dir/build.ninja" ]; then
  meson configure "$dir" "${opts[@]}"
else
  meson setup "$dir" "${opts[@]}"
fi
# The build runs instrumented programs of its own (the introspection
# scanner's dumper); their leaks at exit are not what is tested.
ASAN_OPTIONS=detect_leaks=0 ninja -C "$dir" -j "${MCVT_SANITIZE_JOBS:-2}"
built=$SECONDS

rc=0
meson test -C "$dir" --setup "$kind" --print-errorlogs --num-processes 2 "${tests[@]}" || rc=$?
echo "run.sh: $kind: build $((built - start)) s, tests $((SECONDS - built)) s," \
  "$( [ $rc -eq 0 ] && echo passed || echo "FAILED (meson test exit $rc)")"
exit $rc
