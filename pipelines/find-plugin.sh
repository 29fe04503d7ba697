# Sourced by the pipeline scripts: makes the mcvt GStreamer plugin findable.
# Run from the source tree, the plugin built in build/plugins (or
# $MCVT_BUILD_DIR/plugins) is used, with the checkout's assets/ unless
# MCVT_ASSETS_DIR names another folder (the library has the installed data
# folder compiled in); otherwise an installed one.
mcvt_find_plugin() {
  local here build
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  build=${MCVT_BUILD_DIR:-$here/../build}
  if [ -f "$build/plugins/libgstmcvt.so" ]; then
    export GST_PLUGIN_PATH="$(cd "$build/plugins" && pwd)${GST_PLUGIN_PATH:+:$GST_PLUGIN_PATH}"
    export MCVT_ASSETS_DIR=${MCVT_ASSETS_DIR:-$(cd "$here/.." && pwd)/assets}
  fi
  gst-inspect-1.0 mcvtbin >/dev/null 2>&1 \
    || die "the mcvt GStreamer plugin is not found: build it (ninja -C build) or install it"
}

# Checks that "x,y,w,h" is four numbers.
mcvt_check_box() {
  [[ $1 =~ ^-?[0-9]+(\.[0-9]*)?,-?[0-9]+(\.[0-9]*)?,[0-9]+(\.[0-9]*)?,[0-9]+(\.[0-9]*)?$ ]] \
    || die "--init-box '$1' is not x,y,w,h (four numbers, comma-separated)"
}
