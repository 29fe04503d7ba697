#!/usr/bin/env bash
# mcvt-fetch-models: puts the Siamese models into the folder the installed
# mcvt library loads them from (@INSTALLED_ASSETS_DIR@/models). They are
# not installed with the library because they are not ours to redistribute.
#
#   mcvt-fetch-models [--from DIR] [DEST]
#
# DEST (default @INSTALLED_ASSETS_DIR@) must hold assets.sha256, which meson
# install puts there: it pins each file's sha256 and its upstream URL. With
# --from DIR, every models/ file is copied from DIR/models (a folder laid
# out like assets/, e.g. the project's ../shared/assets) and DIR must have
# them all. Without it they are downloaded from the pinned URLs; the
# *_ocv46.onnx rewrites, which OpenCV 4.6 needs, have none and are then
# reported as missing. Every file is checked against its sha256 before it
# takes the place of the old one; files already in place are left alone.
# After a DESTDIR install, name the staged folder as DEST.
set -euo pipefail

usage() { echo "usage: mcvt-fetch-models [--from DIR] [DEST]" >&2; exit 2; }
die() { echo "mcvt-fetch-models: error: $*" >&2; exit 1; }
say() { echo "mcvt-fetch-models: $*"; }
sha() { sha256sum "$1" | cut -d' ' -f1; }

from=
while [ $# -gt 0 ]; do
  case $1 in
    --from) [ $# -ge 2 ] || usage; from=$2; shift 2 ;;
    --from=*) from=${1#--from=}; shift ;;
    -h|--help) usage ;;
    -*) usage ;;
    *) break ;;
  esac
done
[ $# -le 1 ] || usage
dest=${1:-@INSTALLED_ASSETS_DIR@}
manifest=$dest/assets.sha256
[ -f "$manifest" ] || die "$manifest is missing: is $dest the installed mcvt data folder?"
[ -z "$from" ] || [ -d "$from/models" ] || die "$from/models is not a folder"
[ -n "$from" ] || command -v curl >/dev/null || die "downloading needs curl (or give --from DIR)"

current=0 placed=0 problems=()
while read -r hash path src; do
  [[ -z $hash || $hash == \#* || $path != models/* ]] && continue
  target=$dest/$path
  if [ -f "$target" ] && [ "$(sha "$target")" = "$hash" ]; then
    current=$((current + 1))
    continue
  fi
  mkdir -p "$(dirname "$target")"
  if [ -n "$from" ]; then
    if [ ! -f "$from/$path" ]; then
      problems+=("$from/$path is missing")
      continue
    fi
    cp "$from/$path" "$target.part"
    origin=$from/$path
  elif [[ $src == http* ]]; then
    say "downloading $path"
    if ! curl -fsSL --retry 2 --connect-timeout 20 --max-time 900 -o "$target.part" "$src"; then
      rm -f "$target.part"
      problems+=("cannot download $src")
      continue
    fi
    origin=$src
  else
    problems+=("$path has no upstream URL ($src): copy it with --from DIR")
    continue
  fi
  chmod 644 "$target.part"
  got=$(sha "$target.part")
  if [ "$got" != "$hash" ]; then
    rm -f "$target.part"
    problems+=("$origin has sha256 $got, $manifest pins $hash")
    continue
  fi
  mv -f "$target.part" "$target"
  placed=$((placed + 1))
done < "$manifest"

if [ -n "$from" ]; then how="copied from $from"; else how=downloaded; fi
say "models in $dest/models: $current in place, $placed $how"
if [ ${#problems[@]} -gt 0 ]; then
  printf 'mcvt-fetch-models: error: %s\n' "${problems[@]}" >&2
  exit 1
fi
