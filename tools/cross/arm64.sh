#!/usr/bin/env bash
# tools/cross/arm64.sh [TEST...]: cross-builds the library, the plugin, the
# tools and the tests for aarch64 (arm64) on a Debian 12 x86-64 machine and
# runs the tests under qemu-aarch64 (docs/design.md, "Building for arm64").
#
#   1. packages  install the missing host packages (Debian's aarch64 cross
#                compiler, qemu-user, mmdebstrap; apt-get, sudo when not root)
#   2. sysroot   a Debian 12 arm64 tree of the project's -dev packages and
#                the GStreamer plugins the tests use, only unpacked
#                (mmdebstrap --variant=extract: no package scripts, no
#                emulation), in the cache folder; made again only when the
#                package list below changes
#   3. build     meson setup build-aarch64 with tools/cross/aarch64-debian12.ini
#                (only when not configured), ninja; prints `file` of
#                libmcvt and the plugin
#   4. tests     meson test --setup qemu: the suites 'unit' and 'plugins'
#                but for the two Python tests (below), or the TESTs named.
#                The test programs run through the cross file's exe_wrapper
#                (qemu-aarch64 -L SYSROOT); the test scripts' gst-launch-1.0
#                and gst-inspect-1.0 are the sysroot's, through qemu too
#                (tools/cross/bin/, put first in PATH by the setup).
#
# Left out, with why: tools-synth-annotate, tools-copies and the suites
# 'pipelines' and 'bench' (their scripts start the built tools,
# mcvt-synth-sequence, mcvt-occlude-sequence, mcvt-scale-sequence,
# mcvt-annotate, mcvt-bench, themselves, and the kernel runs an arm64
# program only with qemu registered in binfmt_misc, a change to the whole
# machine that this script does not make; 'pipelines' is also the whole of
# ../shared/data at qemu's speed); read-meta-python and sync-seek (the
# build machine's python3 and PyGObject load its own, x86-64 GStreamer,
# which cannot load an arm64 plugin); 'install' (it runs the build
# machine's gst-inspect-1.0 and python3 on the staged copy).
#
# Environment: MCVT_SHARED_DIR as for setup.sh; MCVT_CROSS_CACHE, where the
# sysroot goes (default out/cross/aarch64, git-ignored); MCVT_CROSS_MIRROR,
# the Debian mirror (default http://deb.debian.org/debian); MCVT_CROSS_JOBS,
# ninja's -j (default: all cores).
set -euo pipefail
[ -n "${MCVT_SHARED_DIR:-}" ] && MCVT_SHARED_DIR=$(realpath -m "$MCVT_SHARED_DIR")
[ -n "${MCVT_CROSS_CACHE:-}" ] && MCVT_CROSS_CACHE=$(realpath -m "$MCVT_CROSS_CACHE")
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root=$(pwd)
cache=${MCVT_CROSS_CACHE:-$root/out/cross/aarch64}
sysroot=$cache/sysroot
mirror=${MCVT_CROSS_MIRROR:-http://deb.debian.org/debian}
dir=build-aarch64

host_packages=(meson ninja-build pkg-config gcc-aarch64-linux-gnu g++-aarch64-linux-gnu
  qemu-user mmdebstrap file)
# What the build links and what the tests run, as arm64 packages: setup.sh's
# list without the build tools.
sysroot_packages=(libc6-dev libstdc++-12-dev libfftw3-dev libjpeg62-turbo-dev
  libopencv-dev libopencv-contrib-dev libglib2.0-dev libgstreamer1.0-dev
  libgstreamer-plugins-base1.0-dev libgirepository1.0-dev libgpiod-dev
  gstreamer1.0-tools gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  gstreamer1.0-plugins-bad gstreamer1.0-plugins-ugly gstreamer1.0-opencv)

say() { echo "arm64.sh: $*"; }
die() { echo "arm64.sh: error: $*" >&2; exit 1; }

# ------------------------------------------------------------------ packages

. tools/ensure-packages.sh

# ------------------------------------------------------------------- sysroot

# The packages are only unpacked: a sysroot needs their files, not their
# maintainer scripts, so no arm64 program runs and no binfmt_misc is
# needed. The host's own packages are not touched (no dpkg
# --add-architecture).
make_sysroot() {
  local stamp=$cache/sysroot.packages want l t
  want=$(printf '%s\n' bookworm "$mirror" "${sysroot_packages[@]}")
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    say "sysroot $sysroot is in place"
    return 0
  fi
  say "making the arm64 sysroot $sysroot from $mirror"
  rm -rf "$sysroot" "$stamp"
  mkdir -p "$cache"
  local IFS=,
  mmdebstrap --variant=extract --architectures=arm64 --include="${sysroot_packages[*]}" \
    bookworm "$sysroot" "$mirror" || die "mmdebstrap failed"
  unset IFS
  # Absolute symlinks (libm.so -> /lib/aarch64-linux-gnu/libm.so.6) would
  # point into the build machine's tree for the linker and for qemu: make
  # them relative, inside the sysroot.
  while IFS= read -r -d '' l; do
    t=$(readlink "$l")
    case $t in /dev/*|/proc/*) continue ;; esac
    ln -sfn "$(realpath -m -s --relative-to="$(dirname "$l")" "$sysroot$t")" "$l"
  done < <(find "$sysroot/lib" "$sysroot/usr/lib" -type l -lname '/*' -print0)
  # Debian points libblas.so.3 and liblapack.so.3 at a provider through
  # update-alternatives, in package scripts that did not run: link the one
  # unpacked (the reference BLAS and LAPACK that OpenCV pulls in).
  for l in blas/libblas.so.3 lapack/liblapack.so.3; do
    [ -e "$sysroot/usr/lib/aarch64-linux-gnu/$l" ] || die "the sysroot has no $l"
    ln -sfn "$l" "$sysroot/usr/lib/aarch64-linux-gnu/${l#*/}"
  done
  printf '%s\n' "$want" > "$stamp"
}

# --------------------------------------------------------------------- build

build_tree() {
  local paths=$cache/paths.ini
  # The constants the cross file is written against.
  printf "[constants]\nsysroot = '%s'\ncross = '%s'\n" "$sysroot" "$root/tools/cross" > "$paths.new"
  cmp -s "$paths.new" "$paths" && rm "$paths.new" || mv "$paths.new" "$paths"
  if [ ! -f "$dir/build.ninja" ]; then
    meson setup "$dir" --cross-file "$paths" --cross-file tools/cross/aarch64-debian12.ini \
      "-Dshared_dir=${MCVT_SHARED_DIR:-}"
  fi
  ninja -C "$dir" ${MCVT_CROSS_JOBS:+-j "$MCVT_CROSS_JOBS"}
  file -L "$dir/lib/libmcvt.so" "$dir/plugins/libgstmcvt.so" "$dir/plugins/libgstmcvtmeta-1.0.so"
  file -L "$dir/lib/libmcvt.so" "$dir/plugins/libgstmcvt.so" | grep -qv 'ARM aarch64' \
    && die "not aarch64 binaries"
  return 0
}

# --------------------------------------------------------------------- tests

run_tests() {
  local tests=("$@")
  if [ ${#tests[@]} -eq 0 ]; then
    mapfile -t tests < <(meson test -C "$dir" --list --suite unit --suite plugins 2>/dev/null \
      | sed -n 's/^mcvt:[a-z]* \/ //p' | grep -vx -e tools-synth-annotate -e tools-copies -e read-meta-python -e sync-seek)
  fi
  say "under qemu-aarch64: ${tests[*]}"
  # Some tests write fixed names into the temporary folder: a folder of this
  # run's own keeps a run of the same tests on the build machine, at the
  # same time, out of their way.
  local tmp rc=0
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/mcvt-arm64.XXXXXX")
  TMPDIR=$tmp meson test -C "$dir" --setup qemu --print-errorlogs --num-processes "$(nproc)" \
    "${tests[@]}" || rc=$?
  rm -rf "$tmp"
  return $rc
}

[ -f assets/colornames/w2crs.f32 ] || die "assets/ is not filled: run ./setup.sh first"
start=$SECONDS
ensure_packages "${host_packages[@]}"
make_sysroot
ready=$SECONDS
build_tree
built=$SECONDS
rc=0
run_tests "$@" || rc=$?
echo "arm64.sh: packages and sysroot $((ready - start)) s, build $((built - ready)) s," \
  "tests $((SECONDS - built)) s, $( [ $rc -eq 0 ] && echo passed || echo "FAILED (meson test exit $rc)")"
exit $rc
