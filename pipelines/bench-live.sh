#!/usr/bin/env bash
# Does the verifier make frames late on a live source? A live 1280x720
# 30 fps videotestsrc (a ball) through mcvtbin into a clock-synced fakesink
# that drops and reports (QoS) every buffer more than 5 ms late, in async
# and in sync mode, with the library's gate and with the gate failing on
# every frame (gate-g1=100: every frame goes to the verifier, the worst
# case). Prints the late frames of each run. A benchmark, not a test: the
# counts depend on the machine and what else runs on it.
#
#   pipelines/bench-live.sh [FRAMES]     (default 300: ten seconds)
set -euo pipefail
die() { echo "bench-live.sh: $*" >&2; exit 1; }
. "$(dirname "${BASH_SOURCE[0]}")/find-plugin.sh"
mcvt_find_plugin
case "${1:-}" in -h|--help) sed -n '10p' "$0" | sed 's/^#   /usage: /'; exit 0 ;; esac
frames=${1:-300}
[[ $frames =~ ^[1-9][0-9]*$ ]] || die "FRAMES '$frames' is not a positive number"
log=$(mktemp)
trap 'rm -f "$log"' EXIT

printf '%-6s %-22s %12s %10s\n' mode gate "late frames" "wall s"
for gate in -7 100; do
  for mode in async sync; do
    gst-launch-1.0 -m videotestsrc is-live=true pattern=ball "num-buffers=$frames" \
      ! video/x-raw,width=1280,height=720,framerate=30/1,format=I420 \
      ! mcvtbin init-box=610,330,60,60 "mode=$mode" "gate-g1=$gate" \
      ! fakesink sync=true qos=true max-lateness=5000000 > "$log" 2>&1 \
      || { cat "$log" >&2; die "the pipeline failed"; }
    late=$(grep -c 'GstMessageQOS' "$log" || true)
    wall=$(grep -o 'Execution ended after [0-9:.]*' "$log" | awk -F'[ :]' '{print $4 * 3600 + $5 * 60 + $6}')
    label=$([ "$gate" = 100 ] && echo "every frame doubted" || echo "library's (-7/-10/-10)")
    printf '%-6s %-22s %7d/%-4d %10.2f\n' "$mode" "$label" "$late" "$frames" "$wall"
  done
done
