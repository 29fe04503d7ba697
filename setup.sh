#!/usr/bin/env bash
# setup.sh: from a fresh Debian 12 checkout to a built tree and one tracked
# sequence. Every step skips what is already done, so running it again is
# quick and changes nothing that is in place.
#
#   1. packages  install the missing Debian packages (apt-get; sudo when not root)
#   2. assets    fill assets/ from the shared assets folder, or else download
#                the files pinned in assets.sha256 and check their sha256
#   3. build     meson setup build (only when not configured), ninja -C build
#   4. main job  track a default sequence through the GStreamer pipeline
#                (pipelines/track-sequence.sh: jpegdec ! mcvtbin ! mcvtresults
#                ! mcvtoverlay), draw its boxes and the ground truth onto the
#                frames and a contact sheet (mcvt-annotate) and
#                print where all went
#
# Environment:
#   MCVT_SHARED_DIR  the shared folder with assets/ and data/ (default: ../shared
#                    beside the checkout); passed to meson as -Dshared_dir when set
set -euo pipefail

# A relative MCVT_SHARED_DIR is taken from where setup.sh was started.
[ -n "${MCVT_SHARED_DIR:-}" ] && MCVT_SHARED_DIR=$(realpath -m "$MCVT_SHARED_DIR")
cd "$(dirname "${BASH_SOURCE[0]}")"
root=$(pwd)
shared=${MCVT_SHARED_DIR:-$(realpath -m "$root/../shared")}
assets=$root/assets
manifest=$root/assets.sha256
out=out/main

packages=(meson ninja-build pkg-config gcc g++ libfftw3-dev libjpeg62-turbo-dev libopencv-dev libopencv-contrib-dev
  libglib2.0-dev libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
  gstreamer1.0-tools gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  gstreamer1.0-plugins-bad gstreamer1.0-plugins-ugly gstreamer1.0-libav gstreamer1.0-opencv libgpiod-dev python3
  gobject-introspection libgirepository1.0-dev gir1.2-gstreamer-1.0 gir1.2-gst-plugins-base-1.0
  python3-gi)

say() { echo "setup.sh: $*"; }
die() { echo "setup.sh: error: $*" >&2; exit 1; }
sha() { sha256sum "$1" | cut -d' ' -f1; }

# ------------------------------------------------------------------ packages

. "$root/tools/ensure-packages.sh"

# -------------------------------------------------------------------- assets

# Writes colornames/w2crs.f32 from w2crs.mat: the MATLAB v7.3 (HDF5) dataset
# w2crs is 10 x 32768 float32 as stored; the raw table is its transpose,
# 32768 rows of 10 little-endian float32. Debian's python3 has h5py (pyenv or
# venv interpreters earlier in PATH may not), hence /usr/bin/python3.
derive_w2crs_f32() {  # derive_w2crs_f32 MAT F32
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import sys
import h5py
import numpy as np

src, dst = sys.argv[1], sys.argv[2]
with h5py.File(src, "r") as f:
    table = np.asarray(f["w2crs"], dtype="<f4")
if table.shape != (10, 32768):
    sys.exit(f"{src}: dataset w2crs has shape {table.shape}, expected (10, 32768)")
np.ascontiguousarray(table.T).tofile(dst)
EOF
}

# Moves TMP to DEST when its sha256 is HASH; otherwise removes it and fails.
accept() {  # accept TMP DEST HASH WHAT
  local got
  got=$(sha "$1")
  if [ "$got" != "$3" ]; then
    rm -f "$1"
    problems+=("$4 has sha256 $got, assets.sha256 pins $3")
    return 1
  fi
  mv -f "$1" "$2"
}

place_assets() {
  local hash path src dest entry copy=() fetch=() derive=() absent=()
  local copied=0 fetched=0 made=0 current=0 offline=0 untried=0 rc err
  problems=()
  [ -f "$manifest" ] || die "$manifest is missing"

  # First sort every pinned file into: in place, copy, download, derive, absent.
  while read -r hash path src; do
    [[ -z $hash || $hash == \#* ]] && continue
    dest=$assets/$path
    if [ -f "$dest" ] && [ "$(sha "$dest")" = "$hash" ]; then
      current=$((current + 1))
    elif [ -f "$shared/assets/$path" ]; then
      copy+=("$hash $path")
    elif [[ $src == http* ]]; then
      fetch+=("$hash $path $src")
    elif [[ $src == from:* ]]; then
      derive+=("$hash $path ${src#from:}")
    else
      absent+=("$path")
    fi
  done < "$manifest"

  if [ ${#fetch[@]} -gt 0 ] || [ ${#derive[@]} -gt 0 ]; then
    say "$shared/assets lacks $(( ${#fetch[@]} + ${#derive[@]} )) pinned file(s): getting them from upstream"
    local need=(curl ca-certificates)
    [ ${#derive[@]} -gt 0 ] && need+=(python3-h5py)
    ensure_packages "${need[@]}"
  fi

  for entry in "${copy[@]}"; do
    read -r hash path <<<"$entry"
    mkdir -p "$(dirname "$assets/$path")"
    cp "$shared/assets/$path" "$assets/$path.part" && chmod 644 "$assets/$path.part"
    accept "$assets/$path.part" "$assets/$path" "$hash" "$shared/assets/$path" \
      && copied=$((copied + 1))
  done

  for entry in "${fetch[@]}"; do
    read -r hash path src <<<"$entry"
    if [ $offline -eq 1 ]; then
      untried=$((untried + 1))
      continue
    fi
    mkdir -p "$(dirname "$assets/$path")"
    say "downloading $path"
    rc=0
    err=$(curl -fsSL --retry 2 --connect-timeout 20 --max-time 900 \
      -o "$assets/$path.part" "$src" 2>&1) || rc=$?
    if [ $rc -ne 0 ]; then
      rm -f "$assets/$path.part"
      err=${err##*$'\n'}  # curl repeats its message once per retry
      problems+=("cannot download $src: ${err:-curl exit $rc}")
      # Cannot resolve, cannot connect, timed out, TLS failed: no use trying the rest.
      case $rc in 6|7|28|35) offline=1 ;; esac
      continue
    fi
    accept "$assets/$path.part" "$assets/$path" "$hash" "$src" && fetched=$((fetched + 1))
  done

  [ $untried -eq 0 ] || problems+=("$untried more file(s) not tried: the network is unreachable")

  for entry in "${derive[@]}"; do
    read -r hash path src <<<"$entry"
    if [ "$path" != colornames/w2crs.f32 ] || [ "$src" != colornames/w2crs.mat ]; then
      problems+=("$path: setup.sh does not know how to make it from $src")
    elif [ ! -f "$assets/$src" ]; then
      problems+=("$path not made: its source $src is missing")
    elif err=$(derive_w2crs_f32 "$assets/$src" "$assets/$path.part" 2>&1); then
      accept "$assets/$path.part" "$assets/$path" "$hash" "$path (made from $src)" \
        && made=$((made + 1))
    else
      rm -f "$assets/$path.part"
      problems+=("cannot make $path from $src: $err")
    fi
  done

  say "assets in $assets: $current in place, $copied copied from $shared/assets, $fetched downloaded, $made derived"
  for path in "${absent[@]}"; do
    say "warning: $path has no upstream copy and $shared/assets lacks it; only the Siamese models on OpenCV 4.6 need it"
  done
  if [ ${#problems[@]} -gt 0 ]; then
    printf 'setup.sh: error: %s\n' "${problems[@]}" >&2
    die "assets are incomplete; put the shared folder at $shared (or set MCVT_SHARED_DIR) or allow downloads from the URLs in assets.sha256"
  fi
}

# --------------------------------------------------------------------- build

build_tree() {
  # shared_dir follows MCVT_SHARED_DIR; unset, it is meson's default ('', which
  # meson.build takes as ../shared).
  local want=${MCVT_SHARED_DIR:-} now
  if [ ! -f build/build.ninja ]; then
    if [ -f build/meson-private/coredata.dat ]; then
      meson setup --reconfigure build "-Dshared_dir=$want"
    else
      meson setup build "-Dshared_dir=$want"
    fi
  else
    now=$(/usr/bin/python3 -c 'import json, sys
print(next(o["value"] for o in json.load(open(sys.argv[1])) if o["name"] == "shared_dir"))' \
      build/meson-info/intro-buildoptions.json 2>/dev/null || echo '?')
    [ "$now" = "$want" ] || meson configure build "-Dshared_dir=$want"
  fi
  # ninja re-runs meson by itself when a meson.build changed.
  ninja -C build
}

# ------------------------------------------------------------------ main job

main_job() {
  local seq name boxes synth=build/tools/synth/mcvt-synth-sequence
  seq=$shared/data/UAV123_10fps/boat5
  if [ ! -d "$seq/img" ] || [ ! -f "$seq/groundtruth_rect.txt" ]; then
    seq=out/synth/synthetic
    say "no $shared/data/UAV123_10fps/boat5: using the synthetic sequence $seq"
    # Made again only when the generator was rebuilt since.
    if [ ! "$seq/groundtruth_rect.txt" -nt "$synth" ]; then
      "$synth" "$seq"
    fi
  fi
  name=$(basename "$seq")

  rm -rf "$out"
  mkdir -p "$out"
  say "tracking $seq through the GStreamer pipeline"
  MCVT_BUILD_DIR=build pipelines/track-sequence.sh --tracker mcvt --overlay "$out/overlay" \
    "$seq" "$out/pipeline"
  boxes=$out/pipeline/results.txt
  [ -s "$boxes" ] || die "the pipeline wrote no $boxes"
  build/tools/annotate/mcvt-annotate --groundtruth --sheet "$out/$name-sheet.png" \
    "$seq" "$boxes" "$out/frames"
  echo
  say "tracked $name ($(wc -l < "$boxes") frames) with the mcvt GStreamer elements:"
  echo "  boxes (x,y,w,h per frame)    $boxes"
  echo "  state per frame (JSON)       $out/pipeline/results.jsonl"
  echo "  frames drawn by mcvtoverlay  $out/overlay/"
  echo "  annotated frames             $out/frames/ (tracker magenta, ground truth green)"
  echo "  contact sheet                $out/$name-sheet.png"
}

ensure_packages "${packages[@]}"
place_assets
build_tree
main_job
say "done in ${SECONDS}s; next: meson test -C build --print-errorlogs"
