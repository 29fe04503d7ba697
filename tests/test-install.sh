#!/usr/bin/env bash
# meson install of this build, staged with --destdir into a temporary
# folder D, and run from there alone: the plugin lands in a gstreamer-1.0
# folder (gstreamer-1.0's pluginsdir by default), every element inspects
# from it with a fresh registry, the Colour-Names table, the models'
# LICENSEs, the typelib and the .pc files are installed, the installed
# library has the installed data folder compiled in (not the checkout's
# assets/), and pipelines run on D's plugin, libraries and data.
#
# A DESTDIR install keeps the paths of the prefix compiled in (the library
# looks in PREFIX/DATADIR/mcvt, not D/PREFIX/...), so every run here names
# D's folders explicitly: GST_PLUGIN_SYSTEM_PATH (D's plugin folder, then
# the system's for the elements around ours: mcvtbin is made of tee and
# queue), LD_LIBRARY_PATH (which
# also replaces the build folders meson test puts there), MCVT_ASSETS_DIR,
# GI_TYPELIB_PATH.
#
#   test-install.sh MESON BUILD_DIR SOURCE_DIR PLUGINDIR LIBDIR BINDIR DATADIR MCVT_DATADIR PYTHON SYSTEM_PLUGINDIR
# (the install folders absolute, as configured; MCVT_ASSETS_DIR: the filled
# assets folder the tests use, from which mcvt-fetch-models copies the models)
set -euo pipefail
meson=$1 build=$2 source=$3 plugindir=$4 libdir=$5 bindir=$6 datadir=$7 mcvt_datadir=$8 py=$9
system_plugindir=${10}
assets=${MCVT_ASSETS_DIR:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
D=$tmp/destdir

"$meson" install -C "$build" --no-rebuild --destdir "$D" --quiet > "$tmp/install.log" 2>&1 \
  || { cat "$tmp/install.log" >&2; fail "meson install --destdir failed"; }

# ----------------------------------------------------------------- files
mapfile -t found < <(find "$D" -name libgstmcvt.so)
[ ${#found[@]} -eq 1 ] || fail "${#found[@]} libgstmcvt.so under $D: ${found[*]}"
[ "${found[0]}" = "$D$plugindir/libgstmcvt.so" ] \
  || fail "the plugin is at ${found[0]#$D}, not in the configured $plugindir"
[ "$(basename "$plugindir")" = gstreamer-1.0 ] || fail "$plugindir is not a gstreamer-1.0 folder"
echo "plugin: ${found[0]#$D}"
for f in "$libdir/libmcvt.so" "$libdir/libgstmcvtmeta-1.0.so" \
    "$libdir/girepository-1.0/GstMcvt-1.0.typelib" "$datadir/gir-1.0/GstMcvt-1.0.gir" \
    "$libdir/pkgconfig/gstmcvtmeta-1.0.pc" "$libdir/pkgconfig/mcvt.pc" \
    "$mcvt_datadir/colornames/w2crs.f32" "$mcvt_datadir/assets.sha256" \
    "$mcvt_datadir/models/nanotrackv2/LICENSE" "$bindir/mcvt-fetch-models"; do
  [ -e "$D$f" ] || fail "not installed: $f"
done
[[ $mcvt_datadir == */share/* ]] || fail "the data folder $mcvt_datadir is not under a share/"
cmp "$D$mcvt_datadir/colornames/w2crs.f32" "$assets/colornames/w2crs.f32" \
  || fail "the installed Colour-Names table differs from $assets/colornames/w2crs.f32"
# The models are not redistributable: only their licences are installed.
! find "$D" -name '*.onnx' | grep -q . || fail "a model was installed: $(find "$D" -name '*.onnx')"

# Nothing installed points into the checkout or the build: no RUNPATH,
# no compiled-in assets folder of the source tree.
for so in "$D$plugindir/libgstmcvt.so" "$D$libdir/libmcvt.so" "$D$libdir/libgstmcvtmeta-1.0.so"; do
  runpath=$(readelf -d "$so" | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]/\2/p')
  [[ -z $runpath || ( $runpath != *"$build"* && $runpath != *"$source"* ) ]] \
    || fail "${so#$D} has RUNPATH $runpath"
done
! grep -qaF "$source/assets" "$D$libdir/libmcvt.so" \
  || fail "the installed libmcvt.so has the checkout's $source/assets compiled in"
grep -qaF "$mcvt_datadir" "$D$libdir/libmcvt.so" \
  || fail "the installed libmcvt.so does not name $mcvt_datadir"

# ------------------------------------------------ running from D alone
run() {
  env -u MCVT_ASSETS_DIR -u MCVT_COLORNAMES -u MCVT_SHARED_DIR -u GST_PLUGIN_PATH_1_0 \
    -u GI_TYPELIB_PATH \
    GST_PLUGIN_SYSTEM_PATH="$D$plugindir:$system_plugindir" GST_PLUGIN_PATH= GST_REGISTRY="$tmp/registry.bin" \
    LD_LIBRARY_PATH="$D$libdir" "$@"
}
rm -f "$tmp/registry.bin"
page=$(run gst-inspect-1.0 mcvt) || fail "gst-inspect-1.0 mcvt (the plugin) failed"
[ "$(sed -n 's/^  Filename *//p' <<< "$page")" = "$D$plugindir/libgstmcvt.so" ] \
  || fail "gst-inspect-1.0 found the plugin elsewhere: $(grep Filename <<< "$page")"
mapfile -t elements < <(sed -n 's/^  \([a-z0-9]*\): .*/\1/p' <<< "$page")
[[ " ${elements[*]} " == *" mcvtbin "* && " ${elements[*]} " == *" mcvttrack "* ]] \
  || fail "the plugin lists ${elements[*]:-no elements}"
for e in "${elements[@]}"; do
  run gst-inspect-1.0 "$e" > /dev/null || fail "gst-inspect-1.0 $e failed"
done
echo "gst-inspect-1.0: ${#elements[@]} elements from the installed plugin: ${elements[*]}"

# With D's plugin folder alone on the path (issue 12's bar), mcvtbin still
# inspects; without GStreamer's core elements (its tee, queue, fakesink) it
# refuses to start, naming the one it lacks, instead of aborting.
alone() {
  env -u MCVT_ASSETS_DIR -u GST_PLUGIN_PATH_1_0 GST_PLUGIN_SYSTEM_PATH="$D$plugindir" \
    GST_PLUGIN_PATH= GST_REGISTRY="$tmp/registry-alone.bin" LD_LIBRARY_PATH="$D$libdir" "$@"
}
alone gst-inspect-1.0 mcvtbin > "$tmp/alone.txt" 2>&1 \
  || fail "gst-inspect-1.0 mcvtbin with only $D$plugindir failed: $(tail -n 3 "$tmp/alone.txt")"
grep -q "network-interval" "$tmp/alone.txt" || fail "mcvtbin's page lacks its properties"
# (mcvtbin alone: the sources and sinks around it are core elements too)
alone gst-launch-1.0 -q mcvtbin > "$tmp/alone-run.txt" 2>&1 || true
grep -q 'mcvtbin needs the element "tee"' "$tmp/alone-run.txt" \
  || fail "mcvtbin without the core elements: $(tail -n 3 "$tmp/alone-run.txt")"
echo "mcvtbin with only the installed plugin: inspects, refuses to start naming tee"
[ -s "$tmp/registry.bin" ] || fail "no fresh registry written at $tmp/registry.bin"

# The installed library and the plugin resolve to D's copies.
ldd_out=$(run ldd "$D$plugindir/libgstmcvt.so")
for lib in libmcvt.so libgstmcvtmeta-1.0.so; do
  grep -q "$lib.* => $D$libdir/" <<< "$ldd_out" \
    || fail "the installed plugin does not load $lib from $D$libdir: $(grep "$lib" <<< "$ldd_out")"
done

ball() {  # ball ASSETS|'' ELEMENT RESULTS: 10 frames of the ball through ELEMENT
  local assets_var=()
  [ -z "$1" ] || assets_var=("MCVT_ASSETS_DIR=$1")
  run "${assets_var[@]}" gst-launch-1.0 -q videotestsrc num-buffers=10 pattern=ball \
    ! video/x-raw,width=320,height=240,framerate=30/1 ! "$2" init-box=135,95,50,50 \
    ! mcvtresults "location=$3" ! fakesink
}
ball "$D$mcvt_datadir" mcvttrack "$tmp/track.txt" > "$tmp/track.log" 2>&1 \
  || { cat "$tmp/track.log" >&2; fail "mcvttrack on D's plugin and data failed"; }
[ "$(wc -l < "$tmp/track.txt")" -eq 10 ] && [ "$(head -n 1 "$tmp/track.txt")" = 135,95,50,50 ] \
  || fail "mcvttrack wrote $(wc -l < "$tmp/track.txt") boxes starting $(head -n 1 "$tmp/track.txt")"
echo "mcvttrack from D: 10 boxes"

# Without MCVT_ASSETS_DIR the library looks where the install would have
# put the table, and says so: there is no other place it tries.
if [ ! -e "$mcvt_datadir/colornames/w2crs.f32" ]; then
  if ball "" mcvttrack "$tmp/none.txt" > "$tmp/none.log" 2>&1; then
    fail "mcvttrack ran without the table at $mcvt_datadir"
  fi
  grep -qF "$mcvt_datadir/colornames/w2crs.f32" "$tmp/none.log" \
    || { cat "$tmp/none.log" >&2; fail "the error does not name $mcvt_datadir/colornames/w2crs.f32"; }
  echo "without MCVT_ASSETS_DIR: an error naming $mcvt_datadir/colornames/w2crs.f32"
else
  echo "(the table is installed at $mcvt_datadir: the error without MCVT_ASSETS_DIR is not checked)"
fi

# mcvt-fetch-models puts the models beside the installed table; mcvtbin
# (with the Siamese verifier) then runs on them.
"$D$bindir/mcvt-fetch-models" --from "$assets" "$D$mcvt_datadir" > "$tmp/fetch.log" 2>&1 \
  || { cat "$tmp/fetch.log" >&2; fail "mcvt-fetch-models --from $assets failed"; }
cat "$tmp/fetch.log"
again=$("$D$bindir/mcvt-fetch-models" --from "$assets" "$D$mcvt_datadir")
[[ $again == *" 0 copied from "* ]] || fail "a second mcvt-fetch-models copied again: $again"
grep -qF "$mcvt_datadir" "$D$bindir/mcvt-fetch-models" \
  || fail "mcvt-fetch-models does not default to $mcvt_datadir"
ball "$D$mcvt_datadir" mcvtbin "$tmp/bin.txt" > "$tmp/bin.log" 2>&1 \
  || { cat "$tmp/bin.log" >&2; fail "mcvtbin on D's plugin, data and models failed"; }
[ "$(wc -l < "$tmp/bin.txt")" -eq 10 ] || fail "mcvtbin wrote $(wc -l < "$tmp/bin.txt") boxes"
echo "mcvtbin from D with the fetched models: 10 boxes"

# The installed typelib, and the meta library it names, from D.
run env GI_TYPELIB_PATH="$D$libdir/girepository-1.0" "$py" -c '
import gi
gi.require_version("Gst", "1.0")
gi.require_version("GstMcvt", "1.0")
from gi.repository import Gst, GstMcvt
Gst.init(None)
assert GstMcvt.buffer_get_meta(Gst.Buffer.new()) is None
' || fail "the installed GstMcvt-1.0.typelib does not work"
echo "GstMcvt-1.0 imports from D's typelib"
echo "ok"
